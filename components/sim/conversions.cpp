#include "sim/conversions.hpp"

#include <cmath>

#include "runtime/dds/message_types.hpp"
#include "runtime/dds/stamp.hpp"

namespace gpmppi::sim {

using runtime::to_stamp;

void to_message(const BaseState& s, std::int64_t stamp_ns, gpmppi_msgs::msg::Odometry& out) {
  to_stamp(stamp_ns, out.stamp());
  out.x(static_cast<float>(s.x));
  out.y(static_cast<float>(s.y));
  out.yaw(static_cast<float>(s.yaw));
  out.linear_velocity(static_cast<float>(s.v));
  out.angular_velocity(static_cast<float>(s.omega));
}

bool to_message(const std::vector<LidarPoint>& points, const BaseState& pose, double mount_height,
                std::int64_t stamp_ns, std::uint32_t seq, gpmppi_msgs::msg::PointCloud& out) {
  to_stamp(stamp_ns, out.stamp());
  out.seq(seq);
  auto& p = out.sensor_pose();
  p.x(static_cast<float>(pose.x));
  p.y(static_cast<float>(pose.y));
  p.z(static_cast<float>(mount_height));
  p.qx(0);
  p.qy(0);
  p.qz(static_cast<float>(std::sin(pose.yaw / 2)));
  p.qw(static_cast<float>(std::cos(pose.yaw / 2)));
  if (points.size() > out.points().size()) {
    out.count(0);
    return false;
  }
  out.count(static_cast<std::uint32_t>(points.size()));
  auto& dst = out.points();
  for (std::size_t i = 0; i < points.size(); ++i) {
    dst[i].x(points[i].x);
    dst[i].y(points[i].y);
    dst[i].z(points[i].z);
    dst[i].intensity(points[i].intensity);
  }
  return true;
}

bool from_message(const geometry_msgs::msg::Twist& twist, double& v, double& omega) {
  const double a = twist.linear().x(), b = twist.angular().z();
  if (!std::isfinite(a) || !std::isfinite(b)) return false;
  v = a;
  omega = b;
  return true;
}

void to_message(double x, double y, double yaw, std::uint32_t id, gpmppi_msgs::msg::Goal& out) {
  to_stamp(0, out.stamp());
  out.id(id);
  out.x(static_cast<float>(x));
  out.y(static_cast<float>(y));
  out.yaw(static_cast<float>(yaw));
}

void to_message(const EpisodeEnd& end, gpmppi_msgs::msg::Episode& out) {
  to_stamp(static_cast<std::int64_t>(std::llround(end.time * 1e9)), out.stamp());
  out.outcome(static_cast<std::uint32_t>(end.outcome));
  out.time(static_cast<float>(end.time));
  out.distance(static_cast<float>(end.distance));
  out.commands(static_cast<std::uint32_t>(end.commands));
  out.refused(static_cast<std::uint32_t>(end.refused));
}

void to_markers(const Movers& movers, std::int64_t stamp_ns, const char* frame,
                visualization_msgs::msg::MarkerArray& out) {
  namespace v = visualization_msgs::msg::Marker_Constants;
  auto& markers = out.markers();
  markers.clear();
  for (std::size_t i = 0; i < movers.movers().size(); ++i) {
    const Mover& m = movers.movers()[i];
    const MoverPose& p = movers.poses()[i];
    for (const bool arrow : {false, true}) {
      auto& k = markers.emplace_back();
      to_stamp(stamp_ns, k.header().stamp());
      k.header().frame_id(frame);
      k.ns(arrow ? "gpmppi/movers/velocity" : "gpmppi/movers");
      k.id(static_cast<std::int32_t>(i));
      k.text(m.name);
      k.type(arrow ? v::ARROW : (m.radius > 0 ? v::CYLINDER : v::CUBE));
      k.pose().position().x(p.x);
      k.pose().position().y(p.y);
      k.pose().position().z(arrow ? m.height : m.height / 2);
      k.pose().orientation().z(std::sin(p.yaw / 2));
      k.pose().orientation().w(std::cos(p.yaw / 2));
      if (arrow) {  // along the heading, as long as a second of travel
        k.scale().x(std::hypot(p.vx, p.vy));
        k.scale().y(0.08);
        k.scale().z(0.08);
      } else {
        k.scale().x(m.radius > 0 ? 2 * m.radius : m.sx);
        k.scale().y(m.radius > 0 ? 2 * m.radius : m.sy);
        k.scale().z(m.height);
      }
      k.color().r(0.0f);
      k.color().g(0.6f);
      k.color().b(0.65f);
      k.color().a(arrow ? 1.0f : 0.8f);
    }
  }
}

}  // namespace gpmppi::sim

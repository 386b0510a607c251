#include "conversions.hpp"

#include <algorithm>
#include <bit>
#include <cmath>
#include <cstring>

#include "geometry_msgs/msg/PoseStamped.h"
#include "geometry_msgs/msg/TransformStamped.h"
#include "gpmppi_msgs/msg/Costmap.h"
#include "gpmppi_msgs/msg/Goal.h"
#include "gpmppi_msgs/msg/Odometry.h"
#include "gpmppi_msgs/msg/Plan.h"
#include "gpmppi_msgs/msg/PointCloud.h"
#include "gpmppi_msgs/msg/Subgoal.h"
#include "nav_msgs/msg/OccupancyGrid.h"
#include "nav_msgs/msg/Odometry.h"
#include "nav_msgs/msg/Path.h"
#include "runtime/component/bounds.hpp"
#include "runtime/dds/stamp.hpp"
#include "sensor_msgs/msg/PointCloud2.h"
#include "tf2_msgs/msg/TFMessage.h"
#include "visualization_msgs/msg/MarkerArray.h"

namespace gpmppi::ros2_bridge {

namespace {

constexpr std::uint8_t kFloat32 = 7;  // sensor_msgs/PointField FLOAT32

float read_float(const std::uint8_t* p, bool swap) {
  std::uint32_t bits;
  std::memcpy(&bits, p, 4);
  if (swap) bits = __builtin_bswap32(bits);
  return std::bit_cast<float>(bits);
}

bool finite_pose(double x, double y, double yaw) {
  return std::isfinite(x) && std::isfinite(y) && std::isfinite(yaw) &&
         std::abs(x) <= runtime::kWorldExtent && std::abs(y) <= runtime::kWorldExtent;
}

// The rotation about z by yaw.
void set_yaw(double yaw, geometry_msgs::msg::Quaternion& q) {
  q.x(0);
  q.y(0);
  q.z(std::sin(yaw / 2.0));
  q.w(std::cos(yaw / 2.0));
}

}  // namespace

std::optional<std::string> read_points(const sensor_msgs::msg::PointCloud2& cloud,
                                       std::size_t max_points, std::vector<Point>& out,
                                       CloudRead& read) {
  out.clear();
  read = {};
  int offset[4] = {-1, -1, -1, -1};  // x, y, z, intensity
  const char* names[4] = {"x", "y", "z", "intensity"};
  for (const auto& f : cloud.fields()) {
    for (int k = 0; k < 4; ++k) {
      if (f.name() == names[k] && f.datatype() == kFloat32 && f.count() >= 1) {
        offset[k] = static_cast<int>(f.offset());
      }
    }
  }
  for (int k = 0; k < 3; ++k) {
    if (offset[k] < 0) return std::string("no float32 field ") + names[k];
  }
  const std::size_t step = cloud.point_step(), width = cloud.width(), height = cloud.height();
  const std::size_t row = cloud.row_step();
  int last = 0;
  for (int k = 0; k < 4; ++k) last = std::max(last, offset[k]);
  if (step < static_cast<std::size_t>(last) + 4) {
    return "point_step (" + std::to_string(step) + ") is shorter than its fields";
  }
  if (row < width * step) {
    return "row_step (" + std::to_string(row) + ") is shorter than width x point_step (" +
           std::to_string(width * step) + ")";
  }
  if (height > 0 && cloud.data().size() < (height - 1) * row + width * step) {
    return "data (" + std::to_string(cloud.data().size()) + " bytes) is shorter than " +
           std::to_string(height) + " rows of " + std::to_string(row) + " bytes";
  }
  const bool swap = cloud.is_bigendian() != (std::endian::native == std::endian::big);
  read.total = width * height;
  out.reserve(read.total);
  const std::uint8_t* data = cloud.data().data();
  for (std::size_t r = 0; r < height; ++r) {
    for (std::size_t c = 0; c < width; ++c) {
      const std::uint8_t* p = data + r * row + c * step;
      Point q{read_float(p + offset[0], swap), read_float(p + offset[1], swap),
              read_float(p + offset[2], swap),
              offset[3] >= 0 ? read_float(p + offset[3], swap) : 0.0f};
      if (!std::isfinite(q.x) || !std::isfinite(q.y) || !std::isfinite(q.z)) continue;
      if (!std::isfinite(q.intensity)) q.intensity = 0;
      out.push_back(q);
    }
  }
  read.finite = out.size();
  if (max_points > 0 && out.size() > max_points) {
    read.stride = (out.size() + max_points - 1) / max_points;
    std::size_t kept = 0;
    for (std::size_t i = 0; i < out.size(); i += read.stride) out[kept++] = out[i];
    out.resize(kept);
  }
  return std::nullopt;
}

std::int8_t occupancy_value(std::uint8_t cost) {
  if (cost == 0) return 0;
  if (cost == 253) return 99;
  if (cost == 254) return 100;
  if (cost == 255) return -1;
  return static_cast<std::int8_t>(1 + (97 * (cost - 1)) / 251);
}

std::uint8_t cost_of_occupancy(std::int8_t value) {
  if (value < 0) return 255;
  if (value == 0) return 0;
  if (value >= 100) return 254;
  if (value == 99) return 253;
  // occupancy_value maps the costs 1 + ceil(251 (v - 1) / 97) … to v.
  const int first = 1 + (251 * (value - 1) + 96) / 97;
  const int last = std::min(252, (251 * value + 96) / 97);
  return static_cast<std::uint8_t>((first + last) / 2);
}

void to_occupancy_grid(const gpmppi_msgs::msg::Costmap& costmap, const std::string& frame,
                       nav_msgs::msg::OccupancyGrid& grid) {
  grid.header().stamp(costmap.stamp());
  grid.header().frame_id(frame);
  auto& info = grid.info();
  info.map_load_time(costmap.stamp());
  info.resolution(costmap.resolution());
  info.width(costmap.width());
  info.height(costmap.height());
  info.origin().position().x(costmap.origin_x());
  info.origin().position().y(costmap.origin_y());
  info.origin().position().z(0);
  info.origin().orientation().x(0);
  info.origin().orientation().y(0);
  info.origin().orientation().z(0);
  info.origin().orientation().w(1);
  const std::size_t n = std::min<std::size_t>(std::size_t{costmap.width()} * costmap.height(),
                                              costmap.cells().size());
  grid.data().resize(n);
  for (std::size_t i = 0; i < n; ++i) grid.data()[i] = occupancy_value(costmap.cells()[i]);
}

void to_path(const gpmppi_msgs::msg::Plan& plan, const std::string& frame,
             nav_msgs::msg::Path& path) {
  path.header().stamp(plan.stamp());
  path.header().frame_id(frame);
  const std::size_t n = std::min<std::size_t>(plan.count(), plan.poses().size());
  path.poses().resize(n);
  for (std::size_t i = 0; i < n; ++i) {
    const auto& p = plan.poses()[i];
    auto& q = path.poses()[i];
    q.header() = path.header();
    q.pose().position().x(p.x());
    q.pose().position().y(p.y());
    q.pose().position().z(0);
    set_yaw(p.yaw(), q.pose().orientation());
  }
}

namespace {

visualization_msgs::msg::Marker marker(const builtin_interfaces::msg::Time& stamp,
                                       const std::string& frame, const char* ns, std::int32_t type,
                                       double size, float r, float g, float b) {
  visualization_msgs::msg::Marker m;
  m.header().stamp(stamp);
  m.header().frame_id(frame);
  m.ns(ns);
  m.type(type);
  m.pose().orientation().w(1);
  m.scale().x(size);
  m.scale().y(size);
  m.scale().z(size);
  m.color().r(r);
  m.color().g(g);
  m.color().b(b);
  m.color().a(1);
  return m;
}

const char* mode_name(std::uint32_t mode) {
  namespace k = gpmppi_msgs::msg::Plan_Constants;
  return mode == k::SM ? "GP-MPPI simple mode" : mode == k::RM ? "GP-MPPI recovery mode" : "direct";
}

}  // namespace

std::optional<PlanMarks> marks_of(const gpmppi_msgs::msg::Plan& plan) {
  if (plan.count() == 0) return std::nullopt;
  return PlanMarks{plan.mode(), plan.target_x(), plan.target_y(), plan.poses()[0].x(),
                   plan.poses()[0].y()};
}

void to_markers(const gpmppi_msgs::msg::Subgoal& subgoal, const std::optional<PlanMarks>& plan,
                const std::string& frame, visualization_msgs::msg::MarkerArray& out) {
  namespace k = gpmppi_msgs::msg::Subgoal_Constants;
  namespace v = visualization_msgs::msg::Marker_Constants;
  const auto& stamp = subgoal.stamp();
  auto& markers = out.markers();
  markers.clear();
  auto& candidates = markers.emplace_back(
      marker(stamp, frame, "gpmppi/candidates", v::SPHERE_LIST, 0.15, 0.8f, 0.6f, 1.0f));
  const std::uint32_t n = std::min<std::uint32_t>(subgoal.candidate_count(), k::CAPACITY);
  for (std::uint32_t i = 0; i < n; ++i) {
    geometry_msgs::msg::Point p;
    p.x(subgoal.candidates()[i].x());
    p.y(subgoal.candidates()[i].y());
    candidates.points().push_back(p);
  }
  if (n == 0) candidates.action(v::DELETE);
  auto& chosen = markers.emplace_back(
      marker(stamp, frame, "gpmppi/subgoal", v::SPHERE, 0.35, 0.55f, 0.1f, 0.7f));
  if (subgoal.status() == k::FRONTIER || subgoal.status() == k::GOAL_VISIBLE) {
    chosen.pose().position().x(subgoal.x());
    chosen.pose().position().y(subgoal.y());
  } else {
    chosen.action(v::DELETE);
  }
  auto& target = markers.emplace_back(
      marker(stamp, frame, "gpmppi/target", v::CYLINDER, 0.25, 0.85f, 0.1f, 0.1f));
  auto& mode = markers.emplace_back(
      marker(stamp, frame, "gpmppi/mode", v::TEXT_VIEW_FACING, 0.35, 1.0f, 1.0f, 1.0f));
  if (plan) {
    target.pose().position().x(plan->target_x);
    target.pose().position().y(plan->target_y);
    target.scale().z(0.05);
    mode.pose().position().x(plan->x);
    mode.pose().position().y(plan->y);
    mode.pose().position().z(1.0);
    mode.text(mode_name(plan->mode));
  } else {
    target.action(v::DELETE);
    mode.action(v::DELETE);
  }
}

double yaw_of(const geometry_msgs::msg::Quaternion& q) {
  return std::atan2(2.0 * (q.w() * q.z() + q.x() * q.y()),
                    1.0 - 2.0 * (q.y() * q.y() + q.z() * q.z()));
}

std::optional<std::string> to_internal(const nav_msgs::msg::Odometry& in,
                                       gpmppi_msgs::msg::Odometry& out) {
  const auto& p = in.pose().pose();
  const double yaw = yaw_of(p.orientation());
  const double v = in.twist().twist().linear().x(), w = in.twist().twist().angular().z();
  if (!finite_pose(p.position().x(), p.position().y(), yaw) || !std::isfinite(v) ||
      !std::isfinite(w)) {
    return "a pose or twist that is not finite or lies beyond the world's extent";
  }
  out.stamp(in.header().stamp());
  out.x(static_cast<float>(p.position().x()));
  out.y(static_cast<float>(p.position().y()));
  out.yaw(static_cast<float>(yaw));
  out.linear_velocity(static_cast<float>(v));
  out.angular_velocity(static_cast<float>(w));
  return std::nullopt;
}

std::optional<std::string> to_pose(const geometry_msgs::msg::TransformStamped& in,
                                   PoseSample& out) {
  const auto& t = in.transform();
  const double yaw = yaw_of(t.rotation());
  if (!finite_pose(t.translation().x(), t.translation().y(), yaw)) {
    return "a transform that is not finite or lies beyond the world's extent";
  }
  out = {runtime::to_ns(in.header().stamp()), t.translation().x(), t.translation().y(), yaw};
  return std::nullopt;
}

void to_internal(const PoseSample& pose, const std::optional<PoseSample>& before,
                 gpmppi_msgs::msg::Odometry& out) {
  runtime::to_stamp(pose.stamp_ns, out.stamp());
  out.x(static_cast<float>(pose.x));
  out.y(static_cast<float>(pose.y));
  out.yaw(static_cast<float>(pose.yaw));
  double v = 0, w = 0;
  if (before && pose.stamp_ns > before->stamp_ns) {
    const double dt = static_cast<double>(pose.stamp_ns - before->stamp_ns) * 1e-9;
    v = ((pose.x - before->x) * std::cos(pose.yaw) + (pose.y - before->y) * std::sin(pose.yaw)) /
        dt;
    w = std::remainder(pose.yaw - before->yaw, 2 * M_PI) / dt;
  }
  out.linear_velocity(static_cast<float>(v));
  out.angular_velocity(static_cast<float>(w));
}

std::optional<std::string> to_internal(const geometry_msgs::msg::PoseStamped& in, std::uint32_t id,
                                       gpmppi_msgs::msg::Goal& out) {
  const auto& p = in.pose();
  const double yaw = yaw_of(p.orientation());
  if (!finite_pose(p.position().x(), p.position().y(), yaw)) {
    return "a goal that is not finite or lies beyond the world's extent";
  }
  out.stamp(in.header().stamp());
  out.id(id);
  out.x(static_cast<float>(p.position().x()));
  out.y(static_cast<float>(p.position().y()));
  out.yaw(static_cast<float>(yaw));
  return std::nullopt;
}

void PoseHistory::add(const PoseSample& p) {
  if (!poses_.empty() && p.stamp_ns < poses_.back().stamp_ns) poses_.clear();
  poses_.push_back(p);
  while (poses_.size() > capacity_) poses_.pop_front();
}

std::optional<PoseSample> PoseHistory::at(std::int64_t stamp_ns, std::int64_t max_gap_ns) const {
  if (poses_.empty()) return std::nullopt;
  if (stamp_ns <= poses_.front().stamp_ns) {
    if (poses_.front().stamp_ns - stamp_ns > max_gap_ns) return std::nullopt;
    return poses_.front();
  }
  if (stamp_ns >= poses_.back().stamp_ns) {
    if (stamp_ns - poses_.back().stamp_ns > max_gap_ns) return std::nullopt;
    return poses_.back();
  }
  const auto after =
      std::lower_bound(poses_.begin(), poses_.end(), stamp_ns,
                       [](const PoseSample& p, std::int64_t t) { return p.stamp_ns < t; });
  const PoseSample& b = *after;
  const PoseSample& a = *(after - 1);
  if (b.stamp_ns - a.stamp_ns > 2 * max_gap_ns) return std::nullopt;  // a gap in the odometry
  const double s = b.stamp_ns == a.stamp_ns ? 0.0
                                            : static_cast<double>(stamp_ns - a.stamp_ns) /
                                                  static_cast<double>(b.stamp_ns - a.stamp_ns);
  PoseSample out;
  out.stamp_ns = stamp_ns;
  out.x = a.x + s * (b.x - a.x);
  out.y = a.y + s * (b.y - a.y);
  out.yaw = a.yaw + s * std::remainder(b.yaw - a.yaw, 2 * M_PI);
  return out;
}

namespace {

// Row-major rotation matrix of a unit quaternion (x, y, z, w).
void matrix_of(const double q[4], double m[9]) {
  const double x = q[0], y = q[1], z = q[2], w = q[3];
  m[0] = 1 - 2 * (y * y + z * z);
  m[1] = 2 * (x * y - z * w);
  m[2] = 2 * (x * z + y * w);
  m[3] = 2 * (x * y + z * w);
  m[4] = 1 - 2 * (x * x + z * z);
  m[5] = 2 * (y * z - x * w);
  m[6] = 2 * (x * z - y * w);
  m[7] = 2 * (y * z + x * w);
  m[8] = 1 - 2 * (x * x + y * y);
}

}  // namespace

Rigid compose(const Rigid& a, const Rigid& b) {
  double m[9];
  matrix_of(a.q, m);
  Rigid out;
  for (int i = 0; i < 3; ++i) {
    out.t[i] = a.t[i] + m[3 * i] * b.t[0] + m[3 * i + 1] * b.t[1] + m[3 * i + 2] * b.t[2];
  }
  // Hamilton product a.q * b.q.
  const double ax = a.q[0], ay = a.q[1], az = a.q[2], aw = a.q[3];
  const double bx = b.q[0], by = b.q[1], bz = b.q[2], bw = b.q[3];
  out.q[0] = aw * bx + ax * bw + ay * bz - az * by;
  out.q[1] = aw * by - ax * bz + ay * bw + az * bx;
  out.q[2] = aw * bz + ax * by - ay * bx + az * bw;
  out.q[3] = aw * bw - ax * bx - ay * by - az * bz;
  return out;
}

Rigid rigid_of(const geometry_msgs::msg::Transform& t) {
  Rigid r;
  r.t[0] = t.translation().x();
  r.t[1] = t.translation().y();
  r.t[2] = t.translation().z();
  r.q[0] = t.rotation().x();
  r.q[1] = t.rotation().y();
  r.q[2] = t.rotation().z();
  r.q[3] = t.rotation().w();
  return r;
}

void StaticTransforms::add(const std::string& parent, const std::string& child,
                           const Rigid& transform) {
  parents_[child] = {parent, transform};
}

std::optional<Rigid> StaticTransforms::lookup(const std::string& base,
                                              const std::string& frame) const {
  Rigid out;  // base <- base
  std::string at = frame;
  std::vector<const Rigid*> chain;  // frame's parent first
  for (int depth = 0; at != base; ++depth) {
    const auto it = parents_.find(at);
    if (it == parents_.end() || depth > 32) return std::nullopt;  // not linked, or a cycle
    chain.push_back(&it->second.transform);
    at = it->second.parent;
  }
  for (auto it = chain.rbegin(); it != chain.rend(); ++it) out = compose(out, **it);
  return out;
}

Mount mount_from(const Rigid& r) {
  Mount m;
  m.x = r.t[0];
  m.y = r.t[1];
  m.z = r.t[2];
  double R[9];
  matrix_of(r.q, R);
  m.yaw = std::atan2(R[3], R[0]);  // where the sensor's x axis points, seen from above
  // tilt = Rz(-yaw) R: what is left of the rotation once its heading is taken out.
  const double c = std::cos(m.yaw), s = std::sin(m.yaw);
  for (int j = 0; j < 3; ++j) {
    m.tilt[j] = c * R[j] + s * R[3 + j];
    m.tilt[3 + j] = -s * R[j] + c * R[3 + j];
    m.tilt[6 + j] = R[6 + j];
  }
  const double identity[9] = {1, 0, 0, 0, 1, 0, 0, 0, 1};
  for (int i = 0; i < 9; ++i) m.tilted = m.tilted || std::abs(m.tilt[i] - identity[i]) > 1e-9;
  return m;
}

void to_internal(const std::vector<Point>& points, const PoseSample& base, const Mount& mount,
                 const builtin_interfaces::msg::Time& stamp, std::uint32_t seq,
                 gpmppi_msgs::msg::PointCloud& out) {
  out.stamp(stamp);
  out.seq(seq);
  const std::size_t n = std::min(points.size(), out.points().size());
  out.count(static_cast<std::uint32_t>(n));
  const double c = std::cos(base.yaw), s = std::sin(base.yaw), yaw = base.yaw + mount.yaw;
  auto& pose = out.sensor_pose();
  pose.x(static_cast<float>(base.x + c * mount.x - s * mount.y));
  pose.y(static_cast<float>(base.y + s * mount.x + c * mount.y));
  pose.z(static_cast<float>(mount.z));
  pose.qx(0);
  pose.qy(0);
  pose.qz(static_cast<float>(std::sin(yaw / 2)));
  pose.qw(static_cast<float>(std::cos(yaw / 2)));
  const double* t = mount.tilt;
  for (std::size_t i = 0; i < n; ++i) {
    auto& q = out.points()[i];
    const double px = points[i].x, py = points[i].y, pz = points[i].z;
    if (mount.tilted) {
      q.x(static_cast<float>(t[0] * px + t[1] * py + t[2] * pz));
      q.y(static_cast<float>(t[3] * px + t[4] * py + t[5] * pz));
      q.z(static_cast<float>(t[6] * px + t[7] * py + t[8] * pz));
    } else {
      q.x(points[i].x);
      q.y(points[i].y);
      q.z(points[i].z);
    }
    q.intensity(points[i].intensity);
  }
}

void to_transform(const gpmppi_msgs::msg::Odometry& odom, const std::string& parent,
                  const std::string& child, tf2_msgs::msg::TFMessage& out) {
  out.transforms().resize(1);
  auto& t = out.transforms()[0];
  t.header().stamp(odom.stamp());
  t.header().frame_id(parent);
  t.child_frame_id(child);
  t.transform().translation().x(odom.x());
  t.transform().translation().y(odom.y());
  t.transform().translation().z(0);
  set_yaw(odom.yaw(), t.transform().rotation());
}

}  // namespace gpmppi::ros2_bridge

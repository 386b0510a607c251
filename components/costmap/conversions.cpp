#include "costmap/conversions.hpp"

#include <cmath>
#include <cstring>

#include "runtime/dds/message_types.hpp"

namespace gpmppi::costmap {

std::optional<std::string> to_world(const gpmppi_msgs::msg::PointCloud& cloud,
                                    std::vector<Point3>& points, Point3& origin) {
  points.clear();
  if (cloud.count() > cloud.points().size()) {
    return "point cloud with count " + std::to_string(cloud.count()) + " beyond its capacity";
  }
  const auto& p = cloud.sensor_pose();
  const double q[4] = {p.qw(), p.qx(), p.qy(), p.qz()};
  const double pose[3] = {p.x(), p.y(), p.z()};
  for (double v : q) {
    if (!std::isfinite(v)) return "point cloud with a non-finite sensor pose";
  }
  for (double v : pose) {
    if (!std::isfinite(v)) return "point cloud with a non-finite sensor pose";
  }
  const double norm = std::sqrt(q[0] * q[0] + q[1] * q[1] + q[2] * q[2] + q[3] * q[3]);
  if (std::abs(norm - 1) > 1e-3)
    return "point cloud with a sensor orientation that is not a unit quaternion";
  const double w = q[0], x = q[1], y = q[2], z = q[3];
  // Rotation matrix of the unit quaternion.
  const double r[3][3] = {{1 - 2 * (y * y + z * z), 2 * (x * y - w * z), 2 * (x * z + w * y)},
                          {2 * (x * y + w * z), 1 - 2 * (x * x + z * z), 2 * (y * z - w * x)},
                          {2 * (x * z - w * y), 2 * (y * z + w * x), 1 - 2 * (x * x + y * y)}};
  origin = {pose[0], pose[1], pose[2]};
  points.reserve(cloud.count());
  for (std::uint32_t i = 0; i < cloud.count(); ++i) {
    const auto& s = cloud.points()[i];
    const double a = s.x(), b = s.y(), c = s.z();
    points.push_back({pose[0] + r[0][0] * a + r[0][1] * b + r[0][2] * c,
                      pose[1] + r[1][0] * a + r[1][1] * b + r[1][2] * c,
                      pose[2] + r[2][0] * a + r[2][1] * b + r[2][2] * c});
  }
  return std::nullopt;
}

void to_message(const LocalCostmap& map, gpmppi_msgs::msg::Costmap& out) {
  out.origin_x(static_cast<float>(map.origin_x));
  out.origin_y(static_cast<float>(map.origin_y));
  out.resolution(static_cast<float>(map.resolution));
  out.width(static_cast<std::uint32_t>(map.width));
  out.height(static_cast<std::uint32_t>(map.height));
  std::memcpy(out.cells().data(), map.cells.data(), map.cells.size());
}

void to_message(const std::vector<Track>& movers, gpmppi_msgs::msg::Costmap& out) {
  const std::size_t n = std::min(movers.size(), out.movers().size());
  out.mover_count(static_cast<std::uint32_t>(n));
  for (std::size_t i = 0; i < n; ++i) {
    auto& m = out.movers()[i];
    m.id(movers[i].id);
    m.x(static_cast<float>(movers[i].x));
    m.y(static_cast<float>(movers[i].y));
    m.vx(static_cast<float>(movers[i].vx));
    m.vy(static_cast<float>(movers[i].vy));
    m.radius(static_cast<float>(movers[i].radius));
  }
}

}  // namespace gpmppi::costmap

#include "recording/record_types.hpp"

#include <algorithm>
#include <bit>
#include <cstring>

namespace gpmppi::recording {

namespace {

constexpr std::uint32_t kPointStep = 16;  // float32 x, y, z, intensity
constexpr const char* kFields[4] = {"x", "y", "z", "intensity"};

}  // namespace

void to_record(const gpmppi_msgs::msg::PointCloud& cloud, const std::string& parent,
               sensor_msgs::msg::PointCloud2& points, geometry_msgs::msg::TransformStamped& pose) {
  const std::size_t n = std::min<std::size_t>(cloud.count(), cloud.points().size());
  points.header().stamp(cloud.stamp());
  points.header().frame_id(kSensorFrame);
  points.height(1);
  points.width(static_cast<std::uint32_t>(n));
  points.fields().resize(4);
  for (std::uint32_t f = 0; f < 4; ++f) {
    points.fields()[f].name(kFields[f]);
    points.fields()[f].offset(4 * f);
    points.fields()[f].datatype(sensor_msgs::msg::PointField_Constants::FLOAT32);
    points.fields()[f].count(1);
  }
  points.is_bigendian(std::endian::native == std::endian::big);
  points.point_step(kPointStep);
  points.row_step(static_cast<std::uint32_t>(kPointStep * n));
  points.is_dense(true);
  points.data().resize(kPointStep * n);
  // PointXYZI is four floats, as a point of the PointCloud2 is.
  static_assert(sizeof(gpmppi_msgs::msg::PointXYZI) == kPointStep);
  if (n > 0) std::memcpy(points.data().data(), cloud.points().data(), kPointStep * n);

  const auto& s = cloud.sensor_pose();
  pose.header().stamp(cloud.stamp());
  pose.header().frame_id(parent);
  pose.child_frame_id(kSensorFrame);
  auto& t = pose.transform();
  t.translation().x(s.x());
  t.translation().y(s.y());
  t.translation().z(s.z());
  t.rotation().x(s.qx());
  t.rotation().y(s.qy());
  t.rotation().z(s.qz());
  t.rotation().w(s.qw());
}

bool from_record(const sensor_msgs::msg::PointCloud2& points,
                 const geometry_msgs::msg::TransformStamped& pose, std::uint32_t seq,
                 gpmppi_msgs::msg::PointCloud& cloud) {
  const std::size_t n = static_cast<std::size_t>(points.width()) * points.height();
  bool ours = points.fields().size() == 4 && points.point_step() == kPointStep &&
              points.is_bigendian() == (std::endian::native == std::endian::big) &&
              points.data().size() == kPointStep * n && n <= cloud.points().size();
  for (std::uint32_t f = 0; ours && f < 4; ++f) {
    const auto& field = points.fields()[f];
    ours = field.name() == kFields[f] && field.offset() == 4 * f &&
           field.datatype() == sensor_msgs::msg::PointField_Constants::FLOAT32;
  }
  if (!ours) return false;
  cloud.stamp(points.header().stamp());
  cloud.seq(seq);
  cloud.count(static_cast<std::uint32_t>(n));
  if (n > 0) {
    std::memcpy(static_cast<void*>(cloud.points().data()), points.data().data(), kPointStep * n);
  }
  const auto& t = pose.transform();
  auto& s = cloud.sensor_pose();
  s.x(static_cast<float>(t.translation().x()));
  s.y(static_cast<float>(t.translation().y()));
  s.z(static_cast<float>(t.translation().z()));
  s.qx(static_cast<float>(t.rotation().x()));
  s.qy(static_cast<float>(t.rotation().y()));
  s.qz(static_cast<float>(t.rotation().z()));
  s.qw(static_cast<float>(t.rotation().w()));
  return true;
}

}  // namespace gpmppi::recording

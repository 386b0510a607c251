#include "bench/bench_ros2.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <memory>
#include <vector>

#include "command.hpp"
#include "gpmppi_msgs/msg/PointCloud.h"
#include "ros2_bridge/conversions.hpp"
#include "runtime/dds/message_types.hpp"
#include "sensor_msgs/msg/PointCloud2.h"

namespace gpmppi::tools {

namespace {

struct Layout {
  const char* name;
  std::uint32_t rows, columns, point_step;
  std::vector<std::pair<const char*, std::uint32_t>> floats;  // float32 fields and offsets
};

// An organised scan with the driver's field layout: points on a 10 m cylinder, one in ten a NaN
// (no return), as drivers that keep the organisation send them.
sensor_msgs::msg::PointCloud2 scan(const Layout& l) {
  sensor_msgs::msg::PointCloud2 m;
  m.header().frame_id("lidar");
  m.height(l.rows);
  m.width(l.columns);
  std::vector<sensor_msgs::msg::PointField> fields;
  for (const auto& [name, offset] : l.floats) {
    sensor_msgs::msg::PointField f;
    f.name(name);
    f.offset(offset);
    f.datatype(7);
    f.count(1);
    fields.push_back(f);
  }
  m.fields(fields);
  m.point_step(l.point_step);
  m.row_step(l.point_step * l.columns);
  m.data().assign(std::size_t{m.row_step()} * l.rows, 0);
  for (std::uint32_t r = 0; r < l.rows; ++r) {
    for (std::uint32_t c = 0; c < l.columns; ++c) {
      const double a = 2 * M_PI * c / l.columns;
      const float xyz[3] = {static_cast<float>(10 * std::cos(a)),
                            static_cast<float>(10 * std::sin(a)),
                            (c + r) % 10 == 0 ? NAN : 0.1f * static_cast<float>(r)};
      std::uint8_t* p = m.data().data() + std::size_t{r} * m.row_step() + c * l.point_step;
      for (int k = 0; k < 3; ++k) std::memcpy(p + l.floats[k].second, &xyz[k], 4);
    }
  }
  m.is_dense(false);
  return m;
}

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  return v[v.size() / 2];
}

}  // namespace

int bench_ros2(int clouds) {
  const Layout layouts[] = {
      {"VLP-16, 16 x 1800 (velodyne_pointcloud: x y z intensity ring time, 32 B)",
       16,
       1800,
       32,
       {{"x", 0}, {"y", 4}, {"z", 8}, {"intensity", 16}}},
      {"128 x 2048 (Ouster: x y z, intensity, t, reflectivity, ring, ambient, range; 48 B)",
       128,
       2048,
       48,
       {{"x", 0}, {"y", 4}, {"z", 8}, {"intensity", 16}}}};
  std::printf(
      "| cloud | points | kept | CDR deserialise ms | read + place ms | total ms |\n"
      "|---|---:|---:|---:|---:|---:|\n");
  auto internal = std::make_unique<gpmppi_msgs::msg::PointCloud>();
  for (const Layout& l : layouts) {
    const sensor_msgs::msg::PointCloud2 m = scan(l);
    eprosima::fastrtps::rtps::SerializedPayload_t payload, scratch;
    runtime::to_cdr(m, payload);
    sensor_msgs::msg::PointCloud2 received;
    std::vector<ros2_bridge::Point> points;
    ros2_bridge::CloudRead read;
    std::vector<double> cdr_ms, convert_ms;
    for (int i = 0; i < clouds; ++i) {
      const auto t0 = std::chrono::steady_clock::now();
      runtime::from_cdr(payload.data, payload.length, received, scratch);
      const auto t1 = std::chrono::steady_clock::now();
      ros2_bridge::read_points(received, internal->points().size(), points, read);
      ros2_bridge::to_internal(points, {0, 1, 2, 0.3}, {}, received.header().stamp(),
                               static_cast<std::uint32_t>(i), *internal);
      const auto t2 = std::chrono::steady_clock::now();
      cdr_ms.push_back(std::chrono::duration<double, std::milli>(t1 - t0).count());
      convert_ms.push_back(std::chrono::duration<double, std::milli>(t2 - t1).count());
    }
    const double a = median(cdr_ms), b = median(convert_ms);
    std::printf("| %s | %zu | %u | %.2f | %.2f | %.2f |\n", l.name, read.total, internal->count(),
                a, b, a + b);
  }
  return 0;
}

namespace {
const bool kBenchRos2 = register_command("bench", "ros2", [](CLI::App& bench) {
  auto clouds = std::make_shared<int>(50);
  auto* cmd = bench.add_subcommand("ros2", "PointCloud2 to the stack's PointCloud, per cloud");
  cmd->add_option("--clouds", *clouds, "clouds per layout")->check(CLI::PositiveNumber);
  return Command{cmd, [clouds] { return bench_ros2(*clouds); }};
});
}  // namespace

}  // namespace gpmppi::tools

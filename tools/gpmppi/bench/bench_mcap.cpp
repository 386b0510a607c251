#include "bench/bench_mcap.hpp"

#include <time.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include "command.hpp"
#include "mcap/reader.hpp"
#include "mcap/writer.hpp"
#include "recording/record_types.hpp"
#include "runtime/dds/message_types.hpp"
#include "runtime/dds/stamp.hpp"
#include "sim/lidar.hpp"
#include "sim/world_file.hpp"

namespace gpmppi::tools {

namespace rt = gpmppi::runtime;
namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;

namespace {

double thread_cpu_s() {
  timespec t{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t);
  return static_cast<double>(t.tv_sec) + 1e-9 * static_cast<double>(t.tv_nsec);
}

// Serializes a message as the recorder does and hands the bytes to write.
template <class T, class Write>
void serialize(const T& m, eprosima::fastrtps::rtps::SerializedPayload_t& payload, Write&& write) {
  rt::to_cdr(m, payload);
  write(payload.data, payload.length);
}

using Clouds = std::vector<std::unique_ptr<gpmppi_msgs::msg::PointCloud>>;

// Ten distinct Forest #1 scans (noise differs), as the sim publishes them.
Clouds forest_clouds() {
  const sim::Scene scene(
      sim::load_world(std::string(GPMPPI_SOURCE_DIR) + "/launch_cfg/worlds/forest1.yaml"));
  sim::Lidar lidar(sim::LidarParams{}, 7);
  Clouds clouds;
  std::vector<sim::LidarPoint> points;
  for (int k = 0; k < 10; ++k) {
    lidar.scan(scene, -5 + 0.3 * k, -8, 0.1 * k, static_cast<std::uint32_t>(k), points);
    auto c = std::make_unique<gpmppi_msgs::msg::PointCloud>();
    c->count(static_cast<std::uint32_t>(points.size()));
    for (std::size_t i = 0; i < points.size(); ++i) {
      c->points()[i].x(points[i].x);
      c->points()[i].y(points[i].y);
      c->points()[i].z(points[i].z);
      c->points()[i].intensity(1);
    }
    clouds.push_back(std::move(c));
  }
  return clouds;
}

// One row of the table: seconds of the recorder's traffic written with this compression, then
// read back.
void bench_compression(const char* name, const std::string& dir, double seconds,
                       const Clouds& clouds) {
  gpmppi_msgs::msg::Odometry odom;
  geometry_msgs::msg::Twist twist;
  sensor_msgs::msg::PointCloud2 points;
  tf2_msgs::msg::TFMessage pose;
  pose.transforms().resize(1);
  eprosima::fastrtps::rtps::SerializedPayload_t payload;
  const std::string path = dir + "/bench_" + name + ".mcap";
  mcap::WriterOptions o;
  o.compression = mcap::compression_names().parse(name);
  const double cpu0 = thread_cpu_s();
  const auto wall0 = Clock::now();
  std::uint64_t bytes = 0;
  {
    mcap::Writer w(path, o);
    const std::uint16_t s = w.add_schema("x", "omgidl", "");
    const std::uint16_t cc = w.add_channel(s, "/gpmppi/points", "cdr", {});
    const std::uint16_t co = w.add_channel(s, "/gpmppi/odom", "cdr", {});
    const std::uint16_t ct = w.add_channel(s, "/cmd_vel", "cdr", {});
    const std::uint16_t cf = w.add_channel(s, "/tf", "cdr", {});
    const int ticks = static_cast<int>(seconds * 30);
    for (int k = 0; k < ticks; ++k) {
      const std::uint64_t t = static_cast<std::uint64_t>(k) * 33'333'333ull;
      auto put = [&](std::uint16_t ch) {
        return [&, ch](const void* d, std::size_t n) {
          w.write(ch, static_cast<std::uint32_t>(k), t, t, d, n);
          bytes += n;
        };
      };
      odom.x(0.01f * static_cast<float>(k));
      serialize(odom, payload, put(co));
      twist.linear().x(0.5 + 1e-3 * k);
      serialize(twist, payload, put(ct));
      if (k % 3 == 0) {  // a cloud as the recorder keeps it: a PointCloud2 and its sensor pose
        recording::to_record(*clouds[static_cast<std::size_t>(k / 3) % clouds.size()], "odom",
                             points, pose.transforms()[0]);
        serialize(pose, payload, put(cf));
        serialize(points, payload, put(cc));
      }
    }
  }
  const double cpu = thread_cpu_s() - cpu0;
  const double wall = std::chrono::duration<double>(Clock::now() - wall0).count();
  const auto file = fs::file_size(path);
  const auto r0 = Clock::now();
  std::uint64_t read = 0;
  {
    mcap::Reader r(path);
    r.read({}, [&](const mcap::Channel&, const mcap::MessageView& m) { read += m.size; });
  }
  const double read_s = std::chrono::duration<double>(Clock::now() - r0).count();
  std::printf("| %s | %.1f | %.1f | %.2f | %.2f | %.0f | %.0f |\n", name,
              static_cast<double>(bytes) / 1e6, static_cast<double>(file) / 1e6, cpu,
              100 * cpu / seconds, static_cast<double>(bytes) / 1e6 / wall,
              static_cast<double>(read) / 1e6 / read_s);
  std::fflush(stdout);
  fs::remove(path);
}

// A big uncompressed file, then only its index: open, summary, statistics.
void bench_big_file(const std::string& dir, double gb, const gpmppi_msgs::msg::PointCloud& cloud) {
  const std::string path = dir + "/bench_big.mcap";
  {
    mcap::WriterOptions o;
    o.compression = mcap::Compression::kNone;
    mcap::Writer w(path, o);
    const std::uint16_t s = w.add_schema("x", "omgidl", "");
    const std::uint16_t cc = w.add_channel(s, "/gpmppi/points", "cdr", {});
    eprosima::fastrtps::rtps::SerializedPayload_t payload;
    serialize(cloud, payload, [&](const void*, std::size_t) {});
    const auto n = static_cast<std::uint64_t>(gb * 1e9 / payload.length);
    for (std::uint64_t k = 0; k < n; ++k)
      w.write(cc, static_cast<std::uint32_t>(k), k, k, payload.data, payload.length);
  }
  std::vector<double> ms;
  std::uint64_t messages = 0;
  std::size_t chunks = 0;
  for (int i = 0; i < 5; ++i) {
    const auto t0 = Clock::now();
    mcap::Reader r(path);
    messages = r.statistics().message_count;
    chunks = r.chunk_indexes().size();
    ms.push_back(std::chrono::duration<double, std::milli>(Clock::now() - t0).count());
  }
  std::sort(ms.begin(), ms.end());
  std::printf(
      "\nOpening a %.2f GB file from its index (%zu chunks, %lu messages): %.2f ms median "
      "of 5\n",
      static_cast<double>(fs::file_size(path)) / 1e9, chunks, static_cast<unsigned long>(messages),
      ms[2]);
  fs::remove(path);
}

}  // namespace

int bench_mcap(double seconds, double big_file_gb) {
  const Clouds clouds = forest_clouds();
  const std::string dir = (fs::temp_directory_path() / "gpmppi_bench_mcap").string();
  fs::create_directories(dir);
  std::printf(
      "Recording %.0f s of 10 Hz clouds of %u points (as PointCloud2 and sensor pose) and 30 Hz "
      "odometry and commands, serialized and written as the recorder does, one core:\n\n",
      seconds, clouds.back()->count());
  std::printf(
      "| compression | messages MB | file MB | write CPU s | CPU %% of a core | write MB/s | "
      "read MB/s |\n|---|---:|---:|---:|---:|---:|---:|\n");
  for (const char* name : {"zstd", "lz4", "none"}) bench_compression(name, dir, seconds, clouds);
  if (big_file_gb > 0) bench_big_file(dir, big_file_gb, *clouds[0]);
  fs::remove_all(dir);
  return 0;
}

namespace {
const bool kBenchMcap = register_command("bench", "mcap", [](CLI::App& bench) {
  auto o = std::make_shared<std::pair<double, double>>(60.0, 1.0);  // seconds, big file GB
  auto* cmd =
      bench.add_subcommand("mcap", "recording cost per compression, read speed, index time");
  cmd->add_option("--seconds", o->first, "seconds of recorded traffic")->check(CLI::PositiveNumber);
  cmd->add_option("--big-gb", o->second, "size of the file whose index is timed (0: skip)")
      ->check(CLI::NonNegativeNumber);
  return Command{cmd, [o] { return bench_mcap(o->first, o->second); }};
});
}  // namespace

}  // namespace gpmppi::tools

#include "cloud_source.hpp"

#include <chrono>
#include <cmath>
#include <cstring>

#include "runtime/component/schedule.hpp"
#include "runtime/component/worker_component.hpp"
#include "runtime/dds/stamp.hpp"
#include "runtime/dds/writer.hpp"

namespace gpmppi::demo {

using gpmppi_msgs::msg::PointCloud;
using gpmppi_msgs::msg::PointXYZI;

std::vector<std::string> CloudSource::Params::validate() const {
  return config::range_violations(*this, "cloud_source");
}

namespace {
class Source final : public runtime::WorkerComponent {
 public:
  Source(runtime::Context& context, const CloudSource::Params& params);

 private:
  void run() override;

  const CloudSource::Params params_;
  runtime::Writer<PointCloud> writer;
  std::vector<PointXYZI> ring;
};
}  // namespace

runtime::ComponentPtr CloudSource::make(runtime::Context& context, const Params& params) {
  return runtime::make_component<Source>(context, params);
}

Source::Source(runtime::Context& context, const CloudSource::Params& params)
    : WorkerComponent(context), params_(params), writer(context.runtime, runtime::topics::kPoints) {
  // 16 beams over +-15 degrees, like a VLP-16 seeing a round room.
  ring.resize(static_cast<std::size_t>(params_.points));
  const int beams = 16;
  const int columns = (params_.points + beams - 1) / beams;
  for (int i = 0; i < params_.points; ++i) {
    const double azimuth = 2 * M_PI * (i / beams) / columns;
    const double elevation = (-15.0 + 2.0 * (i % beams)) * M_PI / 180.0;
    PointXYZI& p = ring[static_cast<std::size_t>(i)];
    p.x(static_cast<float>(params_.radius * std::cos(azimuth)));
    p.y(static_cast<float>(params_.radius * std::sin(azimuth)));
    p.z(static_cast<float>(params_.radius * std::tan(elevation)));
    p.intensity(0.5f);
  }
}

void Source::run() {
  using clock = std::chrono::steady_clock;
  const auto period = std::chrono::duration_cast<clock::duration>(
      std::chrono::duration<double>(1.0 / params_.rate_hz));
  if (params_.wait_for_readers > 0) {
    while (writer.matched_readers() < params_.wait_for_readers) {
      if (!worker_.wait_for(std::chrono::milliseconds(10))) return;
    }
    const auto settled = clock::now() + std::chrono::milliseconds(500);
    while (clock::now() < settled) {
      if (!worker_.wait_until(settled)) return;
    }
  }
  auto next = clock::now();
  std::uint32_t seq = 0;
  while (params_.count == 0 || seq < static_cast<std::uint32_t>(params_.count)) {
    while (clock::now() < next) {
      if (!worker_.wait_until(next)) return;
    }
    runtime::advance(next, period, clock::now());
    const auto now = std::chrono::system_clock::now().time_since_epoch();
    const auto ns = std::chrono::duration_cast<std::chrono::nanoseconds>(now).count();
    const bool sent = writer.publish([&](PointCloud& cloud) {
      runtime::to_stamp(ns, cloud.stamp());
      cloud.seq(seq);
      cloud.count(static_cast<std::uint32_t>(ring.size()));
      auto& pose = cloud.sensor_pose();
      pose.x(0);
      pose.y(0);
      pose.z(0.385f);
      pose.qx(0);
      pose.qy(0);
      pose.qz(0);
      pose.qw(1);
      std::copy(ring.begin(), ring.end(), cloud.points().begin());
    });
    if (sent) ++seq;
  }
}

}  // namespace gpmppi::demo

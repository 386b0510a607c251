#include "cloud_follower.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstring>

#include "runtime/component/diagnostics.hpp"
#include "runtime/component/log.hpp"
#include "runtime/component/worker_component.hpp"
#include "runtime/dds/reader.hpp"
#include "runtime/dds/stamp.hpp"
#include "runtime/dds/writer.hpp"

namespace gpmppi::demo {

using gpmppi_msgs::msg::PointCloud;

std::vector<std::string> CloudFollower::Params::validate() const {
  return config::range_violations(*this, "cloud_follower");
}

namespace {
class Follower final : public runtime::WorkerComponent {
 public:
  Follower(runtime::Context& context, const CloudFollower::Params& params)
      // Diagnostics' cycles: clouds received; dropped: seqs never seen
      : WorkerComponent(context, "cloud_follower"),
        params_(params),
        points(context.runtime, runtime::topics::kPoints, worker_.waker()),
        cmd(context.runtime, runtime::topics::kCmdVel) {}

 private:
  void run() override;

  const CloudFollower::Params params_;
  runtime::Reader<PointCloud> points;
  runtime::Writer<geometry_msgs::msg::Twist> cmd;
  std::int64_t last_seq = -1;
  runtime::Log log{"cloud_follower"};
};
}  // namespace

runtime::ComponentPtr CloudFollower::make(runtime::Context& context, const Params& params) {
  return runtime::make_component<Follower>(context, params);
}

void Follower::run() {
  using clock = std::chrono::steady_clock;
  runtime::CycleStats& stats = report().stats;
  while (worker_.wait_for(std::chrono::milliseconds(200))) {
    points.take([&](const PointCloud& cloud, const runtime::SampleMeta&) {
      const auto t0 = clock::now();
      if (cloud.count() > cloud.points().size()) {
        ++stats.rejected;
        return;
      }
      // Counts every seq never seen, those before the first one received included. A lower seq
      // than the last means the source restarted.
      if (cloud.seq() > last_seq + 1) {
        stats.dropped += static_cast<std::uint64_t>(cloud.seq() - last_seq - 1);
      }
      last_seq = cloud.seq();
      double cx = 0, cy = 0;
      for (std::uint32_t i = 0; i < cloud.count(); ++i) {
        cx += cloud.points()[i].x();
        cy += cloud.points()[i].y();
      }
      if (cloud.count() > 0) {
        cx /= cloud.count();
        cy /= cloud.count();
      }
      const double distance = std::hypot(cx, cy);
      cmd.publish([&](geometry_msgs::msg::Twist& twist) {
        twist.linear().x(std::min(params_.gain * distance, params_.max_speed));
        twist.linear().y(0);
        twist.linear().z(0);
        twist.angular().x(0);
        twist.angular().y(0);
        twist.angular().z(distance > 1e-6 ? std::atan2(cy, cx) : 0.0);
      });
      const double ms = std::chrono::duration<double, std::milli>(clock::now() - t0).count();
      stats.add_cycle(ms);
    });
    report().tick(runtime::wall_ns());
  }
  report().publish(runtime::wall_ns());
  log.say("%u clouds received, %u missing, %u rejected, %.3f ms mean",
          static_cast<unsigned>(stats.cycles), static_cast<unsigned>(stats.dropped),
          static_cast<unsigned>(stats.rejected), stats.cycles ? stats.ms_sum / stats.cycles : 0.0);
}

}  // namespace gpmppi::demo

#include "costmap/costmap_component.hpp"

#include <atomic>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <optional>

#include "costmap/conversions.hpp"
#include "runtime/component/bounds.hpp"
#include "runtime/component/diagnostics.hpp"
#include "runtime/component/log.hpp"
#include "runtime/component/worker_component.hpp"
#include "runtime/dds/reader.hpp"
#include "runtime/dds/stamp.hpp"
#include "runtime/dds/writer.hpp"

namespace gpmppi::costmap {

namespace rt = gpmppi::runtime;
using Clock = std::chrono::steady_clock;

std::vector<std::string> CostmapComponent::Params::validate() const {
  // The core structs word their messages as costmap.<field> too.
  std::vector<std::string> out = mapper.validate();
  rt::Violations v("costmap");
  config::check_ranges(*this, v);
  for (std::string& e : v.take()) out.push_back(std::move(e));
  for (std::string& e : inflation.validate()) out.push_back(std::move(e));
  return out;
}

namespace {

struct Costmap final : rt::WorkerComponent {
  Costmap(rt::Context& c, const CostmapComponent::Params& p)
      // Diagnostics' cycles: clouds inserted; dropped: non-finite points
      : WorkerComponent(c, "costmap"),
        params_(p),
        mapper(p.mapper),
        tracker(p.tracker),
        inflation(p.inflation),
        points(c.runtime, rt::topics::kPoints, worker_.waker()),
        odom(c.runtime, rt::topics::kOdom, worker_.waker()),
        costmap(c.runtime, rt::topics::kCostmap) {
    if (!params_.snapshot.empty() && std::filesystem::path(params_.snapshot).is_relative() &&
        !c.base_dir.empty()) {
      params_.snapshot = (std::filesystem::path(c.base_dir) / params_.snapshot).string();
    }
  }
  void run() override;
  void stopped() override;  ///< writes the snapshot
  void save() override {
    save_requested_ = true;
    worker_.wake();
  }
  void write_snapshot();

  CostmapComponent::Params params_;
  std::atomic<bool> save_requested_{false};
  void publish(std::int64_t stamp_ns, std::int64_t source_ns) {
    costmap->publish([&](gpmppi_msgs::msg::Costmap& m) {
      rt::to_stamp(stamp_ns, m.stamp());
      rt::to_stamp(source_ns, m.source_stamp());
      to_message(map, m);
      to_message(movers, m);
    });
  }

  void refuse(const std::string& what) {
    ++report().stats.rejected;
    log(what, "refused " + what);
  }

  OctoMapper mapper;
  MoverTracker tracker;
  std::vector<Track> movers;  // of the last cloud
  InflationParams inflation;
  Inflator inflator;
  LocalCostmap map;
  std::vector<Point3> world;
  rt::Reader<gpmppi_msgs::msg::PointCloud> points;
  rt::Reader<gpmppi_msgs::msg::Odometry> odom;
  /// Made when the worker starts; in lockstep once the sim's writers are matched (the
  /// planner's waits for this one: docs/design.md, Lockstep).
  rt::LaterWriter<gpmppi_msgs::msg::Costmap> costmap;
  std::int64_t scan_ns = 0;  // the last cloud inserted
  rt::Log log{"costmap"};
};
}  // namespace

rt::ComponentPtr CostmapComponent::make(rt::Context& context, const Params& params) {
  return rt::make_component<Costmap>(context, params);
}

void Costmap::stopped() {
  if (!params_.snapshot.empty()) {
    write_snapshot();
    params_.snapshot.clear();
  }
}

void Costmap::write_snapshot() {
  if (params_.snapshot.empty()) {
    log.say("asked to save, but no snapshot file is set");
  } else if (mapper.write(params_.snapshot)) {
    log.say("OctoMap written to %s", params_.snapshot.c_str());
  } else {
    log.say("cannot write %s", params_.snapshot.c_str());
  }
}

void Costmap::run() {
  if (lockstep() && !worker_.wait_until_true([&] { return points.matched_writers() > 0; })) {
    return;
  }
  costmap.make();
  while (worker_.wait_for(std::chrono::milliseconds(200))) {
    // Every cloud is inserted, oldest first: the map is the sum of what was seen. The loaned
    // cloud is read first and only then (to_world copies it): its writer's segment may be gone
    // by the end of the insertion if the writer's process stops meanwhile.
    points.take([&](const gpmppi_msgs::msg::PointCloud& cloud, const rt::SampleMeta&) {
      const auto t0 = Clock::now();
      const std::int64_t ns = rt::to_ns(cloud.stamp());
      Point3 origin;
      if (auto e = to_world(cloud, world, origin)) return refuse(*e);
      const InsertStats inserted = mapper.insert(world, origin);
      if (inserted.non_finite > 0) {
        report().stats.dropped += inserted.non_finite;
        refuse(std::to_string(inserted.non_finite) + " non-finite points of a cloud");
      }
      mapper.trim(origin.x, origin.y);
      tracker.update(static_cast<double>(ns) * 1e-9, mapper.fresh());
      movers = tracker.movers();
      project(mapper, origin.x, origin.y, params_.size_cells, inflation, inflator, map);
      publish(ns, ns);
      scan_ns = ns;
      report().stats.add_cycle(
          std::chrono::duration<double, std::milli>(Clock::now() - t0).count());
      report().tick(ns);
    });
    if (mode_ == rt::Mode::kRealtime) {
      // Between scans the window follows the robot at the odometry rate; the map is still the
      // last scan's, and its source stamp says so: when clouds stop, the planner sees it age.
      odom.take_latest([&](const gpmppi_msgs::msg::Odometry& o, const rt::SampleMeta&) {
        const float x = o.x(), y = o.y();
        const std::int64_t ns = rt::to_ns(o.stamp());
        if (report().stats.cycles == 0) return;
        // NaN fails both: a pose beyond physical bounds would move the window there.
        if (!(std::abs(x) <= rt::kWorldExtent && std::abs(y) <= rt::kWorldExtent)) {
          return (void)log("odom", "odometry beyond physical bounds refused; the window stays");
        }
        project(mapper, x, y, params_.size_cells, inflation, inflator, map);
        publish(ns, scan_ns);
      });
    } else {
      odom.take([](const gpmppi_msgs::msg::Odometry&, const rt::SampleMeta&) {});
    }
    if (save_requested_.exchange(false)) write_snapshot();
  }
}

}  // namespace gpmppi::costmap

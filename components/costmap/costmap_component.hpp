#pragma once
// The costmap builder as a component: PointCloud (and, in realtime, Odometry) in, Costmap out.
// Lockstep: one costmap per cloud, centred on the sensor, source_stamp = the cloud's stamp.
// Realtime: clouds are inserted as they come; the window follows odometry at its rate.

#include <atomic>
#include <memory>
#include <string>
#include <vector>

#include "runtime/component.hpp"
#include "runtime/params.hpp"
#include "runtime/worker.hpp"

namespace gpmppi::costmap {

class CostmapComponent : public runtime::Component {
 public:
  struct Params {
    double resolution = 0.05;  ///< [m]
    int size_cells = 200;      ///< window side [cells] (120 for the paper's real robot)
    double band_min = 0.4;     ///< obstacle band [m]
    double band_max = 0.6;
    double max_range = 5.0;    ///< [m]
    double keep_radius = 8.0;  ///< the OctoMap is trimmed beyond this [m]
    double prob_hit = 0.7;
    double prob_miss = 0.4;
    double clamp_min = 0.1192;
    double clamp_max = 0.971;
    double inscribed_radius = 0.22;  ///< [m]
    /// [m]; the paper inflates by 0.22 m. Beyond the inscribed radius the cost decays
    /// (nav2's formula); the planner pays it as proximity, and crashes only within 0.22 m.
    double inflation_radius = 0.6;
    double cost_scaling_factor = 3.0;
    std::string snapshot;  ///< write the OctoMap here (.bt) on save() and on stop; "" for none

    template <class V>
    void visit(V& v) {
      v("resolution", resolution);
      v("size_cells", size_cells);
      v("band_min", band_min);
      v("band_max", band_max);
      v("max_range", max_range);
      v("keep_radius", keep_radius);
      v("prob_hit", prob_hit);
      v("prob_miss", prob_miss);
      v("clamp_min", clamp_min);
      v("clamp_max", clamp_max);
      v("inscribed_radius", inscribed_radius);
      v("inflation_radius", inflation_radius);
      v("cost_scaling_factor", cost_scaling_factor);
      v("snapshot", snapshot);
    }
    std::vector<std::string> validate() const;
  };

  CostmapComponent(runtime::Context& context, const Params& params);
  ~CostmapComponent() override;
  void start() override;
  void stop() override;
  /// Writes the OctoMap snapshot from the worker thread, between two clouds.
  void save() override;

 private:
  struct Impl;
  void run();
  void write_snapshot();

  Params params_;
  runtime::Mode mode_;
  runtime::Worker worker_;
  std::atomic<bool> save_requested_{false};
  std::unique_ptr<Impl> impl_;
};

}  // namespace gpmppi::costmap

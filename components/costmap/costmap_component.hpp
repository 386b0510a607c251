#pragma once
// The costmap builder as a component: PointCloud (and, in realtime, Odometry) in, Costmap out.
// Lockstep: one costmap per cloud, centred on the sensor, source_stamp = the cloud's stamp.
// Realtime: clouds are inserted as they come; the window follows odometry at its rate.

#include <atomic>
#include <memory>
#include <string>
#include <vector>

#include "costmap/inflation.hpp"
#include "costmap/octo_mapper.hpp"
#include "runtime/component.hpp"
#include "runtime/params.hpp"
#include "runtime/worker_component.hpp"

namespace gpmppi::costmap {

class CostmapComponent : public runtime::WorkerComponent {
 public:
  /// The core's mapper and inflation params, read flat (costmap.resolution, …), and the window.
  struct Params {
    MapperParams mapper;
    InflationParams inflation;
    int size_cells = 200;  ///< window side [cells] (120 for the paper's real robot)
    std::string snapshot;  ///< write the OctoMap here (.bt) on save() and on stop; "" for none

    template <class V>
    void visit(V& v) {
      v(config::flat, mapper);
      v("size_cells", size_cells, config::in(8, 512, "cells").because("Costmap capacity"));
      v(config::flat, inflation);
      v("snapshot", snapshot);
    }
    std::vector<std::string> validate() const;
  };

  /// What it publishes and subscribes to (DDS-Security permissions, docs/security.md).
  static const runtime::Endpoints& endpoints();

  CostmapComponent(runtime::Context& context, const Params& params);
  ~CostmapComponent() override;
  /// Writes the OctoMap snapshot from the worker thread, between two clouds.
  void save() override;

 private:
  struct Impl;
  void run() override;
  void stopped() override;  ///< writes the snapshot
  void write_snapshot();

  Params params_;
  std::atomic<bool> save_requested_{false};
  std::unique_ptr<Impl> impl_;
};

}  // namespace gpmppi::costmap

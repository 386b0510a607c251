#pragma once
// The costmap builder as a component: PointCloud (and, in realtime, Odometry) in, Costmap out.
// Lockstep: one costmap per cloud, centred on the sensor, source_stamp = the cloud's stamp, with
// the movers tracked up to that cloud.
// Realtime: clouds are inserted as they come; the window follows odometry at its rate.

#include <memory>
#include <string>
#include <vector>

#include "costmap/inflation.hpp"
#include "costmap/mover_tracker.hpp"
#include "costmap/octo_mapper.hpp"
#include "runtime/component/component.hpp"
#include "runtime/component/params.hpp"

namespace gpmppi::costmap {

struct CostmapComponent {
  /// The core's mapper, inflation and tracker params, read flat (costmap.resolution, …), and the
  /// window.
  struct Params {
    MapperParams mapper;
    InflationParams inflation;
    TrackerParams tracker;
    int size_cells = 200;  ///< window side [cells] (120 for the paper's real robot)
    std::string snapshot;  ///< write the OctoMap here (.bt) on save() and on stop; "" for none

    template <class V>
    void visit(V& v) {
      v(config::flat, mapper);
      v("size_cells", size_cells, config::in(8, 512, "cells").because("Costmap capacity"));
      v(config::flat, inflation);
      v(config::flat, tracker);
      v("snapshot", snapshot);
    }
    std::vector<std::string> validate() const;
  };
  /// The component, not started. Its save() writes the OctoMap snapshot from the worker thread,
  /// between two clouds; so does its stop().
  static runtime::ComponentPtr make(runtime::Context& context, const Params& params);
};

}  // namespace gpmppi::costmap

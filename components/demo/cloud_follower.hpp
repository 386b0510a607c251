#pragma once
// Demo component: turns each point cloud into a derived message, a Twist on rt/cmd_vel steering at
// the cloud's centroid, and reports what it received (count, gaps in seq) on rt/gpmppi/diagnostics.

#include <memory>
#include <string>
#include <vector>

#include "runtime/component/component.hpp"
#include "runtime/component/params.hpp"

namespace gpmppi::demo {

struct CloudFollower {
  struct Params {
    double gain = 0.5;       ///< linear speed per metre of centroid distance [1/s]
    double max_speed = 1.5;  ///< [m/s]

    template <class V>
    void visit(V& v) {
      using namespace config;
      v("gain", gain, gt(0, "1/s"));
      v("max_speed", max_speed, gt(0, "m/s"));
    }
    std::vector<std::string> validate() const;
  };
  static runtime::ComponentPtr make(runtime::Context& context, const Params& params);
};

}  // namespace gpmppi::demo

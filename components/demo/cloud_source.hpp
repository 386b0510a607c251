#pragma once
// Demo component: publishes a synthetic ring-shaped point cloud at a fixed rate, to exercise the
// plumbing (loans, launch layouts) until the simulator lands.

#include <memory>
#include <string>
#include <vector>

#include "runtime/component/component.hpp"
#include "runtime/component/params.hpp"

namespace gpmppi::demo {

struct CloudSource {
  struct Params {
    double rate_hz = 10.0;  ///< clouds per second [Hz]
    int points = 28800;     ///< points per cloud (VLP-16: 16 beams x 1,800 columns)
    int count = 0;          ///< clouds to publish, then stop publishing; 0 = no limit
    double radius = 5.0;    ///< ring radius [m]
    /// Readers of rt/gpmppi/points to wait for before the first cloud; 0 = publish at once, as a
    /// sensor does. Tests that count every cloud set it: a volatile reader misses what was written
    /// before it matched the writer, and it matches a little after the writer has matched it, so
    /// the source also lets 0.5 s pass once the readers are there.
    int wait_for_readers = 0;

    template <class V>
    void visit(V& v) {
      using namespace config;
      v("rate_hz", rate_hz, in_above(0, 1000, "Hz"));
      v("points", points, in(1, 65536).because("PointCloud capacity"));
      v("count", count, ge(0));
      v("radius", radius, gt(0, "m"));
      v("wait_for_readers", wait_for_readers, ge(0));
    }
    std::vector<std::string> validate() const;
  };
  static runtime::ComponentPtr make(runtime::Context& context, const Params& params);
};

}  // namespace gpmppi::demo

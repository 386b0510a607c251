#pragma once
// The GP-subgoal recommender as a component: PointCloud and Goal in; Subgoal (with every
// candidate and its cost, or NO_FRONTIER) and Surface out, one each per cloud, with the cloud's
// stamp as source_stamp. Lockstep takes every cloud in order; realtime the latest.

#include <memory>
#include <string>
#include <vector>

#include "perception/recommender.hpp"
#include "runtime/component/component.hpp"
#include "runtime/component/params.hpp"

namespace gpmppi::perception {

struct PerceptionComponent {
  struct Params {
    /// The fit's mode, the SGP, the surface, the frontiers and J_gp (mode, inducing_points, r_oc,
    /// k_m, …).
    RecommenderParams recommender;

    template <class V>
    void visit(V& v) {
      v(config::flat, recommender);
    }
    std::vector<std::string> validate() const;
  };
  /// The component, not started.
  static runtime::ComponentPtr make(runtime::Context& context, const Params& params);
};

}  // namespace gpmppi::perception

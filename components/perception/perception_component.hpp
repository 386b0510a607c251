#pragma once
// The GP-subgoal recommender as a component: PointCloud and Goal in; Subgoal (with every
// candidate and its cost, or NO_FRONTIER) and Surface out, one each per cloud, with the cloud's
// stamp as source_stamp. Lockstep takes every cloud in order; realtime the latest.

#include <memory>
#include <string>
#include <vector>

#include "perception/recommender.hpp"
#include "runtime/component.hpp"
#include "runtime/params.hpp"

namespace gpmppi::perception {

struct PerceptionComponent {
  struct Params {
    std::string mode = "fixed";  ///< fixed (the authors' code), hyper, full (the paper)
    /// The SGP, the surface, the frontiers and J_gp (flat keys: inducing_points, r_oc, k_m, …).
    RecommenderParams recommender;

    template <class V>
    void visit(V& v) {
      v("mode", mode, config::choice(fit_mode_names()));
      v(config::flat, recommender);
    }
    std::vector<std::string> validate() const;
  };

  static const runtime::Endpoints& endpoints();
  /// The component, not started.
  static runtime::ComponentPtr make(runtime::Context& context, const Params& params);
};

}  // namespace gpmppi::perception

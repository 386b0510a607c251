#pragma once
// The GP-subgoal recommender as a component: PointCloud and Goal in; Subgoal (with every
// candidate and its cost, or NO_FRONTIER) and Surface out, one each per cloud, with the cloud's
// stamp as source_stamp. Lockstep takes every cloud in order; realtime the latest.

#include <memory>
#include <string>
#include <vector>

#include "runtime/component.hpp"
#include "runtime/params.hpp"
#include "runtime/worker_component.hpp"

namespace gpmppi::perception {

class PerceptionComponent : public runtime::WorkerComponent {
 public:
  struct Params {
    std::string mode = "fixed";  ///< fixed (the authors' code), hyper, full (the paper)
    int inducing_points = 400;
    int max_iterations = 5;  ///< L-BFGS iterations per scan (hyper, full)
    double r_oc = 5.0;       ///< [m]
    int lidar_columns = 1800;
    int azimuth_step = 3;
    double min_elevation = -0.27;  ///< training band [rad]
    double max_elevation = 0.27;
    double k_m = 1.0;  ///< V_th = k_m * mean variance (the paper: 0.4; see README)
    int min_cells = 25;
    double k_dst = 5, k_dir = 4;
    double var = 0.7, lengthscale_azimuth = 0.09, lengthscale_elevation = 0.11, alpha = 10;
    double white = 0.005, likelihood_variance = 1.0;

    template <class V>
    void visit(V& v) {
      v("mode", mode);
      v("inducing_points", inducing_points);
      v("max_iterations", max_iterations);
      v("r_oc", r_oc);
      v("lidar_columns", lidar_columns);
      v("azimuth_step", azimuth_step);
      v("min_elevation", min_elevation);
      v("max_elevation", max_elevation);
      v("k_m", k_m);
      v("min_cells", min_cells);
      v("k_dst", k_dst);
      v("k_dir", k_dir);
      v("var", var);
      v("lengthscale_azimuth", lengthscale_azimuth);
      v("lengthscale_elevation", lengthscale_elevation);
      v("alpha", alpha);
      v("white", white);
      v("likelihood_variance", likelihood_variance);
    }
    std::vector<std::string> validate() const;
  };

  /// What it publishes and subscribes to (DDS-Security permissions, docs/security.md).
  static const runtime::Endpoints& endpoints();

  PerceptionComponent(runtime::Context& context, const Params& params);
  ~PerceptionComponent() override;

 private:
  struct Impl;
  void run() override;

  Params params_;
  std::unique_ptr<Impl> impl_;
};

}  // namespace gpmppi::perception

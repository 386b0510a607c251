#pragma once
// The GP-subgoal recommender (Algorithm 1, GP-SubgoalRecommender): occupancy surface, SGP fit
// (fixed, hyper-parameters, or hyper-parameters and inducing inputs, warm-started scan to scan),
// variance surface, frontiers, subgoal by J_gp = k_dst d + k_dir theta^2, goal-visible shortcut.

#include <optional>
#include <string>
#include <vector>

#include "config/field.hpp"
#include "perception/frontiers.hpp"
#include "perception/occupancy_surface.hpp"
#include "sgp/sgpr.hpp"

namespace gpmppi::perception {

enum class FitMode {
  kFixed,  ///< the authors' released code: no optimisation
  kHyper,  ///< hyper-parameters only
  kFull,   ///< hyper-parameters and inducing inputs (the paper)
};
/// "fixed", "hyper", "full", in the order of FitMode.
const std::vector<std::string>& fit_mode_names();
/// One of fit_mode_names(); throws std::invalid_argument otherwise.
FitMode parse_fit_mode(const std::string& name);

struct RecommenderParams {
  SurfaceParams surface;
  Grid grid;
  FrontierParams frontiers;
  int inducing = 400;              ///< inducing points m (every floor(n/m)-th azimuth-sorted point)
  FitMode mode = FitMode::kFixed;  ///< fixed (the authors' code), hyper, full (the paper)
  int max_iterations = 5;          ///< L-BFGS iterations per scan (hyper, full)
  sgp::Hyper hyper;                ///< initial (fixed mode: constant) hyper-parameters
  double k_dst = 5, k_dir = 4;     ///< J_gp weights

  RecommenderParams() { hyper.lengthscales = {0.09, 0.11}; }
  template <class V>
  void visit(V& v) {
    using namespace config;
    v("mode", mode, choice(fit_mode_names()));
    v("inducing_points", inducing, in(2, 4000));
    v("max_iterations", max_iterations, ge(0));
    v(flat, surface);
    v(flat, frontiers);
    v("k_dst", k_dst, ge(0, "1/m"));
    v("k_dir", k_dir, ge(0, "1/rad^2"));
    v(flat, hyper);
  }

  /// Messages name the keys: "recommender.inducing_points (1) must be …".
  std::vector<std::string> validate() const;
};

/// Sorts the rows of X (and y with them) by azimuth, ties by position.
void sort_by_azimuth(Eigen::MatrixXd& X, Eigen::VectorXd& y);

/// Inducing inputs from points in azimuth order: one in every floor(n / m) (the authors' choice).
/// The points of one column share their azimuth, and which of them a pick takes is left to the
/// order of ties, which would take the same beam in every column and leave the other elevations
/// without inducing inputs; so each pick takes a beam of its column by the golden-ratio sequence.
Eigen::MatrixXd pick_inducing(const Eigen::MatrixXd& sorted, int m);

struct Candidate {
  double x = 0, y = 0;  ///< world [m]
  double azimuth = 0;   ///< relative to the robot's heading [rad]
  double cost = 0;      ///< J_gp
};

/// The values of Subgoal's status (idl/gpmppi_msgs/msg/Subgoal.idl); from kBadInput on there is
/// no subgoal, for the reason named.
enum class Status {
  kNoFrontier = 0,
  kFrontier = 1,
  kGoalVisible = 2,
  kBadInput = 4,      ///< a non-finite pose or goal
  kTooFewPoints = 5,  ///< fewer than two returns within r_oc
  kFitFailed = 6,     ///< the SGP stayed singular with its jitter raised, or gave non-finite values
};

struct Recommendation {
  Status status = Status::kNoFrontier;
  double x = 0, y = 0;  ///< the subgoal (world) unless kNoFrontier
  int selected = -1;    ///< index into candidates for kFrontier
  std::vector<Candidate> candidates;
  std::vector<Frontier> frontiers;
  std::vector<double> mean, variance;  ///< over the grid
  double threshold = 0;                ///< V_th
  int points = 0, inducing = 0, iterations = 0;
  int fits = 0, gradients = 0;  ///< evaluations of the bound, and of its gradient, this scan
  double surface_ms = 0, fit_ms = 0, predict_ms = 0, frontiers_ms = 0;  ///< stage times
};

class Recommender {
 public:
  explicit Recommender(const RecommenderParams& params);
  /// One scan, points in the sensor frame, taken at the robot pose (x, y, yaw); the goal in the
  /// world frame.
  const Recommendation& update(const std::vector<SensorPoint>& points, double x, double y,
                               double yaw, double goal_x, double goal_y);
  const RecommenderParams& params() const { return params_; }
  const sgp::Hyper& hyper() const { return hyper_; }
  /// Forgets the warm start: the next scan is fitted from the initial hyper-parameters, as the
  /// first one was (the model's buffers are kept).
  void reset() { hyper_ = params_.hyper; }

 private:
  // False when the model is unusable (the factorisations failed).
  bool fit(const Eigen::MatrixXd& X, const Eigen::VectorXd& y, Eigen::MatrixXd& Z);
  void recommend(double x, double y, double yaw, double goal_x, double goal_y);

  RecommenderParams params_;
  sgp::Hyper hyper_;  // warm start: the last scan's optimum
  sgp::Sgpr model_;
  Eigen::MatrixXd grid_points_;
  Recommendation out_;
};

}  // namespace gpmppi::perception

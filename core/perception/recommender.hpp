#pragma once
// The GP-subgoal recommender (Algorithm 1, GP-SubgoalRecommender): occupancy surface, SGP fit,
// variance surface, frontiers, subgoal by J_gp = k_dst d + k_dir theta^2, goal-visible shortcut.
// Every scan is fitted at fixed values; in hyper and full mode an optimiser on its own thread
// improves them (hyper-parameters, and in full mode the inducing inputs) from a scan, warm-started,
// and hands its result over every refresh_scans scans: the scan that hands over waits for it if it
// is late, so that what each scan is fitted with depends on the scan count alone, never on timing.

#include <future>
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
  int max_iterations = 5;          ///< L-BFGS iterations per optimisation (hyper, full)
  int refresh_scans = 5;           ///< scans between the optimiser's hand-overs (hyper, full)
  sgp::Hyper hyper;                ///< initial (fixed mode: constant) hyper-parameters
  double k_dst = 5, k_dir = 4;     ///< J_gp weights

  RecommenderParams() { hyper.lengthscales = {0.09, 0.11}; }
  template <class V>
  void visit(V& v) {
    using namespace config;
    v("mode", mode, choice(fit_mode_names()));
    v("inducing_points", inducing, in(2, 4000));
    v("max_iterations", max_iterations, ge(0));
    v("refresh_scans", refresh_scans, in(1, 1000));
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
  int points = 0, inducing = 0;
  double surface_ms = 0, fit_ms = 0, predict_ms = 0, frontiers_ms = 0;  ///< stage times
  /// The optimiser's result this scan took up (hyper, full), else all zero: its L-BFGS
  /// iterations, evaluations of the bound and of its gradient, its run time on its own thread,
  /// and how long this scan waited for it.
  struct Handover {
    bool taken = false;
    int iterations = 0, fits = 0, gradients = 0;
    double optimise_ms = 0, wait_ms = 0;
  } handover;
};

/// What one optimisation of the bound gives (hyper, full).
struct Optimised {
  bool ok = false;  ///< false when the model was unusable at the end
  sgp::Hyper hyper;
  Eigen::MatrixXd inducing;
  int iterations = 0, fits = 0, gradients = 0;
  double ms = 0;
};
/// Minimises -ELBO of the scan (X in azimuth order, y) over log(var, l0, l1, alpha, s), and over
/// the inducing inputs Z when full, from (hyper, Z); at most max_iterations L-BFGS iterations.
Optimised optimise(const Eigen::MatrixXd& X, const Eigen::VectorXd& y, const Eigen::MatrixXd& Z,
                   const sgp::Hyper& hyper, bool full, int max_iterations);

class Recommender {
 public:
  explicit Recommender(const RecommenderParams& params);
  ~Recommender();
  /// One scan, points in the sensor frame, taken at the robot pose (x, y, yaw); the goal in the
  /// world frame.
  const Recommendation& update(const std::vector<SensorPoint>& points, double x, double y,
                               double yaw, double goal_x, double goal_y);
  const RecommenderParams& params() const { return params_; }
  const sgp::Hyper& hyper() const { return hyper_; }
  /// Forgets what the optimiser learnt (a running optimisation is waited for and dropped): the
  /// next scan is fitted from the initial values and counts as the first (the model's buffers are
  /// kept).
  void reset();

 private:
  // At every refresh_scans-th scan: takes up the running optimisation's result (waiting for it)
  // and returns true, for this scan to start the next.
  bool hand_over();
  // What a scan is fitted at: the last hand-over's inducing inputs in full mode, else X's picks.
  Eigen::MatrixXd inducing_for(const Eigen::MatrixXd& X) const;
  void recommend(double x, double y, double yaw, double goal_x, double goal_y);

  RecommenderParams params_;
  sgp::Hyper hyper_;          // what every scan is fitted with: the last hand-over's
  Eigen::MatrixXd inducing_;  // full mode: the last hand-over's inducing inputs, else empty
  long scans_ = 0;            // fitted since the start or the last reset
  std::future<Optimised> optimising_;
  sgp::Sgpr model_;
  Eigen::MatrixXd grid_points_;
  Recommendation out_;
};

}  // namespace gpmppi::perception

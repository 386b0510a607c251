#include "perception/recommender.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <numeric>
#include <stdexcept>

#include "config/enum_names.hpp"
#include "config/violations.hpp"
#include "sgp/lbfgs.hpp"

namespace gpmppi::perception {

namespace {
const config::EnumNames<FitMode>& names() {
  static const config::EnumNames<FitMode> n{"mode", {"fixed", "hyper", "full"}};
  return n;
}
}  // namespace

const std::vector<std::string>& fit_mode_names() { return names().all(); }

FitMode parse_fit_mode(const std::string& name) { return names().parse(name); }

std::vector<std::string> RecommenderParams::validate() const {
  config::Violations check("recommender");
  config::check_ranges(*this, check);
  check.flat(surface.validate());
  check.flat(frontiers.validate());
  config::Violations of_hyper("hyper");
  config::check_ranges(hyper, of_hyper);
  check.flat(of_hyper.take());
  check.require(grid.azimuths >= 3 && grid.elevations >= 1, "grid", grid.azimuths,
                "at least 3 x 1");
  return check.take();
}

void sort_by_azimuth(Eigen::MatrixXd& X, Eigen::VectorXd& y) {
  const std::vector<Eigen::Index> order = sgp::azimuth_order(X);
  Eigen::MatrixXd Xs(X.rows(), 2);
  Eigen::VectorXd ys(X.rows());
  for (Eigen::Index i = 0; i < X.rows(); ++i) {
    Xs.row(i) = X.row(order[static_cast<std::size_t>(i)]);
    ys[i] = y[order[static_cast<std::size_t>(i)]];
  }
  X.swap(Xs);
  y.swap(ys);
}

Eigen::MatrixXd pick_inducing(const Eigen::MatrixXd& sorted, int m) {
  const Eigen::Index n = sorted.rows();
  const Eigen::Index stride = std::max<Eigen::Index>(1, n / std::max(1, m));
  const Eigen::Index count = std::min<Eigen::Index>(m, (n + stride - 1) / stride);
  Eigen::MatrixXd Z(count, 2);
  for (Eigen::Index i = 0; i < count; ++i) {
    // The points sharing the azimuth of the i-th pick (one column's beams), and one of them by the
    // golden-ratio sequence, so that successive picks spread over the elevations.
    Eigen::Index lo = i * stride, hi = lo + 1;
    while (lo > 0 && sorted(lo - 1, 0) == sorted(lo, 0)) --lo;
    while (hi < n && sorted(hi, 0) == sorted(lo, 0)) ++hi;
    const double phase = std::fmod(0.6180339887498949 * static_cast<double>(i), 1.0);
    Z.row(i) = sorted.row(lo + static_cast<Eigen::Index>(phase * static_cast<double>(hi - lo)));
  }
  return Z;
}

Recommender::Recommender(const RecommenderParams& params) : params_(params), hyper_(params.hyper) {
  const Grid& g = params_.grid;
  grid_points_.resize(g.size(), 2);
  for (int a = 0; a < g.azimuths; ++a) {
    for (int e = 0; e < g.elevations; ++e) {
      grid_points_(a * g.elevations + e, 0) = g.azimuth(a);
      grid_points_(a * g.elevations + e, 1) = g.elevation(e);
    }
  }
}

Recommender::~Recommender() {
  if (optimising_.valid()) optimising_.wait();
}

void Recommender::reset() {
  if (optimising_.valid()) optimising_.get();
  hyper_ = params_.hyper;
  inducing_.resize(0, 2);
  scans_ = 0;
}

Optimised optimise(const Eigen::MatrixXd& X, const Eigen::VectorXd& y, const Eigen::MatrixXd& Z,
                   const sgp::Hyper& hyper, bool full, int max_iterations) {
  const auto t0 = std::chrono::steady_clock::now();
  Optimised out;
  sgp::Sgpr model;  // its own: the scans' fits go on beside it
  const Eigen::Index m = Z.rows(), k = 5 + (full ? 2 * m : 0);
  Eigen::VectorXd theta(k);
  theta << std::log(hyper.var), std::log(hyper.lengthscales[0]), std::log(hyper.lengthscales[1]),
      std::log(hyper.alpha), std::log(hyper.likelihood_variance);
  if (full) {
    for (Eigen::Index i = 0; i < m; ++i) {
      theta[5 + 2 * i] = Z(i, 0);
      theta[6 + 2 * i] = Z(i, 1);
    }
  }
  auto unpack = [&](const Eigen::VectorXd& t, sgp::Hyper& h, Eigen::MatrixXd& z) {
    h = hyper;
    h.var = std::exp(t[0]);
    h.lengthscales = {std::exp(t[1]), std::exp(t[2])};
    h.alpha = std::exp(t[3]);
    h.likelihood_variance = std::exp(t[4]);
    z = Z;
    if (full) {
      for (Eigen::Index i = 0; i < m; ++i) z.row(i) << t[5 + 2 * i], t[6 + 2 * i];
    }
  };
  Eigen::VectorXd fitted_at;  // the model holds the fit at this point
  double fitted_value = 0;
  auto objective = [&](const Eigen::VectorXd& t, Eigen::VectorXd* grad) {
    sgp::Hyper h;
    Eigen::MatrixXd z;
    unpack(t, h, z);
    if (fitted_at.size() != t.size() || fitted_at != t) {
      fitted_at = t;
      ++out.fits;
      fitted_value =
          model.fit(X, y, z, h) ? -model.elbo() : std::numeric_limits<double>::infinity();
    }
    if (grad == nullptr || !std::isfinite(fitted_value)) return fitted_value;
    const sgp::Gradient g = model.gradient();
    ++out.gradients;
    // d(-F)/d(log p) = -p dF/dp.
    grad->resize(k);
    *grad << -h.var * g.var, -h.lengthscales[0] * g.lengthscales[0],
        -h.lengthscales[1] * g.lengthscales[1], -h.alpha * g.alpha,
        -h.likelihood_variance * g.likelihood_variance;
    if (full) {
      for (Eigen::Index i = 0; i < m; ++i) {
        (*grad)[5 + 2 * i] = -g.Z(i, 0);
        (*grad)[6 + 2 * i] = -g.Z(i, 1);
      }
    }
    return fitted_value;
  };
  out.iterations = sgp::minimize_lbfgs(objective, theta, max_iterations);
  unpack(theta, out.hyper, out.inducing);
  if (fitted_at != theta) {
    ++out.fits;
    fitted_value =
        model.fit(X, y, out.inducing, out.hyper) ? 0.0 : std::numeric_limits<double>::infinity();
  }
  out.ok = std::isfinite(fitted_value);
  out.ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
  return out;
}

bool Recommender::hand_over() {
  if (params_.mode == FitMode::kFixed || params_.max_iterations == 0) return false;
  if (scans_++ % params_.refresh_scans != 0) return false;
  auto& h = out_.handover;
  if (optimising_.valid()) {
    const auto t0 = std::chrono::steady_clock::now();
    const Optimised o = optimising_.get();
    h.wait_ms =
        std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
    h.taken = true;
    h.iterations = o.iterations;
    h.fits = o.fits;
    h.gradients = o.gradients;
    h.optimise_ms = o.ms;
    if (o.ok) {
      hyper_ = o.hyper;
      if (params_.mode == FitMode::kFull) inducing_ = o.inducing;
    }
  }
  return true;
}

Eigen::MatrixXd Recommender::inducing_for(const Eigen::MatrixXd& X) const {
  return inducing_.rows() > 0 ? inducing_ : pick_inducing(X, params_.inducing);
}

const Recommendation& Recommender::update(const std::vector<SensorPoint>& points, double x,
                                          double y, double yaw, double goal_x, double goal_y) {
  Recommendation& r = out_;
  r.candidates.clear();
  r.frontiers.clear();
  r.status = Status::kNoFrontier;
  r.selected = -1;
  using Clock = std::chrono::steady_clock;
  auto since = [](Clock::time_point t0) {
    return std::chrono::duration<double, std::milli>(Clock::now() - t0).count();
  };
  auto t0 = Clock::now();
  Eigen::MatrixXd X;
  Eigen::VectorXd t;
  r.points = occupancy_surface(points, params_.surface, X, t);
  r.surface_ms = since(t0);
  r.fit_ms = r.predict_ms = r.frontiers_ms = 0;
  r.inducing = 0;
  r.handover = {};
  r.threshold = 0;
  const int rows = static_cast<int>(X.rows());  // with the seam copies
  const Grid& g = params_.grid;
  r.mean.assign(static_cast<std::size_t>(g.size()), 0.0);
  r.variance.assign(static_cast<std::size_t>(g.size()), hyper_.var + hyper_.white);
  const bool finite_input = std::isfinite(x) && std::isfinite(y) && std::isfinite(yaw) &&
                            std::isfinite(goal_x) && std::isfinite(goal_y);
  if (!finite_input) {
    r.status = Status::kBadInput;
    return r;
  }
  const double goal_distance = std::hypot(goal_x - x, goal_y - y);
  const double r_oc = params_.surface.r_oc;
  if (rows < 2) {
    // Nothing within r_oc: free all round, so a goal that near is in sight; nothing to learn.
    r.status = Status::kTooFewPoints;
    if (goal_distance < r_oc) {
      r.status = Status::kGoalVisible;
      r.x = goal_x;
      r.y = goal_y;
    }
    return r;
  }
  sort_by_azimuth(X, t);  // once, so that no fit of the optimiser sorts again
  const bool optimise_this = hand_over();
  const Eigen::MatrixXd Z = inducing_for(X);
  if (optimise_this) {
    optimising_ = std::async(std::launch::async, optimise, X, t, Z, hyper_,
                             params_.mode == FitMode::kFull, params_.max_iterations);
  }
  r.inducing = static_cast<int>(Z.rows());
  t0 = Clock::now();
  const bool fitted = model_.fit(X, t, Z, hyper_);
  r.fit_ms = since(t0);
  t0 = Clock::now();
  Eigen::VectorXd mean, var;
  if (fitted) model_.predict(grid_points_, mean, var);
  r.predict_ms = since(t0);
  if (!fitted || !mean.allFinite() || !var.allFinite()) {
    reset();  // start the next scan afresh rather than from where this failed
    r.status = Status::kFitFailed;
    return r;
  }
  for (int i = 0; i < g.size(); ++i) {
    r.mean[static_cast<std::size_t>(i)] = mean[i];
    r.variance[static_cast<std::size_t>(i)] = var[i];
  }
  recommend(x, y, yaw, goal_x, goal_y);
  return r;
}

// The frontiers of the fitted surface, and what to steer to: the goal when nothing stands between
// it and the robot within the free radius there, else the frontier of least J_gp.
void Recommender::recommend(double x, double y, double yaw, double goal_x, double goal_y) {
  Recommendation& r = out_;
  const auto t0 = std::chrono::steady_clock::now();
  r.threshold = find_frontiers(params_.grid, r.variance, params_.frontiers, r.frontiers);
  const double goal_distance = std::hypot(goal_x - x, goal_y - y);
  const double goal_azimuth = std::remainder(std::atan2(goal_y - y, goal_x - x) - yaw, 2 * M_PI);
  const double r_oc = params_.surface.r_oc;
  Eigen::MatrixXd q(1, 2);
  q << goal_azimuth, 0.0;
  Eigen::VectorXd q_mean, q_var;
  model_.predict(q, q_mean, q_var);
  if (goal_distance < std::clamp(r_oc - q_mean[0], 0.0, r_oc)) {
    r.status = Status::kGoalVisible;
    r.x = goal_x;
    r.y = goal_y;
  }
  double best = std::numeric_limits<double>::infinity();
  for (const Frontier& f : r.frontiers) {
    Candidate c;
    c.azimuth = f.azimuth;
    const double world = yaw + f.azimuth, h = r_oc * std::cos(f.elevation);
    c.x = x + h * std::cos(world);
    c.y = y + h * std::sin(world);
    c.cost = params_.k_dst * std::hypot(c.x - goal_x, c.y - goal_y) +
             params_.k_dir * f.azimuth * f.azimuth;
    if (c.cost < best) {
      best = c.cost;
      r.selected = static_cast<int>(r.candidates.size());
    }
    r.candidates.push_back(c);
  }
  r.frontiers_ms =
      std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
  if (r.status != Status::kGoalVisible && r.selected >= 0) {
    r.status = Status::kFrontier;
    r.x = r.candidates[static_cast<std::size_t>(r.selected)].x;
    r.y = r.candidates[static_cast<std::size_t>(r.selected)].y;
  }
}

}  // namespace gpmppi::perception

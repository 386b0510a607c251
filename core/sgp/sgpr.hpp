#pragma once
// A variational sparse GP regression (Titsias 2009; the collapsed bound of GPflow's SGPR) with a
// Rational Quadratic kernel on 2D inputs, written on Eigen, with analytic gradients.
//
//   k(x, x') = var (1 + r^2 / (2 alpha))^(-alpha),  r^2 = sum_d ((x_d - x'_d) / l_d)^2
//   Kuu = k(Z, Z) + (white + jitter) I,  Kuf = k(Z, X),  diag Kff = var + white
//   y = mean + f + e,  e ~ N(0, s)
//
// ELBO = log N(y | mean, Qff + s I) - tr(Kff - Qff) / (2 s),  Qff = Kfu Kuu^-1 Kuf.

#include <Eigen/Dense>

namespace gpmppi::sgp {

struct Hyper {
  double var = 0.7;                          ///< RQ variance
  Eigen::Vector2d lengthscales{0.09, 0.11};  ///< (azimuth, elevation) [rad]
  double alpha = 10;                         ///< RQ shape
  double likelihood_variance = 1.0;          ///< s
  double white = 0.005;                      ///< white-noise kernel variance
  double mean = 0;                           ///< constant mean
  double jitter = 1e-6;                      ///< added to Kuu's diagonal
};

/// Gradients of the ELBO with respect to each parameter (not their logarithms) and Z (m x 2).
struct Gradient {
  double var = 0;
  Eigen::Vector2d lengthscales = Eigen::Vector2d::Zero();
  double alpha = 0, likelihood_variance = 0, white = 0, mean = 0;
  Eigen::MatrixXd Z;
};

/// Builds the model on (X: n x 2, y: n, Z: m x 2). Keeps its factorisations for prediction.
class Sgpr {
 public:
  Sgpr() = default;
  /// Returns false when Kuu or B is not positive definite (the model is then unusable).
  bool fit(const Eigen::MatrixXd& X, const Eigen::VectorXd& y, const Eigen::MatrixXd& Z,
           const Hyper& hyper);

  double elbo() const { return elbo_; }
  /// The ELBO's gradient at the fitted point.
  Gradient gradient() const;
  /// Latent mean and variance (white included, as GPflow's predict_f) at the rows of Xs.
  void predict(const Eigen::MatrixXd& Xs, Eigen::VectorXd& mean, Eigen::VectorXd& var) const;

  const Hyper& hyper() const { return hyper_; }

 private:
  Hyper hyper_;
  Eigen::MatrixXd X_, Z_, Kuu_, Kuf_, P_;
  Eigen::VectorXd err_;
  Eigen::LLT<Eigen::MatrixXd> luu_, lb_;
  Eigen::VectorXd c_;  // LB^-1 L^-1 Kuf err / s
  double elbo_ = 0;
};

/// The RQ kernel matrix between the rows of A and B (no white term).
Eigen::MatrixXd rq_kernel(const Eigen::MatrixXd& A, const Eigen::MatrixXd& B, const Hyper& h);

}  // namespace gpmppi::sgp

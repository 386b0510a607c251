#pragma once
// A variational sparse GP regression (Titsias 2009; the collapsed bound of GPflow's SGPR) with a
// Rational Quadratic kernel on 2D inputs, written on Eigen, with analytic gradients.
//
//   k(x, x') = var (1 + r^2 / (2 alpha))^(-alpha),  r^2 = sum_d ((x_d - x'_d) / l_d)^2
//   Kuu = k(Z, Z) + (white + jitter) I,  Kuf = k(Z, X),  diag Kff = var + white
//   y = mean + f + e,  e ~ N(0, s)
//
// ELBO = log N(y | mean, Qff + s I) - tr(Kff - Qff) / (2 s),  Qff = Kfu Kuu^-1 Kuf.
//
// Kuf is kept as bands along the first input (the azimuth): with X and Z sorted by it, a block of
// consecutive points only sees the inducing inputs within the azimuth at which k falls under
// cutoff x var. A LiDAR scan spans 2 pi in azimuth over some 70 lengthscales, so the bands hold a
// quarter of Kuf (cutoff 1e-6) and the m^2 n products shrink by more. cutoff 0 keeps every
// entry (GPflow exactly).
//
// The bands may be evaluated in float (Precision::kFloat): the kernel values, Kfu v and the
// gradient's D Kuf products and per-entry derivatives, at twice the lanes. P = Kuf Kfu is summed in
// double from the float values, so that Sigma = Kuu + P / s stays positive definite (float
// rounding of the sum would not keep P semi-definite at s ~ 0.02); Kuu, the factorisations and the
// predictions are double either way. kDouble is the oracle path.

#include <Eigen/Dense>
#include <type_traits>
#include <vector>

#include "config/field.hpp"

namespace gpmppi::sgp {

struct Hyper {
  double var = 0.7;                          ///< RQ variance
  Eigen::Vector2d lengthscales{0.09, 0.11};  ///< (azimuth, elevation) [rad]
  double alpha = 10;                         ///< RQ shape
  double likelihood_variance = 1.0;          ///< s
  double white = 0.005;                      ///< white-noise kernel variance
  double mean = 0;                           ///< constant mean
  double jitter = 1e-6;                      ///< added to Kuu's diagonal

  /// The initial (in fixed mode: the constant) values; the mean and the jitter are not keys.
  template <class V>
  void visit(V& v) {
    using namespace config;
    v("var", var, gt(0));
    v("lengthscale_azimuth", lengthscales[0], gt(0, "rad"));
    v("lengthscale_elevation", lengthscales[1], gt(0, "rad"));
    v("alpha", alpha, gt(0));
    v("white", white, ge(0));
    v("likelihood_variance", likelihood_variance, gt(0));
  }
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
  /// The type the bands of Kuf are evaluated in (module comment).
  enum class Precision { kDouble, kFloat };
  /// cutoff: Kuf entries under cutoff x var are left out (module comment); 0 keeps them all.
  explicit Sgpr(double cutoff = 1e-6, Precision bands = Precision::kFloat)
      : cutoff_(cutoff), precision_(bands) {}

  /// Returns false for empty or non-finite input, and when Kuu or Sigma stays not positive definite
  /// after raising the jitter a bounded number of times (the model is then unusable).
  bool fit(const Eigen::MatrixXd& X, const Eigen::VectorXd& y, const Eigen::MatrixXd& Z,
           const Hyper& hyper);

  double elbo() const { return elbo_; }
  /// The ELBO's gradient at the fitted point.
  Gradient gradient() const;
  /// Latent mean and variance (white included, as GPflow's predict_f) at the rows of Xs.
  void predict(const Eigen::MatrixXd& Xs, Eigen::VectorXd& mean, Eigen::VectorXd& var) const;

  const Hyper& hyper() const { return hyper_; }
  /// The jitter the last fit needed (hyper().jitter unless a factorisation failed with it).
  double jitter() const { return jitter_; }
  /// Kuf entries the last fit computed, over m n.
  double band_fraction() const;

  /// The arithmetic of one fit and of one gradient at the last fit's bands: the flops of the
  /// matrix products, factorisations and inverses (a multiply-add counts two), by the type they
  /// run in, and the kernel entries evaluated or differentiated (a log and an exp, or a log, each).
  struct Work {
    double fit_double = 0, fit_float = 0, fit_entries = 0;
    double gradient_double = 0, gradient_float = 0, gradient_entries = 0;
  };
  Work work() const;

 private:
  // Consecutive sorted points [col, col + cols) and the inducing rows [row, row + rows) they see;
  // their Kuf block is stored column-major at kuf_[offset].
  struct Band {
    Eigen::Index col = 0, cols = 0, row = 0, rows = 0;
    std::size_t offset = 0;
  };
  // The Kuf buffer of precision T (const as self is).
  template <class T, class Self>
  static auto& kuf_of(Self& self) {
    if constexpr (std::is_same_v<T, float>) {
      return self.kuf_f_;
    } else {
      return self.kuf_;
    }
  }
  template <class T>
  Eigen::Map<const Eigen::Matrix<T, Eigen::Dynamic, Eigen::Dynamic>> block(const Band& b) const {
    return {kuf_of<T>(*this).data() + b.offset, b.rows, b.cols};
  }
  // The bands of Kuf in T, then P and b (in double) from them.
  template <class T>
  void fit_bands(std::size_t total);
  struct KernelSums;
  // The kernel parameters' and Z's gradient through the bands of Kuf, dF/dKuf = D Kuf + v w^T;
  // adds to sums and gz (Z_'s order), and gives Kfu v.
  template <class T>
  void band_gradient(const Eigen::MatrixXd& D, const Eigen::VectorXd& v, KernelSums& sums,
                     Eigen::MatrixXd& gz, Eigen::VectorXd& kfu_v) const;
  bool factorise(double jitter);

  double cutoff_;
  Precision precision_;
  Hyper hyper_;
  double jitter_ = 0;
  Eigen::MatrixXd X_, Z_;              // sorted by azimuth
  std::vector<Eigen::Index> z_order_;  // Z_.row(i) is the caller's Z.row(z_order_[i])
  Eigen::VectorXd err_;                // y - mean, in X_'s order
  std::vector<Band> bands_;
  // Eigen-aligned: a reduction over a block starts where the address says, and a heap-placed
  // std::vector would make the sums (and so the results) differ from run to run in the last bit.
  Eigen::VectorXd kuf_;
  Eigen::VectorXf kuf_f_;                     // the same in float (Precision::kFloat)
  Eigen::MatrixXd Kuu_, P_;                   // P = Kuf Kfu
  Eigen::VectorXd b_;                         // Kuf err
  Eigen::LLT<Eigen::MatrixXd> luu_, lsigma_;  // Kuu (white, jitter), Sigma = Kuu + P / s
  Eigen::MatrixXd kuu_inv_;
  // Sigma^-1 and Kuu^-1 - Sigma^-1 (what the predictive variance and dF/dKuf use), made on the
  // first gradient or prediction after a fit.
  void make_sigma_inv() const;
  mutable Eigen::MatrixXd sigma_inv_, kuu_minus_sigma_inv_;
  mutable bool sigma_inv_ready_ = false;
  Eigen::VectorXd v_;  // Sigma^-1 b
  double trace_kuu_inv_p_ = 0;
  double elbo_ = 0;
};

/// The rows of A in order of their first column (the azimuth), ties by row, so deterministic.
std::vector<Eigen::Index> azimuth_order(const Eigen::MatrixXd& A);

/// The RQ kernel matrix between the rows of A and B (no white term).
Eigen::MatrixXd rq_kernel(const Eigen::MatrixXd& A, const Eigen::MatrixXd& B, const Hyper& h);

/// The RQ kernel between rows a (rows x 2 as two columns) and points b, column-major into out
/// with leading dimension ld, in T (double or float). Vectorised log and exp.
template <class T>
void rq_block(const T* a0, const T* a1, Eigen::Index rows, const T* b0, const T* b1,
              Eigen::Index cols, const Hyper& h, T* out, Eigen::Index ld);

/// The azimuth distance beyond which k < cutoff var (infinite for cutoff 0).
double rq_reach(const Hyper& h, double cutoff);

}  // namespace gpmppi::sgp

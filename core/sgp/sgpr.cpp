#include "sgp/sgpr.hpp"

#include <cmath>

namespace gpmppi::sgp {

namespace {
constexpr double kLog2Pi = 1.8378770664093453;
}

bool Sgpr::fit(const Eigen::MatrixXd& X, const Eigen::VectorXd& y, const Eigen::MatrixXd& Z,
               const Hyper& hyper) {
  hyper_ = hyper;
  X_ = X;
  Z_ = Z;
  const Eigen::Index n = X.rows();
  const double s = hyper.likelihood_variance;
  Kuu_ = rq_kernel(Z, Z, hyper);
  Kuu_.diagonal().array() += hyper.white + hyper.jitter;
  Kuf_ = rq_kernel(Z, X, hyper);
  luu_.compute(Kuu_);
  if (luu_.info() != Eigen::Success) return false;
  // B = I + L^-1 (Kuf Kfu) L^-T / s: a rank update on Kuf and two m x m triangular solves, not a
  // triangular solve with n right-hand sides (Eigen's is slow for n in the thousands).
  P_ = Eigen::MatrixXd::Zero(Kuu_.rows(), Kuu_.rows());
  P_.selfadjointView<Eigen::Lower>().rankUpdate(Kuf_);
  P_ = P_.selfadjointView<Eigen::Lower>();
  Eigen::MatrixXd B = luu_.matrixL().solve(P_);
  B = luu_.matrixL().solve(B.transpose()) / s;
  const double trace_aat = B.trace();
  B.diagonal().array() += 1.0;
  lb_.compute(B);
  if (lb_.info() != Eigen::Success) return false;
  err_ = y.array() - hyper.mean;
  c_ = lb_.matrixL().solve(luu_.matrixL().solve(Kuf_ * err_)) / s;
  const double log_det_b = 2 * lb_.matrixLLT().diagonal().array().log().sum();
  const double kff = n * (hyper.var + hyper.white);
  elbo_ = -0.5 * n * kLog2Pi - 0.5 * log_det_b - 0.5 * n * std::log(s) -
          0.5 * err_.squaredNorm() / s + 0.5 * c_.squaredNorm() - 0.5 * kff / s + 0.5 * trace_aat;
  return true;
}

Gradient Sgpr::gradient() const {
  const Hyper& h = hyper_;
  const Eigen::Index n = X_.rows(), m = Z_.rows();
  const double s = h.likelihood_variance;
  // Sigma = Kuu + Kuf Kfu / s = L B L^T.
  const Eigen::MatrixXd I = Eigen::MatrixXd::Identity(m, m);
  const Eigen::MatrixXd kuu_inv = luu_.solve(I);
  const Eigen::MatrixXd l_inv = luu_.matrixL().solve(I);
  const Eigen::MatrixXd sigma_inv = l_inv.transpose() * lb_.solve(l_inv);
  const Eigen::VectorXd b = Kuf_ * err_;
  const Eigen::VectorXd v = sigma_inv * b;
  const Eigen::MatrixXd& P = P_;  // Kuf Kfu, from fit()

  // dF/dKuu (symmetric), dF/dKuf, dF/d diag(Kff) = -1/(2s). Products are ordered so that only one
  // costs m^2 n.
  const Eigen::MatrixXd g_uu = 0.5 * kuu_inv - 0.5 * sigma_inv - v * v.transpose() / (2 * s * s) -
                               kuu_inv * P * kuu_inv / (2 * s);
  const Eigen::VectorXd kfu_v = Kuf_.transpose() * v;
  Eigen::MatrixXd g_uf = (kuu_inv - sigma_inv) * Kuf_ / s;
  g_uf.noalias() += v * (err_ / (s * s) - kfu_v / (s * s * s)).transpose();
  const double g_kff = -0.5 / s;

  Gradient g;
  // The likelihood variance and the mean, directly.
  const double e2 = err_.squaredNorm();
  g.likelihood_variance = (sigma_inv.cwiseProduct(P)).sum() / (2 * s * s) - n / (2 * s) +
                          e2 / (2 * s * s) + v.dot(P * v) / (2 * s * s * s * s) -
                          b.dot(v) / (s * s * s) + n * (h.var + h.white) / (2 * s * s) -
                          (kuu_inv.cwiseProduct(P)).sum() / (2 * s * s);
  g.mean = err_.sum() / s - kfu_v.sum() / (s * s);
  g.white = g_uu.trace() + n * g_kff;

  // Kernel parameters and Z, through every entry of Kuu and Kuf.
  const double i0 = 1.0 / (h.lengthscales[0] * h.lengthscales[0]);
  const double i1 = 1.0 / (h.lengthscales[1] * h.lengthscales[1]);
  const double l0 = h.lengthscales[0], l1 = h.lengthscales[1];
  g.Z = Eigen::MatrixXd::Zero(m, 2);
  double g_var = n * g_kff, g_l0 = 0, g_l1 = 0, g_alpha = 0;
  // Column by column over the m inducing inputs: the same terms for every entry of Kuf and Kuu.
  Eigen::ArrayXd d0(m), d1(m), r2(m), u(m), lu(m), k(m), k1(m), w(m);
  auto column = [&](const Eigen::Ref<const Eigen::ArrayXd>& weight, double x0, double x1,
                    double z_factor) {
    d0 = Z_.col(0).array() - x0;
    d1 = Z_.col(1).array() - x1;
    r2 = d0.square() * i0 + d1.square() * i1;
    u = 1.0 + r2 / (2 * h.alpha);
    lu = u.log();
    k = h.var * (-h.alpha * lu).exp();
    k1 = k / u;  // var u^(-alpha-1)
    w = weight;
    g_var += (w * k).sum() / h.var;
    g_l0 += (w * k1 * d0.square()).sum() / (l0 * l0 * l0);
    g_l1 += (w * k1 * d1.square()).sum() / (l1 * l1 * l1);
    g_alpha += (w * k * (-lu + r2 / (2 * h.alpha * u))).sum();
    // d k / d z = -var u^(-alpha-1) (z - x) / l^2.
    g.Z.col(0).array() -= z_factor * w * k1 * d0 * i0;
    g.Z.col(1).array() -= z_factor * w * k1 * d1 * i1;
  };
  for (Eigen::Index j = 0; j < n; ++j) column(g_uf.col(j).array(), X_(j, 0), X_(j, 1), 1.0);
  // Entry (i, j) of Kuu moves with z_i and z_j; g_uu is symmetric, so z_i takes both: factor 2.
  for (Eigen::Index j = 0; j < m; ++j) column(g_uu.col(j).array(), Z_(j, 0), Z_(j, 1), 2.0);
  g.var = g_var;
  g.lengthscales = {g_l0, g_l1};
  g.alpha = g_alpha;
  return g;
}

void Sgpr::predict(const Eigen::MatrixXd& Xs, Eigen::VectorXd& mean, Eigen::VectorXd& var) const {
  const Eigen::MatrixXd kus = rq_kernel(Z_, Xs, hyper_);
  const Eigen::MatrixXd tmp1 = luu_.matrixL().solve(kus);
  const Eigen::MatrixXd tmp2 = lb_.matrixL().solve(tmp1);
  mean = (tmp2.transpose() * c_).array() + hyper_.mean;
  var = (hyper_.var + hyper_.white) + tmp2.colwise().squaredNorm().array() -
        tmp1.colwise().squaredNorm().array();
}

}  // namespace gpmppi::sgp

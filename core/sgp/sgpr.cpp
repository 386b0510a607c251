#include "sgp/sgpr.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>

namespace gpmppi::sgp {

namespace {

constexpr double kLog2Pi = 1.8378770664093453;
// Points per band: wide enough for an efficient rank update, narrow against the reach.
constexpr Eigen::Index kBandCols = 128;
// Queries per predictive solve.
constexpr Eigen::Index kPredictCols = 32;
// A failed factorisation is retried with ten times the jitter, this many times.
constexpr int kJitterRetries = 4;

}  // namespace

std::vector<Eigen::Index> azimuth_order(const Eigen::MatrixXd& A) {
  std::vector<Eigen::Index> order(static_cast<std::size_t>(A.rows()));
  std::iota(order.begin(), order.end(), Eigen::Index{0});
  std::sort(order.begin(), order.end(), [&](Eigen::Index a, Eigen::Index b) {
    return A(a, 0) < A(b, 0) || (A(a, 0) == A(b, 0) && a < b);
  });
  return order;
}

double Sgpr::band_fraction() const {
  const double full = static_cast<double>(X_.rows()) * static_cast<double>(Z_.rows());
  return full > 0 ? static_cast<double>(kuf_.size()) / full : 0.0;
}

bool Sgpr::fit(const Eigen::MatrixXd& X, const Eigen::VectorXd& y, const Eigen::MatrixXd& Z,
               const Hyper& hyper) {
  hyper_ = hyper;
  const Eigen::Index n = X.rows(), m = Z.rows();
  // A NaN would break the sort's ordering and every factorisation after it.
  const bool hyper_finite = std::isfinite(hyper.var) && hyper.lengthscales.allFinite() &&
                            std::isfinite(hyper.alpha) &&
                            std::isfinite(hyper.likelihood_variance) &&
                            std::isfinite(hyper.white) && std::isfinite(hyper.mean);
  if (n == 0 || m == 0 || y.size() != n || !X.allFinite() || !y.allFinite() || !Z.allFinite() ||
      !hyper_finite) {
    return false;
  }
  const double* x0 = X.col(0).data();
  if (std::is_sorted(x0, x0 + n)) {  // the recommender sorts once per scan, not per fit
    X_ = X;
    err_ = y.array() - hyper.mean;
  } else {
    const std::vector<Eigen::Index> x_order = azimuth_order(X);
    X_.resize(n, 2);
    err_.resize(n);
    for (Eigen::Index i = 0; i < n; ++i) {
      const Eigen::Index k = x_order[static_cast<std::size_t>(i)];
      X_.row(i) = X.row(k);
      err_[i] = y[k] - hyper.mean;
    }
  }
  z_order_ = azimuth_order(Z);
  Z_.resize(m, 2);
  for (Eigen::Index i = 0; i < m; ++i) Z_.row(i) = Z.row(z_order_[static_cast<std::size_t>(i)]);
  Kuu_ = rq_kernel(Z_, Z_, hyper);

  // The bands of Kuf, then P = Kuf Kfu and b = Kuf err from them.
  const double reach = rq_reach(hyper, cutoff_);
  const double* za = Z_.col(0).data();
  bands_.clear();
  std::size_t total = 0;
  for (Eigen::Index col = 0; col < n; col += kBandCols) {
    const Eigen::Index cols = std::min(kBandCols, n - col);
    const Eigen::Index lo = std::lower_bound(za, za + m, X_(col, 0) - reach) - za;
    const Eigen::Index hi = std::upper_bound(za, za + m, X_(col + cols - 1, 0) + reach) - za;
    if (hi <= lo) continue;  // no inducing input near these points
    bands_.push_back({col, cols, lo, hi - lo, total});
    total += static_cast<std::size_t>((hi - lo) * cols);
  }
  kuf_.resize(static_cast<Eigen::Index>(total));
  P_.setZero(m, m);
  b_.setZero(m);
  for (const Band& band : bands_) {
    rq_block(Z_.col(0).data() + band.row, Z_.col(1).data() + band.row, band.rows,
             X_.col(0).data() + band.col, X_.col(1).data() + band.col, band.cols, hyper,
             kuf_.data() + band.offset, band.rows);
    const auto K = block(band);
    P_.block(band.row, band.row, band.rows, band.rows)
        .selfadjointView<Eigen::Lower>()
        .rankUpdate(K);
    b_.segment(band.row, band.rows).noalias() += K * err_.segment(band.col, band.cols);
  }
  P_ = P_.selfadjointView<Eigen::Lower>();

  const double first = hyper.jitter > 0 ? hyper.jitter : 1e-10;
  for (int attempt = 0; attempt <= kJitterRetries; ++attempt) {
    if (factorise(attempt == 0 ? hyper.jitter : first * std::pow(10.0, attempt))) return true;
  }
  return false;
}

namespace {

// The inverse of L L^T from the lower factor L: (L^-1)^T L^-1.
Eigen::MatrixXd inverse_from_factor(const Eigen::MatrixXd& L) {
  Eigen::MatrixXd l_inv = Eigen::MatrixXd::Identity(L.rows(), L.cols());
  L.triangularView<Eigen::Lower>().solveInPlace(l_inv);
  Eigen::MatrixXd inv = Eigen::MatrixXd::Zero(L.rows(), L.cols());
  inv.selfadjointView<Eigen::Lower>().rankUpdate(l_inv.transpose());
  return inv.selfadjointView<Eigen::Lower>();
}

}  // namespace

bool Sgpr::factorise(double jitter) {
  const Hyper& h = hyper_;
  jitter_ = jitter;
  const double s = h.likelihood_variance;
  Eigen::MatrixXd K = Kuu_;
  K.diagonal().array() += h.white + jitter;
  luu_.compute(K);
  if (luu_.info() != Eigen::Success) return false;
  // Sigma = Kuu + Kuf Kfu / s. GPflow factors B = L^-1 Sigma L^-T instead; with both inverses
  // kept for the gradient and the predictions, Sigma's own factor saves two m^3 solves, and the
  // golden cases hold to 1e-6 either way.
  K += P_ / s;
  lsigma_.compute(K);
  if (lsigma_.info() != Eigen::Success) return false;
  kuu_inv_ = inverse_from_factor(luu_.matrixLLT());
  sigma_inv_ready_ = false;  // a line search asks for the bound alone
  v_ = lsigma_.solve(b_);
  const double n = static_cast<double>(X_.rows());
  // log det B = log det Sigma - log det Kuu; tr(L^-1 P L^-T) = tr(Kuu^-1 P).
  const double log_det_b = 2 * (lsigma_.matrixLLT().diagonal().array().log().sum() -
                                luu_.matrixLLT().diagonal().array().log().sum());
  const double trace_aat = kuu_inv_.cwiseProduct(P_).sum() / s;
  const double kff = n * (h.var + h.white);
  elbo_ = -0.5 * n * kLog2Pi - 0.5 * log_det_b - 0.5 * n * std::log(s) -
          0.5 * err_.squaredNorm() / s + 0.5 * b_.dot(v_) / (s * s) - 0.5 * kff / s +
          0.5 * trace_aat;
  return std::isfinite(elbo_);
}

const Eigen::MatrixXd& Sgpr::sigma_inv() const {
  if (!sigma_inv_ready_) {
    sigma_inv_ = inverse_from_factor(lsigma_.matrixLLT());
    sigma_inv_ready_ = true;
  }
  return sigma_inv_;
}

Gradient Sgpr::gradient() const {
  const Hyper& h = hyper_;
  const Eigen::Index n = X_.rows(), m = Z_.rows();
  const double s = h.likelihood_variance;
  const Eigen::MatrixXd &kuu_inv = kuu_inv_, &s_inv = sigma_inv();
  const Eigen::VectorXd& v = v_;  // Sigma^-1 Kuf err
  const Eigen::MatrixXd& P = P_;

  // dF/dKuu (symmetric), dF/dKuf = D Kuf + v w^T, dF/d diag(Kff) = -1/(2s).
  const Eigen::MatrixXd kuu_inv_p = kuu_inv * P;
  const Eigen::MatrixXd g_uu =
      0.5 * kuu_inv - 0.5 * s_inv - v * v.transpose() / (2 * s * s) - kuu_inv_p * kuu_inv / (2 * s);
  const Eigen::MatrixXd D = (kuu_inv - s_inv) / s;
  Eigen::VectorXd kfu_v = Eigen::VectorXd::Zero(n);
  for (const Band& band : bands_) {
    kfu_v.segment(band.col, band.cols).noalias() =
        block(band).transpose() * v.segment(band.row, band.rows);
  }
  const Eigen::VectorXd w = err_ / (s * s) - kfu_v / (s * s * s);
  const double g_kff = -0.5 / s;

  Gradient g;
  // The likelihood variance and the mean, directly.
  const double e2 = err_.squaredNorm();
  g.likelihood_variance = (s_inv.cwiseProduct(P)).sum() / (2 * s * s) - n / (2 * s) +
                          e2 / (2 * s * s) + v.dot(P * v) / (2 * s * s * s * s) -
                          b_.dot(v) / (s * s * s) + n * (h.var + h.white) / (2 * s * s) -
                          kuu_inv_p.trace() / (2 * s * s);
  g.mean = err_.sum() / s - kfu_v.sum() / (s * s);
  g.white = g_uu.trace() + n * g_kff;

  // Kernel parameters and Z, through every stored entry of Kuf and every entry of Kuu.
  const double i0 = 1.0 / (h.lengthscales[0] * h.lengthscales[0]);
  const double i1 = 1.0 / (h.lengthscales[1] * h.lengthscales[1]);
  const double l0 = h.lengthscales[0], l1 = h.lengthscales[1];
  Eigen::MatrixXd gz = Eigen::MatrixXd::Zero(m, 2);
  double g_var = n * g_kff, g_l0 = 0, g_l1 = 0, g_alpha = 0;
  Eigen::ArrayXd d0(m), d1(m), r2(m), u(m), lu(m), k1(m), wk(m);
  // Inducing rows [row, row + rows) against one point x whose kernel values are kc, weighted by
  // dF/dk. The kernel is reused, so only the log of u is left to compute.
  auto column = [&](const Eigen::Ref<const Eigen::ArrayXd>& weight, const double* kc,
                    Eigen::Index row, Eigen::Index rows, double x0, double x1, double z_factor) {
    auto D0 = d0.head(rows), D1 = d1.head(rows), R2 = r2.head(rows), U = u.head(rows);
    auto LU = lu.head(rows), K1 = k1.head(rows), WK = wk.head(rows);
    const Eigen::Map<const Eigen::ArrayXd> Kc(kc, rows);
    D0 = Z_.col(0).segment(row, rows).array() - x0;
    D1 = Z_.col(1).segment(row, rows).array() - x1;
    R2 = D0.square() * i0 + D1.square() * i1;
    U = 1.0 + R2 / (2 * h.alpha);
    LU = U.log();
    K1 = weight * Kc / U;  // weight var u^(-alpha-1)
    WK = weight * Kc;
    g_var += WK.sum() / h.var;
    g_l0 += (K1 * D0.square()).sum() / (l0 * l0 * l0);
    g_l1 += (K1 * D1.square()).sum() / (l1 * l1 * l1);
    g_alpha += (WK * (-LU + R2 / (2 * h.alpha * U))).sum();
    // d k / d z = -var u^(-alpha-1) (z - x) / l^2.
    gz.col(0).segment(row, rows).array() -= z_factor * K1 * D0 * i0;
    gz.col(1).segment(row, rows).array() -= z_factor * K1 * D1 * i1;
  };
  Eigen::MatrixXd g_uf;
  for (const Band& band : bands_) {
    g_uf.noalias() = D.block(band.row, band.row, band.rows, band.rows) * block(band);
    g_uf.noalias() += v.segment(band.row, band.rows) * w.segment(band.col, band.cols).transpose();
    for (Eigen::Index j = 0; j < band.cols; ++j) {
      const Eigen::Index x = band.col + j;
      column(g_uf.col(j).array(), kuf_.data() + band.offset + j * band.rows, band.row, band.rows,
             X_(x, 0), X_(x, 1), 1.0);
    }
  }
  // Entry (i, j) of Kuu moves with z_i and z_j; g_uu is symmetric, so z_i takes both: factor 2.
  for (Eigen::Index j = 0; j < m; ++j) {
    column(g_uu.col(j).array(), Kuu_.col(j).data(), 0, m, Z_(j, 0), Z_(j, 1), 2.0);
  }
  g.var = g_var;
  g.lengthscales = {g_l0, g_l1};
  g.alpha = g_alpha;
  g.Z.resize(m, 2);
  for (Eigen::Index i = 0; i < m; ++i) g.Z.row(z_order_[static_cast<std::size_t>(i)]) = gz.row(i);
  return g;
}

void Sgpr::predict(const Eigen::MatrixXd& Xs, Eigen::VectorXd& mean, Eigen::VectorXd& var) const {
  // mean = k^T Sigma^-1 Kuf err / s, var = kss - k^T (Kuu^-1 - Sigma^-1) k. In azimuth order, a
  // group of queries sees the inducing rows [lo, hi) only.
  const Eigen::Index q = Xs.rows(), m = Z_.rows();
  mean.resize(q);
  var.resize(q);
  const std::vector<Eigen::Index> order = azimuth_order(Xs);
  const double reach = rq_reach(hyper_, cutoff_);
  const double* za = Z_.col(0).data();
  Eigen::MatrixXd xs(kPredictCols, 2), k, mk;
  for (Eigen::Index first = 0; first < q; first += kPredictCols) {
    const Eigen::Index cols = std::min(kPredictCols, q - first);
    for (Eigen::Index j = 0; j < cols; ++j) xs.row(j) = Xs.row(order[std::size_t(first + j)]);
    const Eigen::Index lo = std::lower_bound(za, za + m, xs(0, 0) - reach) - za;
    const Eigen::Index rows = (std::upper_bound(za, za + m, xs(cols - 1, 0) + reach) - za) - lo;
    k.resize(rows, cols);
    rq_block(Z_.col(0).data() + lo, Z_.col(1).data() + lo, rows, xs.col(0).data(), xs.col(1).data(),
             cols, hyper_, k.data(), rows);
    mk.noalias() = kuu_inv_.block(lo, lo, rows, rows) * k;
    mk.noalias() -= sigma_inv().block(lo, lo, rows, rows) * k;
    for (Eigen::Index j = 0; j < cols; ++j) {
      const Eigen::Index i = order[std::size_t(first + j)];
      mean[i] = k.col(j).dot(v_.segment(lo, rows)) / hyper_.likelihood_variance + hyper_.mean;
      var[i] = (hyper_.var + hyper_.white) - k.col(j).dot(mk.col(j));
    }
  }
}

}  // namespace gpmppi::sgp

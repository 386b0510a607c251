#include "sgp/sgpr.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>

#include "sgp/cholesky_inverse.hpp"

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
  std::size_t stored = 0;
  for (const Band& b : bands_) stored += static_cast<std::size_t>(b.rows * b.cols);
  return full > 0 ? static_cast<double>(stored) / full : 0.0;
}

Sgpr::Work Sgpr::work() const {
  const double m = static_cast<double>(Z_.rows());
  double entries = 0, squares = 0;  // sum over bands of rows cols, and of rows^2 cols
  for (const Band& b : bands_) {
    entries += static_cast<double>(b.rows * b.cols);
    squares += static_cast<double>(b.rows * b.rows * b.cols);
  }
  const double band = precision_ == Precision::kFloat ? 1 : 0;
  Work w;
  // P's lower triangle and b; two Cholesky factorisations (m^3 / 3 each) and Kuu^-1 (2 m^3 / 3).
  w.fit_double = squares + 2 * entries + 4 * m * m * m / 3;
  w.fit_entries = entries + m * m;
  // Sigma^-1 (2 m^3 / 3); F = Kuu^-1 L and F F^T's lower triangle (m^3 / 2 multiply-adds each).
  w.gradient_double = 2 * m * m * m / 3 + 2 * m * m * m;
  // Kfu v, D Kuf and v w^T.
  const double band_products = 2 * entries + 2 * squares + 2 * entries;
  w.gradient_float = band * band_products;
  w.gradient_double += (1 - band) * band_products;
  w.gradient_entries = entries + m * m;
  return w;
}

template <class T>
void Sgpr::fit_bands(std::size_t total) {
  const Eigen::Index m = Z_.rows();
  P_.setZero(m, m);
  b_.setZero(m);
  auto add = [&](const Band& band, const auto& K) {
    P_.block(band.row, band.row, band.rows, band.rows)
        .template selfadjointView<Eigen::Lower>()
        .rankUpdate(K);
    b_.segment(band.row, band.rows).noalias() += K * err_.segment(band.col, band.cols);
  };
  const Eigen::Matrix<T, Eigen::Dynamic, Eigen::Dynamic>& Xt = X_.template cast<T>();
  const Eigen::Matrix<T, Eigen::Dynamic, Eigen::Dynamic>& Zt = Z_.template cast<T>();
  auto& kuf = kuf_of<T>(*this);
  kuf.resize(static_cast<Eigen::Index>(total));
  Eigen::MatrixXd in_double;
  for (const Band& band : bands_) {
    rq_block(Zt.col(0).data() + band.row, Zt.col(1).data() + band.row, band.rows,
             Xt.col(0).data() + band.col, Xt.col(1).data() + band.col, band.cols, hyper_,
             kuf.data() + band.offset, band.rows);
    if constexpr (std::is_same_v<T, float>) {
      in_double = block<float>(band).cast<double>();
      add(band, in_double);
    } else {
      add(band, block<double>(band));
    }
  }
  P_ = P_.selfadjointView<Eigen::Lower>();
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
  if (precision_ == Precision::kFloat) {
    fit_bands<float>(total);
  } else {
    fit_bands<double>(total);
  }

  const double first = hyper.jitter > 0 ? hyper.jitter : 1e-10;
  for (int attempt = 0; attempt <= kJitterRetries; ++attempt) {
    if (factorise(attempt == 0 ? hyper.jitter : first * std::pow(10.0, attempt))) return true;
  }
  return false;
}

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
  kuu_inv_ = cholesky_inverse(luu_.matrixLLT());
  sigma_inv_ready_ = false;  // a line search asks for the bound alone
  v_ = lsigma_.solve(b_);
  const double n = static_cast<double>(X_.rows());
  // log det B = log det Sigma - log det Kuu; tr(L^-1 P L^-T) = tr(Kuu^-1 P).
  const double log_det_b = 2 * (lsigma_.matrixLLT().diagonal().array().log().sum() -
                                luu_.matrixLLT().diagonal().array().log().sum());
  trace_kuu_inv_p_ = kuu_inv_.cwiseProduct(P_).sum();
  const double trace_aat = trace_kuu_inv_p_ / s;
  const double kff = n * (h.var + h.white);
  elbo_ = -0.5 * n * kLog2Pi - 0.5 * log_det_b - 0.5 * n * std::log(s) -
          0.5 * err_.squaredNorm() / s + 0.5 * b_.dot(v_) / (s * s) - 0.5 * kff / s +
          0.5 * trace_aat;
  return std::isfinite(elbo_);
}

void Sgpr::make_sigma_inv() const {
  if (sigma_inv_ready_) return;
  sigma_inv_ = cholesky_inverse(lsigma_.matrixLLT());
  kuu_minus_sigma_inv_ = kuu_inv_ - sigma_inv_;
  sigma_inv_ready_ = true;
}

// Sums of dF/dk x dk/d(parameter) over the entries of the kernel matrices; k = var u^-alpha,
// u = 1 + r^2 / (2 alpha). Kept in double whatever the entries are in.
struct Sgpr::KernelSums {
  double var = 0, l0 = 0, l1 = 0, alpha = 0;
};

namespace {

// A block of a kernel matrix: inducing rows z against points x, with their kernel values K and
// weights dF/dK. Adds to the sums and z_factor dF/dz to gz. The kernel is reused, so only the log
// of u is computed; whole-block passes (not a column at a time) keep the vector lanes full.
template <class T>
struct KernelDerivatives {
  using Array = Eigen::Array<T, Eigen::Dynamic, Eigen::Dynamic>;
  using Vector = Eigen::Array<T, Eigen::Dynamic, 1>;
  Array d0, d1, u, wk, k1;  // scratch, reused from block to block
  T i0, i1, half_inv_alpha;

  explicit KernelDerivatives(const Hyper& h)
      : i0(T(1 / (h.lengthscales[0] * h.lengthscales[0]))),
        i1(T(1 / (h.lengthscales[1] * h.lengthscales[1]))),
        half_inv_alpha(T(0.5 / h.alpha)) {}

  template <class Weights, class Kernel, class Sums>
  void add(const Weights& weight, const Kernel& k, const T* z0, const T* z1, const T* x0,
           const T* x1, T z_factor, Sums& sums, T* gz0, T* gz1) {
    const Eigen::Index rows = k.rows(), cols = k.cols();
    const Eigen::Map<const Vector> Z0(z0, rows), Z1(z1, rows);
    d0.resize(rows, cols);
    d1.resize(rows, cols);
    for (Eigen::Index j = 0; j < cols; ++j) {
      d0.col(j) = Z0 - x0[j];
      d1.col(j) = Z1 - x1[j];
    }
    u = T(1) + (d0.square() * i0 + d1.square() * i1) * half_inv_alpha;
    wk = weight.array() * k.array();
    k1 = wk / u;  // weight var u^(-alpha-1)
    // Column sums in T, their total in double: a float sum stays within a column's length.
    auto total = [](const Array& a) { return a.colwise().sum().template cast<double>().sum(); };
    const double s0 = total(k1 * d0.square()), s1 = total(k1 * d1.square());
    sums.var += total(wk);
    sums.l0 += s0;
    sums.l1 += s1;
    // d k / d alpha = k (r^2 / (2 alpha u) - log u), and r^2 = d0^2 i0 + d1^2 i1.
    sums.alpha +=
        double(half_inv_alpha) * (double(i0) * s0 + double(i1) * s1) - total(wk * u.log());
    // d k / d z = -var u^(-alpha-1) (z - x) / l^2.
    Eigen::Map<Vector>(gz0, rows) -= (z_factor * i0) * (k1 * d0).rowwise().sum();
    Eigen::Map<Vector>(gz1, rows) -= (z_factor * i1) * (k1 * d1).rowwise().sum();
  }
};

}  // namespace

template <class T>
void Sgpr::band_gradient(const Eigen::MatrixXd& D, const Eigen::VectorXd& v, KernelSums& sums,
                         Eigen::MatrixXd& gz, Eigen::VectorXd& kfu_v) const {
  using Matrix = Eigen::Matrix<T, Eigen::Dynamic, Eigen::Dynamic>;
  using Vector = Eigen::Matrix<T, Eigen::Dynamic, 1>;
  const Eigen::Index n = X_.rows();
  const double s = hyper_.likelihood_variance;
  // In T (for double, casts to the same type are the matrices themselves).
  const Matrix& Dt = D.template cast<T>();
  const Vector& vt = v.template cast<T>();
  const Matrix& Xt = X_.template cast<T>();
  const Matrix& Zt = Z_.template cast<T>();
  const T *z0 = Zt.col(0).data(), *z1 = Zt.col(1).data();
  const T *x0 = Xt.col(0).data(), *x1 = Xt.col(1).data();
  Vector kv = Vector::Zero(n);
  for (const Band& band : bands_) {
    kv.segment(band.col, band.cols).noalias() =
        block<T>(band).transpose() * vt.segment(band.row, band.rows);
  }
  kfu_v = kv.template cast<double>();
  const Vector w = (err_ / (s * s) - kfu_v / (s * s * s)).cast<T>();
  KernelDerivatives<T> derivatives(hyper_);
  Matrix g_uf;
  Eigen::Array<T, Eigen::Dynamic, 2> gz_band;
  for (const Band& band : bands_) {
    const auto K = block<T>(band);
    g_uf.noalias() = Dt.block(band.row, band.row, band.rows, band.rows) * K;
    g_uf.noalias() += vt.segment(band.row, band.rows) * w.segment(band.col, band.cols).transpose();
    gz_band.setZero(band.rows, 2);
    derivatives.add(g_uf, K, z0 + band.row, z1 + band.row, x0 + band.col, x1 + band.col, T(1), sums,
                    gz_band.col(0).data(), gz_band.col(1).data());
    gz.block(band.row, 0, band.rows, 2) += gz_band.template cast<double>().matrix();
  }
}

Gradient Sgpr::gradient() const {
  const Hyper& h = hyper_;
  const Eigen::Index n = X_.rows(), m = Z_.rows();
  const double s = h.likelihood_variance;
  make_sigma_inv();
  const Eigen::MatrixXd &kuu_inv = kuu_inv_, &s_inv = sigma_inv_;
  const Eigen::VectorXd& v = v_;  // Sigma^-1 Kuf err
  const Eigen::MatrixXd& P = P_;

  // dF/dKuu (symmetric), dF/dKuf = D Kuf + v w^T, dF/d diag(Kff) = -1/(2s).
  // dF/dKuu = Kuu^-1 / 2 - Sigma^-1 / 2 - v v^T / (2 s^2) - Kuu^-1 P Kuu^-1 / (2 s), and with
  // P / s = Sigma - Kuu the last term is (F F^T - Kuu^-1) / 2, F = Kuu^-1 L_Sigma: one triangular
  // product and one rank update instead of two dense products.
  const Eigen::MatrixXd F = kuu_inv * lsigma_.matrixL();
  Eigen::MatrixXd g_uu = kuu_inv - 0.5 * s_inv - v * v.transpose() / (2 * s * s);
  g_uu.selfadjointView<Eigen::Lower>().rankUpdate(F, -0.5);
  g_uu = g_uu.selfadjointView<Eigen::Lower>();
  const Eigen::MatrixXd D = kuu_minus_sigma_inv_ / s;
  const double g_kff = -0.5 / s;

  // Kernel parameters and Z, through every stored entry of Kuf and every entry of Kuu.
  KernelSums sums;
  sums.var = n * g_kff * h.var;  // diag Kff = var + white: d/dvar, times var as the sums are
  Eigen::MatrixXd gz = Eigen::MatrixXd::Zero(m, 2);
  Eigen::VectorXd kfu_v;
  if (precision_ == Precision::kFloat) {
    band_gradient<float>(D, v, sums, gz, kfu_v);
  } else {
    band_gradient<double>(D, v, sums, gz, kfu_v);
  }
  // Entry (i, j) of Kuu moves with z_i and z_j; g_uu is symmetric, so z_i takes both: factor 2.
  KernelDerivatives<double>(h).add(g_uu, Kuu_, Z_.col(0).data(), Z_.col(1).data(), Z_.col(0).data(),
                                   Z_.col(1).data(), 2.0, sums, gz.col(0).data(), gz.col(1).data());

  Gradient g;
  // The likelihood variance and the mean, directly.
  const double e2 = err_.squaredNorm();
  g.likelihood_variance = (s_inv.cwiseProduct(P)).sum() / (2 * s * s) - n / (2 * s) +
                          e2 / (2 * s * s) + v.dot(P * v) / (2 * s * s * s * s) -
                          b_.dot(v) / (s * s * s) + n * (h.var + h.white) / (2 * s * s) -
                          trace_kuu_inv_p_ / (2 * s * s);
  g.mean = err_.sum() / s - kfu_v.sum() / (s * s);
  g.white = g_uu.trace() + n * g_kff;
  const double l0 = h.lengthscales[0], l1 = h.lengthscales[1];
  g.var = sums.var / h.var;
  g.lengthscales = {sums.l0 / (l0 * l0 * l0), sums.l1 / (l1 * l1 * l1)};
  g.alpha = sums.alpha;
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
  make_sigma_inv();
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
    mk.noalias() = kuu_minus_sigma_inv_.block(lo, lo, rows, rows) * k;
    for (Eigen::Index j = 0; j < cols; ++j) {
      const Eigen::Index i = order[std::size_t(first + j)];
      mean[i] = k.col(j).dot(v_.segment(lo, rows)) / hyper_.likelihood_variance + hyper_.mean;
      var[i] = (hyper_.var + hyper_.white) - k.col(j).dot(mk.col(j));
    }
  }
}

}  // namespace gpmppi::sgp

// The kernel matrices are most of a fixed-mode fit: Eigen's array log and exp are vectorised,
// eight lanes wide in float.
#include <cmath>
#include <limits>

#include "sgp/sgpr.hpp"

namespace gpmppi::sgp {

template <class T>
void rq_block(const T* a0, const T* a1, Eigen::Index rows, const T* b0, const T* b1,
              Eigen::Index cols, const Hyper& h, T* out, Eigen::Index ld) {
  using Array = Eigen::Array<T, Eigen::Dynamic, 1>;
  const T i0 = T(1.0 / (h.lengthscales[0] * h.lengthscales[0]));
  const T i1 = T(1.0 / (h.lengthscales[1] * h.lengthscales[1]));
  const T half_inv_alpha = T(0.5 / h.alpha), var = T(h.var), alpha = T(h.alpha);
  const Eigen::Map<const Array> z0(a0, rows), z1(a1, rows);
  // Staged through u: Eigen evaluates the fused log-exp expression at half the speed.
  Array u(rows);
  for (Eigen::Index j = 0; j < cols; ++j) {
    u = T(1) + ((z0 - b0[j]).square() * i0 + (z1 - b1[j]).square() * i1) * half_inv_alpha;
    u = u.log();
    Eigen::Map<Array>(out + j * ld, rows) = var * (-alpha * u).exp();
  }
}

template void rq_block<double>(const double*, const double*, Eigen::Index, const double*,
                               const double*, Eigen::Index, const Hyper&, double*, Eigen::Index);
template void rq_block<float>(const float*, const float*, Eigen::Index, const float*, const float*,
                              Eigen::Index, const Hyper&, float*, Eigen::Index);

Eigen::MatrixXd rq_kernel(const Eigen::MatrixXd& A, const Eigen::MatrixXd& B, const Hyper& h) {
  Eigen::MatrixXd K(A.rows(), B.rows());
  rq_block(A.col(0).data(), A.col(1).data(), A.rows(), B.col(0).data(), B.col(1).data(), B.rows(),
           h, K.data(), A.rows());
  return K;
}

double rq_reach(const Hyper& h, double cutoff) {
  if (cutoff <= 0) return std::numeric_limits<double>::infinity();
  // (1 + r^2 / (2 alpha))^(-alpha) = cutoff; the azimuth term alone bounds r from below.
  const double r2 = 2 * h.alpha * std::expm1(-std::log(cutoff) / h.alpha);
  return h.lengthscales[0] * std::sqrt(r2);
}

}  // namespace gpmppi::sgp

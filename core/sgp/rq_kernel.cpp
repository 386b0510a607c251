// The kernel matrices are most of a fixed-mode fit: Eigen's array log and exp are vectorised.
#include <cmath>
#include <limits>

#include "sgp/sgpr.hpp"

namespace gpmppi::sgp {

void rq_block(const double* a0, const double* a1, Eigen::Index rows, const double* b0,
              const double* b1, Eigen::Index cols, const Hyper& h, double* out, Eigen::Index ld) {
  const double i0 = 1.0 / (h.lengthscales[0] * h.lengthscales[0]);
  const double i1 = 1.0 / (h.lengthscales[1] * h.lengthscales[1]);
  const double half_inv_alpha = 0.5 / h.alpha;
  const Eigen::Map<const Eigen::ArrayXd> z0(a0, rows), z1(a1, rows);
  // Staged through u: Eigen evaluates the fused log-exp expression at half the speed.
  Eigen::ArrayXd u(rows);
  for (Eigen::Index j = 0; j < cols; ++j) {
    u = 1.0 + ((z0 - b0[j]).square() * i0 + (z1 - b1[j]).square() * i1) * half_inv_alpha;
    u = u.log();
    Eigen::Map<Eigen::ArrayXd>(out + j * ld, rows) = h.var * (-h.alpha * u).exp();
  }
}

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

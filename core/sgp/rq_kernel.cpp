// Compiled with -ffast-math (core/CMakeLists.txt) so that GCC calls glibc's vector log and exp
// (libmvec): the kernel matrices are most of a fixed-mode fit. Inputs are finite by construction.
#include <cmath>

#include "sgp/sgpr.hpp"

namespace gpmppi::sgp {

Eigen::MatrixXd rq_kernel(const Eigen::MatrixXd& A, const Eigen::MatrixXd& B, const Hyper& h) {
  const Eigen::Index rows = A.rows();
  Eigen::MatrixXd K(rows, B.rows());
  const double i0 = 1.0 / (h.lengthscales[0] * h.lengthscales[0]);
  const double i1 = 1.0 / (h.lengthscales[1] * h.lengthscales[1]);
  const double half_inv_alpha = 0.5 / h.alpha, alpha = h.alpha, var = h.var;
  const double* a0 = A.col(0).data();
  const double* a1 = A.col(1).data();
  for (Eigen::Index j = 0; j < B.rows(); ++j) {
    const double b0 = B(j, 0), b1 = B(j, 1);
    double* out = K.col(j).data();
    for (Eigen::Index i = 0; i < rows; ++i) {
      const double d0 = a0[i] - b0, d1 = a1[i] - b1;
      const double r2 = d0 * d0 * i0 + d1 * d1 * i1;
      out[i] = var * std::exp(-alpha * std::log(1.0 + r2 * half_inv_alpha));
    }
  }
  return K;
}

}  // namespace gpmppi::sgp

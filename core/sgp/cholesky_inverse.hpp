#pragma once
// The inverse of A = L L^T from its lower Cholesky factor, with the triangles exploited (what
// LAPACK's potri does: trtri, then lauum): m^3 / 3 multiply-adds instead of the m^3 of a solve
// against the identity followed by a dense product. Blocked by halves, so that almost all of the
// work is in Eigen's matrix products; the split depends on the size only, so the result does too.

#include <Eigen/Dense>

namespace gpmppi::sgp {

/// (L L^T)^-1, symmetric (both triangles filled), from the lower triangle of L.
Eigen::MatrixXd cholesky_inverse(const Eigen::MatrixXd& L);

}  // namespace gpmppi::sgp

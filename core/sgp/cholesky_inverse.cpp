#include "sgp/cholesky_inverse.hpp"

namespace gpmppi::sgp {

namespace {

// Below this size a block is inverted directly: the recursion's products would be too small to
// run at speed.
constexpr Eigen::Index kLeaf = 48;

using Block = Eigen::Ref<Eigen::MatrixXd>;

// T := T^-1 for a lower-triangular T (its upper triangle is left as it was): with
// T = [A 0; C D], T^-1 = [A^-1 0; -D^-1 C A^-1  D^-1].
void invert_lower(Block T) {
  const Eigen::Index n = T.rows();
  if (n <= kLeaf) {
    Eigen::MatrixXd inv = Eigen::MatrixXd::Identity(n, n);
    T.triangularView<Eigen::Lower>().solveInPlace(inv);
    T.triangularView<Eigen::Lower>() = inv;
    return;
  }
  const Eigen::Index h = n / 2;
  invert_lower(T.topLeftCorner(h, h));
  invert_lower(T.bottomRightCorner(n - h, n - h));
  auto C = T.bottomLeftCorner(n - h, h);
  Eigen::MatrixXd CA = C * T.topLeftCorner(h, h).triangularView<Eigen::Lower>();
  C.noalias() = -(T.bottomRightCorner(n - h, n - h).triangularView<Eigen::Lower>() * CA);
}

// The lower triangle of T := T^T T for a lower-triangular T: with T = [A 0; B D],
// T^T T = [A^T A + B^T B, .; D^T B, D^T D].
void lower_gram(Block T) {
  const Eigen::Index n = T.rows();
  if (n <= kLeaf) {
    Eigen::MatrixXd l = T.triangularView<Eigen::Lower>();
    T.triangularView<Eigen::Lower>() = l.transpose() * l;
    return;
  }
  const Eigen::Index h = n / 2;
  lower_gram(T.topLeftCorner(h, h));  // A^T A, which B^T B is added to below
  auto B = T.bottomLeftCorner(n - h, h);
  T.topLeftCorner(h, h).selfadjointView<Eigen::Lower>().rankUpdate(B.transpose());
  B = T.bottomRightCorner(n - h, n - h).triangularView<Eigen::Lower>().transpose() * B;
  lower_gram(T.bottomRightCorner(n - h, n - h));
}

}  // namespace

Eigen::MatrixXd cholesky_inverse(const Eigen::MatrixXd& L) {
  Eigen::MatrixXd T = L;
  invert_lower(T);
  lower_gram(T);
  return T.selfadjointView<Eigen::Lower>();
}

}  // namespace gpmppi::sgp

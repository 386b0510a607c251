// The blocked inverse against Eigen's own solve, at sizes on both sides of the recursion's leaf.
#include "sgp/cholesky_inverse.hpp"

#include <gtest/gtest.h>

namespace gpmppi::sgp {
namespace {

TEST(CholeskyInverse, MatchesASolveAgainstTheIdentity) {
  for (const Eigen::Index n : {1, 2, 47, 48, 49, 97, 400, 401}) {
    std::srand(static_cast<unsigned>(n));
    const Eigen::MatrixXd R = Eigen::MatrixXd::Random(n, n);
    const Eigen::MatrixXd A = R * R.transpose() + 0.1 * Eigen::MatrixXd::Identity(n, n);
    const Eigen::LLT<Eigen::MatrixXd> llt(A);
    const Eigen::MatrixXd want = llt.solve(Eigen::MatrixXd::Identity(n, n));
    // The factor as Eigen leaves it: the upper triangle still holds A, which must not be read.
    const Eigen::MatrixXd got = cholesky_inverse(llt.matrixLLT());
    EXPECT_LT((got - want).norm() / want.norm(), 1e-10) << "n = " << n;
    EXPECT_EQ(got, got.transpose()) << "n = " << n;
  }
}

}  // namespace
}  // namespace gpmppi::sgp

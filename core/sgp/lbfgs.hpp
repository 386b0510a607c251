#pragma once
// A small L-BFGS minimiser (memory 6, backtracking Armijo line search), bounded in iterations so
// that a per-scan refit has a bounded cost.

#include <Eigen/Dense>
#include <functional>

namespace gpmppi::sgp {

/// f(x, grad) returns f at x and, when grad is not null, writes its gradient there (the line
/// search asks for values alone, then for the gradient at the point it accepts, which f may serve
/// from what it kept of that evaluation). f may return +inf (or NaN) for a point it cannot
/// evaluate, which the line search then avoids. Returns the iterations done.
int minimize_lbfgs(const std::function<double(const Eigen::VectorXd&, Eigen::VectorXd*)>& f,
                   Eigen::VectorXd& x, int max_iterations, double gradient_tolerance = 1e-6);

}  // namespace gpmppi::sgp

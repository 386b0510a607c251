#include "sgp/lbfgs.hpp"

#include <cmath>
#include <deque>

namespace gpmppi::sgp {

int minimize_lbfgs(const std::function<double(const Eigen::VectorXd&, Eigen::VectorXd*)>& f,
                   Eigen::VectorXd& x, int max_iterations, double gradient_tolerance) {
  constexpr std::size_t kMemory = 6;
  Eigen::VectorXd g(x.size()), x_new(x.size()), g_new(x.size());
  double fx = f(x, &g);
  if (!std::isfinite(fx)) return 0;
  std::deque<Eigen::VectorXd> s_hist, y_hist;
  int it = 0;
  for (; it < max_iterations; ++it) {
    if (g.lpNorm<Eigen::Infinity>() < gradient_tolerance) break;
    // Two-loop recursion for the direction.
    Eigen::VectorXd q = g;
    std::vector<double> alpha(s_hist.size());
    for (std::size_t i = s_hist.size(); i-- > 0;) {
      alpha[i] = s_hist[i].dot(q) / y_hist[i].dot(s_hist[i]);
      q -= alpha[i] * y_hist[i];
    }
    if (!s_hist.empty()) {
      q *= s_hist.back().dot(y_hist.back()) / y_hist.back().squaredNorm();
    } else {
      q /= std::max(1.0, g.norm());  // a first step of unit length at most
    }
    for (std::size_t i = 0; i < s_hist.size(); ++i) {
      const double beta = y_hist[i].dot(q) / y_hist[i].dot(s_hist[i]);
      q += s_hist[i] * (alpha[i] - beta);
    }
    Eigen::VectorXd d = -q;
    double slope = g.dot(d);
    if (slope >= 0) {  // not a descent direction: restart from steepest descent
      s_hist.clear();
      y_hist.clear();
      d = -g / std::max(1.0, g.norm());
      slope = g.dot(d);
    }
    double step = 1.0, f_new = 0;
    bool accepted = false;
    for (int tries = 0; tries < 10; ++tries) {  // steps down to 1/512: bounded time
      x_new = x + step * d;
      f_new = f(x_new, nullptr);  // the gradient only where a step is taken
      if (std::isfinite(f_new) && f_new <= fx + 1e-4 * step * slope) {
        accepted = true;
        break;
      }
      step *= 0.5;
    }
    if (!accepted) break;
    if (it + 1 == max_iterations) {  // the last step: its gradient would go unused
      x = x_new;
      ++it;
      break;
    }
    f(x_new, &g_new);
    const Eigen::VectorXd s = x_new - x, y = g_new - g;
    if (s.dot(y) > 1e-12) {
      s_hist.push_back(s);
      y_hist.push_back(y);
      if (s_hist.size() > kMemory) {
        s_hist.pop_front();
        y_hist.pop_front();
      }
    }
    x = x_new;
    g = g_new;
    fx = f_new;
  }
  return it;
}

}  // namespace gpmppi::sgp

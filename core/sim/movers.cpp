#include "sim/movers.hpp"

#include <algorithm>
#include <cmath>

#include "sim/random.hpp"

namespace gpmppi::sim {

MoverPath::MoverPath(const Motion& motion) : speed_(motion.speed) {
  switch (motion.kind) {
    case Motion::Kind::kSegment:
      corners_ = motion.points;
      back_and_forth_ = true;
      break;
    case Motion::Kind::kLoop:
      corners_ = motion.points;
      corners_.push_back(motion.points.front());
      break;
    case Motion::Kind::kWalk: {
      const auto& lo = motion.points[0];
      const auto& hi = motion.points[1];
      for (int i = 0; i < kWalkWaypoints; ++i) {
        corners_.push_back({lo[0] + (hi[0] - lo[0]) * uniform(motion.seed, 0, 2 * i),
                            lo[1] + (hi[1] - lo[1]) * uniform(motion.seed, 0, 2 * i + 1)});
      }
      corners_.push_back(corners_.front());
      break;
    }
  }
  along_.push_back(0);
  for (std::size_t i = 1; i < corners_.size(); ++i) {
    along_.push_back(along_.back() + std::hypot(corners_[i][0] - corners_[i - 1][0],
                                                corners_[i][1] - corners_[i - 1][1]));
  }
}

MoverPose MoverPath::at(double t) const {
  const double length = along_.back();
  if (!(length > 0)) return {corners_[0][0], corners_[0][1], 0, 0, 0};
  const double period = back_and_forth_ ? 2 * length : length;
  double s = std::fmod(speed_ * std::max(t, 0.0), period);
  double direction = 1;
  if (s > length) {  // on the way back
    s = period - s;
    direction = -1;
  }
  const std::size_t i = std::min<std::size_t>(
      std::upper_bound(along_.begin(), along_.end(), s) - along_.begin(), along_.size() - 1);
  std::size_t leg = i == 0 ? 0 : i - 1;
  // Skip legs of no length (a walk may draw the same point twice).
  while (leg + 1 < along_.size() - 1 && along_[leg + 1] - along_[leg] <= 0) ++leg;
  const auto& a = corners_[leg];
  const auto& b = corners_[leg + 1];
  const double span = along_[leg + 1] - along_[leg];
  const double f = span > 0 ? std::clamp((s - along_[leg]) / span, 0.0, 1.0) : 0;
  const double ux = span > 0 ? (b[0] - a[0]) / span : 1, uy = span > 0 ? (b[1] - a[1]) / span : 0;
  return {a[0] + f * (b[0] - a[0]), a[1] + f * (b[1] - a[1]),
          std::atan2(direction * uy, direction * ux), direction * speed_ * ux,
          direction * speed_ * uy};
}

Movers::Movers(const std::vector<Mover>& movers) : movers_(movers) {
  for (const Mover& m : movers_) paths_.emplace_back(m.motion);
  place(0);
}

void Movers::place(double t) {
  poses_.clear();
  for (const MoverPath& p : paths_) poses_.push_back(p.at(t));
}

}  // namespace gpmppi::sim

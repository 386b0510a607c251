#include "costmap/mover_tracker.hpp"

#include <algorithm>
#include <cmath>
#include <unordered_map>

namespace gpmppi::costmap {

std::vector<MoverTracker::Cluster> MoverTracker::cluster(
    const std::vector<std::array<double, 2>>& fresh) const {
  // Columns into cells of `link`, joined with their 8 neighbours (union-find).
  const double cell = params_.link;
  std::unordered_map<std::int64_t, int> index;
  const auto key = [](std::int64_t i, std::int64_t j) { return i * 1000003 + j; };
  std::vector<int> parent(fresh.size());
  const auto root = [&](int a) {
    while (parent[a] != a) a = parent[a] = parent[parent[a]];
    return a;
  };
  for (std::size_t n = 0; n < fresh.size(); ++n) {
    parent[n] = static_cast<int>(n);
    const auto i = static_cast<std::int64_t>(std::floor(fresh[n][0] / cell));
    const auto j = static_cast<std::int64_t>(std::floor(fresh[n][1] / cell));
    for (int di = -1; di <= 1; ++di) {
      for (int dj = -1; dj <= 1; ++dj) {
        const auto it = index.find(key(i + di, j + dj));
        if (it != index.end()) parent[root(it->second)] = root(static_cast<int>(n));
      }
    }
    index.emplace(key(i, j), static_cast<int>(n));
  }
  std::unordered_map<int, std::vector<std::size_t>> groups;
  for (std::size_t n = 0; n < fresh.size(); ++n) groups[root(static_cast<int>(n))].push_back(n);
  std::vector<Cluster> out;
  for (auto& [r, members] : groups) {
    Cluster c;
    for (std::size_t n : members) {
      c.x += fresh[n][0];
      c.y += fresh[n][1];
    }
    c.x /= members.size();
    c.y /= members.size();
    for (std::size_t n : members) {
      c.extent = std::max(c.extent, std::hypot(fresh[n][0] - c.x, fresh[n][1] - c.y));
    }
    if (2 * c.extent <= params_.max_extent) out.push_back(c);
  }
  // The hash map's order is not the insertion's: sort, so that tracks are made in one order.
  std::sort(out.begin(), out.end(),
            [](const Cluster& a, const Cluster& b) { return a.x != b.x ? a.x < b.x : a.y < b.y; });
  return out;
}

void MoverTracker::update(double t, const std::vector<std::array<double, 2>>& fresh) {
  const double dt = started_ ? std::max(t - last_t_, 1e-3) : 0.1;
  started_ = true;
  last_t_ = t;
  std::vector<Cluster> clusters = cluster(fresh);
  std::vector<bool> taken(clusters.size(), false);
  // Nearest first, over every track and cluster pair within the gate.
  struct Pair {
    double d;
    std::size_t track, cluster;
  };
  std::vector<Pair> pairs;
  for (std::size_t k = 0; k < tracks_.size(); ++k) {
    const Track& tr = tracks_[k];
    const double px = tr.x + tr.vx * dt, py = tr.y + tr.vy * dt;
    for (std::size_t c = 0; c < clusters.size(); ++c) {
      const double d = std::hypot(clusters[c].x - px, clusters[c].y - py);
      if (d <= params_.gate) pairs.push_back({d, k, c});
    }
  }
  std::sort(pairs.begin(), pairs.end(), [](const Pair& a, const Pair& b) {
    return a.d != b.d ? a.d < b.d
                      : (a.track != b.track ? a.track < b.track : a.cluster < b.cluster);
  });
  std::vector<bool> updated(tracks_.size(), false);
  for (const Pair& p : pairs) {
    if (updated[p.track] || taken[p.cluster]) continue;
    updated[p.track] = taken[p.cluster] = true;
    Track& tr = tracks_[p.track];
    const Cluster& c = clusters[p.cluster];
    const double px = tr.x + tr.vx * dt, py = tr.y + tr.vy * dt;
    const double rx = c.x - px, ry = c.y - py;
    tr.x = px + params_.alpha * rx;
    tr.y = py + params_.alpha * ry;
    tr.vx += params_.beta / dt * rx;
    tr.vy += params_.beta / dt * ry;
    tr.radius = c.extent;
    ++tr.seen;
    tr.missed = 0;
  }
  for (std::size_t k = 0; k < tracks_.size(); ++k) {
    if (updated[k]) continue;
    Track& tr = tracks_[k];
    tr.x += tr.vx * dt;
    tr.y += tr.vy * dt;
    ++tr.missed;
  }
  tracks_.erase(std::remove_if(tracks_.begin(), tracks_.end(),
                               [&](const Track& tr) { return tr.missed > params_.forget_scans; }),
                tracks_.end());
  for (std::size_t c = 0; c < clusters.size(); ++c) {
    if (taken[c]) continue;
    Track tr;
    tr.id = next_id_++;
    tr.x = clusters[c].x;
    tr.y = clusters[c].y;
    tr.radius = clusters[c].extent;
    tr.seen = 1;
    tracks_.push_back(tr);
  }
}

std::vector<Track> MoverTracker::movers() const {
  std::vector<Track> out;
  for (const Track& tr : tracks_) {
    if (tr.seen >= params_.confirm_scans && tr.missed == 0 &&
        std::hypot(tr.vx, tr.vy) >= params_.moving_speed) {
      out.push_back(tr);
    }
  }
  return out;
}

}  // namespace gpmppi::costmap

#include "sim/field_generator.hpp"

#include <cmath>
#include <cstdio>
#include <limits>
#include <queue>
#include <random>
#include <string>
#include <vector>

#include "sim/scene.hpp"

namespace gpmppi::sim {

namespace {

// The lattice's footprint angles, k * 11.25 degrees for k = -3..4 (bit k + 3 of a mask): the
// square looks the same every 90 degrees, so these cover every heading and every turn of 45.
constexpr int kAngles = 8;
constexpr int kDraws = 1000;                            // fields drawn before giving up
constexpr unsigned kAxis = 1u << 3;                     // 0 degrees
constexpr unsigned kDiagonal = 1u << 7;                 // 45 degrees
constexpr unsigned kTurnUp = 0b11111000;                // 0 .. 45
constexpr unsigned kTurnDown = 0b00001111 | kDiagonal;  // -45 (= 45) .. 0

}  // namespace

double footprint_way_length(const World& world, const Bounds& area, double x0, double y0,
                            double yaw0, double x1, double y1, double reach, double half,
                            double step) {
  const Scene scene(world, 0.5);
  const int nx = static_cast<int>(std::floor((area.max_x - area.min_x) / step)) + 1;
  const int ny = static_cast<int>(std::floor((area.max_y - area.min_y) / step)) + 1;
  const std::size_t points = static_cast<std::size_t>(nx) * ny;
  // Per lattice point: which angles have been tested, and which of those were free.
  std::vector<std::uint8_t> tested(points, 0), free(points, 0);
  auto free_at = [&](std::size_t p, unsigned mask) {
    const int i = static_cast<int>(p % nx), j = static_cast<int>(p / nx);
    for (int a = 0; a < kAngles; ++a) {
      const unsigned bit = 1u << a;
      if (!(mask & bit)) continue;
      if (!(tested[p] & bit)) {
        tested[p] |= bit;
        const double yaw = (a - 3) * M_PI / 16;
        if (!scene.overlaps_rect(area.min_x + i * step, area.min_y + j * step, yaw, half, half,
                                 0.05, 1.0)) {
          free[p] |= bit;
        }
      }
      if (!(free[p] & bit)) return false;
    }
    return true;
  };
  const int i0 = static_cast<int>(std::lround((x0 - area.min_x) / step));
  const int j0 = static_cast<int>(std::lround((y0 - area.min_y) / step));
  if (i0 < 0 || j0 < 0 || i0 >= nx || j0 >= ny) return -1;
  const int h0 = static_cast<int>(std::lround(yaw0 / (M_PI / 4))) & 3;
  // Headings h = 0..3 are lines at h * 45 degrees; the robot drives either way along them.
  const int moves[4][2] = {{1, 0}, {1, 1}, {0, 1}, {-1, 1}};
  std::vector<double> dist(points * 4, std::numeric_limits<double>::infinity());
  using Entry = std::pair<double, std::size_t>;  // distance, state = point * 4 + h
  std::priority_queue<Entry, std::vector<Entry>, std::greater<>> open;
  const std::size_t p0 = static_cast<std::size_t>(j0) * nx + i0;
  if (!free_at(p0, h0 % 2 ? kDiagonal : kAxis)) return -1;
  dist[p0 * 4 + h0] = 0;
  open.push({0.0, p0 * 4 + h0});
  while (!open.empty()) {
    const auto [d, s] = open.top();
    open.pop();
    if (d > dist[s]) continue;
    const std::size_t p = s / 4;
    const int h = static_cast<int>(s % 4), i = static_cast<int>(p % nx),
              j = static_cast<int>(p / nx);
    if (std::hypot(area.min_x + i * step - x1, area.min_y + j * step - y1) <= reach) return d;
    auto relax = [&](std::size_t next, double cost) {
      if (d + cost < dist[next]) {
        dist[next] = d + cost;
        open.push({d + cost, next});
      }
    };
    // Turning in place to the next line either way sweeps the angles between.
    const int up = (h + 1) & 3, down = (h + 3) & 3;
    if (free_at(p, h % 2 == 0 ? kTurnUp : kTurnDown)) relax(p * 4 + up, 0);
    if (free_at(p, h % 2 == 0 ? kTurnDown : kTurnUp)) relax(p * 4 + down, 0);
    const double length = h % 2 ? step * std::sqrt(2.0) : step;
    for (int sign : {1, -1}) {
      const int a = i + sign * moves[h][0], b = j + sign * moves[h][1];
      if (a < 0 || b < 0 || a >= nx || b >= ny) continue;
      const std::size_t q = static_cast<std::size_t>(b) * nx + a;
      if (free_at(q, h % 2 ? kDiagonal : kAxis)) relax(q * 4 + h, length);
    }
  }
  return -1;
}

namespace {

// One draw of the field's cells: filled with probability fill, then smooth rounds of the
// cellular automaton that grows clusters. [j * n + i], i along x.
std::vector<std::uint8_t> draw_cells(const FieldParams& p, int attempt) {
  const int n = p.cells;
  std::mt19937_64 rng(p.seed * 1000003ull + static_cast<std::uint64_t>(attempt));
  std::uniform_real_distribution<double> u01(0, 1);
  std::vector<std::uint8_t> cells(static_cast<std::size_t>(n) * n);
  for (auto& c : cells) c = u01(rng) < p.fill;
  for (int round = 0; round < p.smooth; ++round) {
    std::vector<std::uint8_t> next = cells;
    for (int j = 0; j < n; ++j) {
      for (int i = 0; i < n; ++i) {
        int count = 0;
        for (int dj = -1; dj <= 1; ++dj) {
          for (int di = -1; di <= 1; ++di) {
            if (di == 0 && dj == 0) continue;
            const int a = i + di, b = j + dj;
            // Beyond the field counts as filled: clusters grow from its edges too.
            const bool outside = a < 0 || b < 0 || a >= n || b >= n;
            count += outside ? 1 : cells[static_cast<std::size_t>(b) * n + a];
          }
        }
        auto& c = next[static_cast<std::size_t>(j) * n + i];
        c = count >= 5 ? 1 : (count <= 3 ? 0 : c);
      }
    }
    cells.swap(next);
  }
  return cells;
}

// The field's world: each row's runs of obstacle cells as one box, walls on both sides and
// behind the start.
World field_world(const FieldParams& p, const std::vector<std::uint8_t>& cells, double back_x,
                  double end_x) {
  const int n = p.cells;
  const double width = n * p.cell;
  World w;
  w.name = "field";
  for (int j = 0; j < n; ++j) {
    for (int i = 0; i < n;) {
      if (!cells[static_cast<std::size_t>(j) * n + i]) {
        ++i;
        continue;
      }
      int e = i;
      while (e < n && cells[static_cast<std::size_t>(j) * n + e]) ++e;
      w.boxes.push_back({"cells" + std::to_string(w.boxes.size()), (i + e) * p.cell / 2,
                         -width / 2 + (j + 0.5) * p.cell, p.height / 2, 0, (e - i) * p.cell, p.cell,
                         p.height});
      i = e;
    }
  }
  const double wall_y = width / 2 + p.cell / 2;
  for (double side : {-1.0, 1.0}) {
    w.boxes.push_back({side < 0 ? "wall_right" : "wall_left", (back_x + end_x) / 2, side * wall_y,
                       p.height / 2, 0, end_x - back_x, p.cell, p.height});
  }
  w.boxes.push_back(
      {"wall_back", back_x, 0, p.height / 2, 0, p.cell, width + 2 * p.cell, p.height});
  return w;
}

}  // namespace

Field generate_field(const FieldParams& p) {
  const double length = p.cells * p.cell, width = length;
  if (p.cells < 1 || !(p.cell > 0) || !(p.fill >= 0 && p.fill <= 1) || p.smooth < 0 ||
      !(p.start_gap > p.footprint_half) || !(p.goal_distance > p.start_gap + length + 0.5) ||
      !(p.footprint_half > 0) || !(p.spare >= 0) || !(p.height > 0)) {
    throw WorldError(
        "field: cells >= 1, cell > 0, fill in [0, 1], smooth >= 0, and the goal must lie at least "
        "0.5 m beyond the field");
  }
  const double start_x = -p.start_gap, goal_x = p.goal_distance - p.start_gap;
  const double back_x = start_x - 0.6, end_x = goal_x + 1.0;
  const Bounds area{back_x + p.cell / 2, -width / 2, end_x, width / 2};
  for (int attempt = 1; attempt <= kDraws; ++attempt) {
    Field f;
    f.world = field_world(p, draw_cells(p, attempt), back_x, end_x);
    f.ends = {start_x, 0, 0, goal_x, 0, 0};
    f.attempts = attempt;
    f.way_length = footprint_way_length(f.world, area, start_x, 0, 0, goal_x, 0, 0.1,
                                        p.footprint_half + p.spare);
    if (f.way_length < 0) continue;
    // The widest footprint that still passes, up to 9.5 cm more, in 1 cm steps.
    double half = p.footprint_half + p.spare;
    while (half < p.footprint_half + p.spare + 0.095 &&
           footprint_way_length(f.world, area, start_x, 0, 0, goal_x, 0, 0.1, half + 0.01) >= 0) {
      half += 0.01;
    }
    f.passage = 2 * half;
    return f;
  }
  char text[160];
  std::snprintf(
      text, sizeof text,
      "field: no field of fill %.2f and %d rounds with a way through for the footprint in "
      "%d draws",
      p.fill, p.smooth, kDraws);
  throw WorldError(text);
}

}  // namespace gpmppi::sim

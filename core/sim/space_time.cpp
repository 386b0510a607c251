#include "sim/space_time.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <vector>

#include "sim/movers.hpp"
#include "sim/scene.hpp"

namespace gpmppi::sim {

namespace {

// Cells a step may move: the disc of this radius approximates driving any way at the top speed,
// where one cell (the eight neighbours) would let a diagonal go 1.41 times as fast.
constexpr int kStepCells = 3;

// A set of grid cells, a row of 64-bit words per grid row.
struct CellSet {
  int nx = 0, ny = 0, words = 0;
  std::vector<std::uint64_t> bits;
  CellSet(int nx_, int ny_) : nx(nx_), ny(ny_), words((nx_ + 63) / 64), bits(words * ny_, 0) {}
  std::uint64_t* row(int j) { return bits.data() + static_cast<std::size_t>(j) * words; }
  const std::uint64_t* row(int j) const {
    return bits.data() + static_cast<std::size_t>(j) * words;
  }
  void set(int i, int j) { row(j)[i / 64] |= std::uint64_t{1} << (i % 64); }
  bool test(int i, int j) const { return (row(j)[i / 64] >> (i % 64)) & 1; }
};

// Row `in` shifted by `by` cells (positive: to higher columns), OR-ed into `out`.
void or_shifted(const std::uint64_t* in, int words, int by, std::uint64_t* out) {
  const int whole = (by < 0 ? -by : by) / 64, part = (by < 0 ? -by : by) % 64;
  for (int k = 0; k < words; ++k) {
    const int from = by >= 0 ? k - whole : k + whole;
    if (from < 0 || from >= words) continue;
    std::uint64_t v = by >= 0 ? in[from] << part : in[from] >> part;
    const int carry = by >= 0 ? from - 1 : from + 1;
    if (part > 0 && carry >= 0 && carry < words) {
      v |= by >= 0 ? in[carry] >> (64 - part) : in[carry] << (64 - part);
    }
    out[k] |= v;
  }
}

// out = every cell within `reach` cells of one of `in`, less `blocked` (which holds the bits past
// the grid's last column, so that nothing grows into them).
void grow(const CellSet& in, int reach, const CellSet& blocked, CellSet& out) {
  std::fill(out.bits.begin(), out.bits.end(), 0);
  for (int j = 0; j < in.ny; ++j) {
    std::uint64_t* o = out.row(j);
    for (int dj = -reach; dj <= reach; ++dj) {
      if (j + dj < 0 || j + dj >= in.ny) continue;
      const int half = static_cast<int>(std::floor(std::sqrt(reach * reach - dj * dj)));
      for (int di = -half; di <= half; ++di) or_shifted(in.row(j + dj), in.words, di, o);
    }
    const std::uint64_t* b = blocked.row(j);
    for (int k = 0; k < in.words; ++k) o[k] &= ~b[k];
  }
}

// Blocks the grid's padding bits, past column nx - 1, so that growth never enters them.
void block_padding(CellSet& s) {
  for (int j = 0; j < s.ny; ++j) {
    for (int i = s.nx; i < s.words * 64; ++i) s.row(j)[i / 64] |= std::uint64_t{1} << (i % 64);
  }
}

// Blocks every cell where the disc meets a mover, placed.
void block_movers(const Movers& movers, const Bounds& area, const SpaceTimeParams& p,
                  CellSet& blocked) {
  const double c = p.cell;
  for (std::size_t n = 0; n < movers.movers().size(); ++n) {
    const Mover& m = movers.movers()[n];
    const MoverPose& q = movers.poses()[n];
    const double extent = (m.radius > 0 ? m.radius : 0.5 * std::hypot(m.sx, m.sy)) + p.radius;
    const double cs = std::cos(q.yaw), sn = std::sin(q.yaw);
    const int ia = std::max(0, static_cast<int>(std::floor((q.x - extent - area.min_x) / c)));
    const int ib =
        std::min(blocked.nx - 1, static_cast<int>(std::ceil((q.x + extent - area.min_x) / c)));
    const int ja = std::max(0, static_cast<int>(std::floor((q.y - extent - area.min_y) / c)));
    const int jb =
        std::min(blocked.ny - 1, static_cast<int>(std::ceil((q.y + extent - area.min_y) / c)));
    for (int j = ja; j <= jb; ++j) {
      for (int i = ia; i <= ib; ++i) {
        const double dx = area.min_x + i * c - q.x, dy = area.min_y + j * c - q.y;
        const double d = m.radius > 0 ? std::hypot(dx, dy) - m.radius
                                      : distance_to_rect(cs * dx + sn * dy, -sn * dx + cs * dy,
                                                         m.sx / 2, m.sy / 2);
        if (d < p.radius) blocked.set(i, j);
      }
    }
  }
}

}  // namespace

double earliest_arrival(const World& world, const Bounds& area, double x0, double y0, double x1,
                        double y1, const SpaceTimeParams& p) {
  const double c = p.cell;
  const int nx = static_cast<int>(std::floor((area.max_x - area.min_x) / c)) + 1;
  const int ny = static_cast<int>(std::floor((area.max_y - area.min_y) / c)) + 1;
  const auto at = [&](int i, int j, double& x, double& y) {
    x = area.min_x + i * c;
    y = area.min_y + j * c;
  };
  // Static: every cell within radius of an occupied cell centre.
  const Scene scene(world, 0.5);
  CellSet walls(nx, ny);
  const int r = static_cast<int>(std::ceil(p.radius / c));
  for (int j = 0; j < ny; ++j) {
    for (int i = 0; i < nx; ++i) {
      double x, y;
      at(i, j, x, y);
      if (!scene.occupied(x, y, 0.05, p.body_height)) continue;
      for (int b = std::max(0, j - r); b <= std::min(ny - 1, j + r); ++b) {
        for (int a = std::max(0, i - r); a <= std::min(nx - 1, i + r); ++a) {
          if (std::hypot(a - i, b - j) * c < p.radius) walls.set(a, b);
        }
      }
    }
  }
  block_padding(walls);
  const int i0 = static_cast<int>(std::lround((x0 - area.min_x) / c));
  const int j0 = static_cast<int>(std::lround((y0 - area.min_y) / c));
  if (i0 < 0 || j0 < 0 || i0 >= nx || j0 >= ny || walls.test(i0, j0)) return -1;
  // The goal's cells.
  std::vector<std::pair<int, int>> goal;
  for (int j = 0; j < ny; ++j) {
    for (int i = 0; i < nx; ++i) {
      double x, y;
      at(i, j, x, y);
      if (std::hypot(x - x1, y - y1) <= p.reach) goal.emplace_back(i, j);
    }
  }
  Movers movers(world.movers);
  CellSet now(nx, ny), next(nx, ny), blocked(nx, ny);
  now.set(i0, j0);
  const double dt = kStepCells * c / p.speed;
  const int steps = static_cast<int>(std::floor(p.time_limit / dt));
  for (int k = 1; k <= steps; ++k) {
    const double t = k * dt;
    blocked.bits = walls.bits;
    movers.place(t);
    block_movers(movers, area, p, blocked);
    grow(now, kStepCells, blocked, next);
    std::swap(now.bits, next.bits);
    for (const auto& [i, j] : goal) {
      if (now.test(i, j)) return t;
    }
  }
  return -1;
}

}  // namespace gpmppi::sim

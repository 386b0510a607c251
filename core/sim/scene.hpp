#pragma once
// A world with a uniform 2D grid index of its static primitives, for fast ray casting and
// collision queries, and its movers placed at a time (tested one by one: there are few).

#include <cstdint>
#include <optional>
#include <vector>

#include "sim/movers.hpp"
#include "sim/ray.hpp"
#include "sim/world.hpp"

namespace gpmppi::sim {

class Scene {
 public:
  /// Indexes world in square cells of cell_size metres (> 0).
  explicit Scene(World world, double cell_size = 1.0);

  const World& world() const { return world_; }

  /// Places the movers where they are at time t [s]; rays and mover_meeting see them there.
  void place_movers(double t);
  const Movers& movers() const { return movers_; }

  /// Distance to the first surface along the ray (the ground included), or +inf when there is
  /// none within max_range.
  double cast(const Ray& ray, double max_range) const;

  /// Scratch memory for cast_column, one per thread.
  struct Scratch {
    std::vector<std::uint32_t> visited;
    std::uint32_t stamp = 0;
  };

  /// Casts a column of beams from origin along world azimuth with slopes tan(elevation): for each
  /// beam b the horizontal distance s[b] to its first surface, or +inf beyond max_s[b]. The column
  /// shares one grid walk: boxes and cylinders are vertical extrusions, so the 2D part of every
  /// beam's test is the same. From inside a solid a beam is blocked at once (s = 0), as a sensor
  /// buried in an obstacle sees nothing.
  void cast_column(const Vec3& origin, double azimuth, const double* slopes, const double* max_s,
                   int beams, double* s, Scratch& scratch) const;

  /// True when the point (x, y) lies inside a primitive that overlaps the height band [z0, z1].
  bool occupied(double x, double y, double z0, double z1) const;

  /// True when the rectangle centred at (x, y), turned by yaw, with half sizes half_x along its
  /// axis and half_y across, meets (edges or area) a primitive that overlaps the band [z0, z1].
  /// Exact for boxes and cylinders; a sphere counts by its widest section within the band.
  bool overlaps_rect(double x, double y, double yaw, double half_x, double half_y, double z0,
                     double z1) const;

  /// The index of a placed mover that the rectangle (as overlaps_rect) meets, or -1. A mover
  /// stands on the ground and so meets every body's height band.
  int mover_meeting(double x, double y, double yaw, double half_x, double half_y) const;

 private:
  // Primitives are numbered boxes, then cylinders, then spheres.
  enum class Kind { kBox, kCylinder, kSphere };
  Kind kind_of(std::uint32_t id, std::uint32_t& index) const;
  struct Column;  // cast_column's beams
  std::optional<double> enter_grid(const Vec3& origin, double dx, double dy, double reach) const;
  void hit_object(std::uint32_t id, const Column& c) const;
  static void hit_extrusion(const std::optional<Span>& span, double zmin, double zmax,
                            const Column& c);
  bool cell_of(double x, double y, int& cx, int& cy) const;
  const std::vector<std::uint32_t>& cell(int cx, int cy) const {
    return cells_[static_cast<std::size_t>(cy) * nx_ + cx];
  }

  World world_;
  Movers movers_;
  std::vector<Box> moving_boxes_;           // the placed movers: boxes,
  std::vector<Cylinder> moving_cylinders_;  // cylinders,
  std::vector<int> moving_index_;           // and the mover of each (boxes first)
  double cell_ = 1.0;
  double x0_ = 0, y0_ = 0;  // grid corner
  int nx_ = 0, ny_ = 0;
  std::vector<std::vector<std::uint32_t>> cells_;
};

}  // namespace gpmppi::sim

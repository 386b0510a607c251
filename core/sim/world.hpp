#pragma once
// A world of primitives standing on the ground plane z = 0, in the world frame [m, rad]: static
// boxes, cylinders and spheres, and movers (movers.hpp says where a mover is at a time).

#include <array>
#include <cstdint>
#include <stdexcept>
#include <string>
#include <vector>

namespace gpmppi::sim {

/// A box standing upright, turned by yaw about its vertical axis.
struct Box {
  std::string name;
  double x = 0, y = 0, z = 0;     ///< centre [m]
  double yaw = 0;                 ///< [rad]
  double sx = 1, sy = 1, sz = 1;  ///< full sizes along its own axes [m], > 0
};

/// A vertical cylinder (a tree trunk, a post).
struct Cylinder {
  std::string name;
  double x = 0, y = 0, z = 0;  ///< centre [m]
  double radius = 0.1;         ///< [m], > 0
  double length = 1;           ///< height [m], > 0
};

struct Sphere {
  std::string name;
  double x = 0, y = 0, z = 0;  ///< centre [m]
  double radius = 0.5;         ///< [m], > 0
};

/// How a mover moves, at a constant speed.
struct Motion {
  enum class Kind { kSegment, kLoop, kWalk };
  Kind kind = Kind::kSegment;
  /// segment: its two ends, back and forth; loop: its waypoints (>= 2), round and round; walk:
  /// the corners (min, max) of the region a seeded random walk stays in.
  std::vector<std::array<double, 2>> points;
  double speed = 0.5;      ///< [m/s], > 0
  std::uint64_t seed = 1;  ///< of the walk
};

/// An obstacle that moves: an upright cylinder (radius > 0), else a box whose x axis keeps to
/// the way it goes. It stands on the ground.
struct Mover {
  std::string name;
  double radius = 0;      ///< [m]
  double sx = 0, sy = 0;  ///< a box's full sizes [m]
  double height = 1.7;    ///< [m], > 0
  Motion motion;
};

struct World {
  std::string name;
  std::vector<Box> boxes;
  std::vector<Cylinder> cylinders;
  std::vector<Sphere> spheres;
  std::vector<Mover> movers;

  /// The static primitives.
  std::size_t size() const { return boxes.size() + cylinders.size() + spheres.size(); }
};

/// A world file that cannot be used; what() names the file and the element.
class WorldError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// Every violation (non-finite pose, size not > 0), worded "<element>.<field> (<value>) must be …".
std::vector<std::string> validate(const World& world);

/// Axis-aligned bounds of the static primitives and the movers' paths, in the xy plane.
struct Bounds {
  double min_x = 0, min_y = 0, max_x = 0, max_y = 0;
};
Bounds bounds(const World& world);

/// Distance from (px, py) to the rectangle [-hx, hx] x [-hy, hy] (0 inside it).
double distance_to_rect(double px, double py, double hx, double hy);

}  // namespace gpmppi::sim

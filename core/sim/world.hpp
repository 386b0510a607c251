#pragma once
// A static world of primitives standing on the ground plane z = 0, in the world frame [m, rad].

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

struct World {
  std::string name;
  std::vector<Box> boxes;
  std::vector<Cylinder> cylinders;
  std::vector<Sphere> spheres;

  std::size_t size() const { return boxes.size() + cylinders.size() + spheres.size(); }
};

/// A world file that cannot be used; what() names the file and the element.
class WorldError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// Every violation (non-finite pose, size not > 0), worded "<element>.<field> (<value>) must be …".
std::vector<std::string> validate(const World& world);

/// Axis-aligned bounds of everything in the world, in the xy plane.
struct Bounds {
  double min_x = 0, min_y = 0, max_x = 0, max_y = 0;
};
Bounds bounds(const World& world);

}  // namespace gpmppi::sim

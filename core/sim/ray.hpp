#pragma once
// Ray–primitive intersections. A ray is origin + t·direction with a unit direction and t >= 0.
// Each function returns the distance to the first surface the ray meets at t >= 0 (from inside a
// primitive, that is where it leaves), or nothing. A ray that only touches (a tangent, an edge)
// counts as a hit.

#include <optional>

#include "sim/world.hpp"

namespace gpmppi::sim {

struct Vec3 {
  double x = 0, y = 0, z = 0;
};

struct Ray {
  Vec3 origin;
  Vec3 direction;  ///< unit length
};

std::optional<double> intersect(const Ray& ray, const Box& box);
std::optional<double> intersect(const Ray& ray, const Cylinder& cylinder);
std::optional<double> intersect(const Ray& ray, const Sphere& sphere);
/// The ground plane z = 0, seen from above.
std::optional<double> intersect_ground(const Ray& ray);

/// A horizontal interval [enter, leave] of distance along the ray's xy projection, for primitives
/// that are vertical extrusions (boxes, cylinders): the LiDAR casts one column of beams at once.
struct Span {
  double enter = 0;
  double leave = 0;
};
/// 2D origin (ox, oy), unit 2D direction (dx, dy).
std::optional<Span> span_xy(double ox, double oy, double dx, double dy, const Box& box);
std::optional<Span> span_xy(double ox, double oy, double dx, double dy, const Cylinder& cylinder);

/// For a beam rising z0 + s·slope over horizontal distance s: the first s in the span at which it
/// is within [zmin, zmax] (entering through the side, or through the top or bottom), or nothing.
std::optional<double> first_inside(const Span& span, double z0, double slope, double zmin,
                                   double zmax);

}  // namespace gpmppi::sim

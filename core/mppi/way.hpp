#pragma once
// The shortest way over the costmap to the target that the footprint's centre can take clear of
// the inscribed band (a wavefront from the target; unknown cells are free), and the controls
// that follow it. MPPI's noise cannot find a threaded motion through a door a few centimetres
// wider than the robot; a rollout that follows the way can, and MPPI weighs it as any other.

#include <array>
#include <cstdint>
#include <utility>
#include <vector>

#include "mppi/optimizer.hpp"

namespace gpmppi::mppi {

class WayFinder {
 public:
  /// clearance_weight: MppiParams::way_clearance.
  explicit WayFinder(double clearance_weight) : clearance_weight_(clearance_weight) {}
  /// The way from (x, y) to target over map; a target outside the map is reached through the
  /// map's edge (the straight line beyond it counts). From the robot's cell or, when its centre
  /// stands in the band, the nearest cell within 0.3 m that has a way; empty when there is none.
  /// The wavefront is computed again only when map_version or the target's cell changes.
  const Way& find(const CrashMap& map, std::uint64_t map_version, double x, double y,
                  const Target& target);

 private:
  void wavefront(const CrashMap& map, const Target& target);
  double clearance_weight_;
  std::vector<double> dist_;  ///< [cell]: the way's cost from there to the target
  // Dial's buckets of width res: no step is shorter (way_clearance >= 0), so a cell in the lowest
  // bucket has its final distance whichever of them goes first. [floor(d / res)]: (d, cell).
  struct Queued {
    double d;
    int k;
  };
  std::vector<std::vector<Queued>> buckets_;
  std::vector<double> factor_;  // [cell]: a step's length into it counts this many times
  std::uint64_t version_ = 0;
  long target_cell_ = -1;
  bool valid_ = false;
  Way way_;
};

/// Controls [horizon] that drive from (x, y, yaw) along way at up to `speed`, as the rollouts
/// integrate them: toward a point lookahead ahead on the way, turning in place first when it lies
/// more than 0.5 rad off the heading, slowing to stop at the way's end.
void follow_way(const Way& way, double x, double y, double yaw, double speed, double lookahead,
                const MppiParams& params, float* v, float* w);

}  // namespace gpmppi::mppi

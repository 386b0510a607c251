#pragma once
// OctoMap mapping limited to what a local costmap needs: the points within max_range whose height
// is in the obstacle band (with a margin), ray-cast from the sensor, so that a VLP-16 scan costs
// milliseconds, not the 0.2–0.8 s of stock full-range insertion. Every voxel update also updates
// a 2D column summary (which band voxels are known and occupied), from which the costmap is read
// without iterating the tree, and which spares a search before each update. Only band voxels are
// kept: the tree is the band, not the whole scene.

#include <octomap/OcTree.h>

#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "config/field.hpp"

namespace gpmppi::costmap {

struct MapperParams {
  double resolution = 0.05;  ///< voxel edge [m]
  double band_min = 0.4;     ///< obstacle band, height above the ground [m]
  double band_max = 0.6;
  double band_margin = 0.1;  ///< points this far outside the band still clear free space [m]
  double max_range = 5.0;    ///< rays are cut here; farther points only clear free space [m]
  double keep_radius = 8.0;  ///< trimming keeps the tree within this of the robot (xy) [m]
  double trim_every = 2.0;   ///< trim when the robot has moved this far since the last trim [m]
  double prob_hit = 0.7;     ///< OctoMap's sensor model and clamping
  double prob_miss = 0.4;
  double clamp_min = 0.1192;
  double clamp_max = 0.971;
  double occupancy_threshold = 0.5;
  /// For movers (docs/design.md, Movers), 1 by default: what the map does without them. Above 1,
  /// a band voxel is mapped occupied once its column was hit in this many scans in a row (before,
  /// only the scans that hit it show it), and what the last scan saw wins over the map; a mover
  /// does not stay on a column that long and leaves no trail. Off by default because with 10 the
  /// static missions lost a little (Table I MU2: 37 of 40; docs/measurements.md, Moving obstacles).
  int persist_scans = 1;

  /// Messages worded costmap.<field>: the costmap component reads these keys flat.
  std::vector<std::string> validate() const;
  template <class V>
  void visit(V& v) {
    using namespace config;
    v("resolution", resolution, in_above(0.005, 1, "m"));
    v("band_min", band_min, unit("m"));
    v("band_max", band_max, rule(kBandMaxRule, "m"));
    v("band_margin", band_margin, ge(0, "m"));
    v("max_range", max_range, gt(0, "m"));
    v("keep_radius", keep_radius, rule("> max_range", "m"));
    v("trim_every", trim_every, gt(0, "m"));
    v("prob_hit", prob_hit, in_open(0.5, 1));
    v("prob_miss", prob_miss, in_open(0, 0.5));
    v("clamp_min", clamp_min, rule("in (0, occupancy_threshold)"));
    v("clamp_max", clamp_max, rule("in (occupancy_threshold, 1)"));
    v("occupancy_threshold", occupancy_threshold, in_open(0, 1));
    v("persist_scans", persist_scans, in(1, 255));
  }
  static constexpr const char* kBandMaxRule = "> band_min, at most 8 voxels above it";
};

struct Point3 {
  double x = 0, y = 0, z = 0;
};

struct InsertStats {
  std::size_t used = 0;          ///< points ray-cast
  std::size_t non_finite = 0;    ///< dropped: NaN or infinite
  std::size_t beyond_range = 0;  ///< farther than max_range: free space only
  std::size_t off_band = 0;  ///< outside the band and its margin: free space up to the band's edge
};

enum class ColumnState : std::uint8_t { kUnknown, kFree, kOccupied };

class OctoMapper {
 public:
  explicit OctoMapper(const MapperParams& params);

  /// Integrates points given in the world frame, seen from the sensor at origin (finite).
  InsertStats insert(const std::vector<Point3>& points, const Point3& origin);

  /// The band of the column at world (x, y). With persist_scans above 1, what the last scan saw
  /// of it wins over what the map remembers: a band voxel it hit makes the column occupied at
  /// once, and a column whose every occupied voxel it saw through is free. So a mover is in the
  /// costmap from the scan that first hits it, and gone from the scan that no longer does; what
  /// the last scan did not see, the map keeps (a static obstacle out of sight stays).
  ColumnState column(double x, double y) const;

  /// The centres (x, y) of the columns the last scan hit that are not mapped yet: what moves,
  /// and what was seen for under persist_scans.
  const std::vector<std::array<double, 2>>& fresh() const { return fresh_; }

  /// Deletes voxels farther than keep_radius from (x, y) once the robot has moved trim_every.
  /// Returns the voxels deleted.
  std::size_t trim(double x, double y);

  /// Writes the tree as an OctoMap binary .bt file (octovis reads it). False on failure.
  bool write(const std::string& path);

  const octomap::OcTree& tree() const { return tree_; }
  std::size_t memory_bytes() const;
  const MapperParams& params() const { return params_; }

 private:
  // The band voxels of one column, one bit per layer (at most 8): known, and occupied.
  struct Column {
    std::uint32_t scan = 0;        // the scan that set `seen`
    std::uint16_t kx = 0, ky = 0;  // the column's key, to tell slot reuse
    std::uint8_t known = 0, occupied = 0;
    std::uint8_t seen = 0;    // band voxels updated in this scan (each once, hits first)
    std::uint8_t hit = 0;     // of those, the ones hit
    std::uint8_t streak = 0;  // scans in a row, up to this one, that hit the column
    bool used = false;
  };
  static constexpr int kSlots = 1024;  // columns kept: 51 m a side at 0.05 m
  Column& slot(std::uint16_t kx, std::uint16_t ky);
  // The leaves of the band voxels of columns near the robot, so that an update skips OctoMap's
  // two descents of the tree (the search of its early abort, then the update's own), which were
  // most of an insert. Direct-mapped by column; forgotten whenever the tree is rebuilt (trim()).
  struct Leaves {
    std::uint16_t kx = 0, ky = 0;
    bool used = false;
    std::array<octomap::OcTreeNode*, 8> node{};
  };
  static constexpr int kLeafSlots = 256;  // 12.8 m a side at 0.05 m, beyond max_range twice
  octomap::OcTreeNode*& leaf(std::uint16_t kx, std::uint16_t ky, int layer);
  const Column* find(std::uint16_t kx, std::uint16_t ky) const;
  /// Updates a band voxel once per scan (false when already updated or not in the band); a hit
  /// reaches the tree only once its column has persisted.
  bool update(const octomap::OcTreeKey& key, bool occupied);
  void clear_ray(const octomap::point3d& origin, const octomap::point3d& end);

  MapperParams params_;
  octomap::OcTree tree_;
  std::uint16_t band_lo_ = 0, band_hi_ = 0;  // z keys of the band
  std::vector<Column> columns_;
  std::vector<Leaves> leaves_;
  octomap::KeySet ends_;
  std::vector<std::array<double, 2>> fresh_;
  std::uint32_t scan_ = 0;
  octomap::KeyRay ray_;
  double trimmed_x_ = 1e300, trimmed_y_ = 1e300;
};

}  // namespace gpmppi::costmap

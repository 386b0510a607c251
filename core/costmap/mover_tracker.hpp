#pragma once
// Movers tracked from successive scans: the columns a scan hits that the map has not taken in
// (OctoMapper::fresh) are grouped into clusters, each cluster joins the track whose prediction is
// nearest, and an alpha-beta filter gives each track its position and velocity. A track that
// keeps moving is a mover; the planner costs its rollouts against where movers will be.

#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "config/field.hpp"

namespace gpmppi::costmap {

struct TrackerParams {
  double link = 0.15;         ///< columns this close are one cluster [m]
  double max_extent = 1.2;    ///< a wider cluster is structure coming into view, not tracked [m]
  double gate = 0.6;          ///< a cluster joins a track predicted within this [m]
  double alpha = 0.6;         ///< of the alpha-beta filter: position
  double beta = 0.3;          ///< and velocity
  double moving_speed = 0.2;  ///< a confirmed track this fast is a mover [m/s]
  int confirm_scans = 3;      ///< scans a track is seen before it counts
  int forget_scans = 3;       ///< scans unseen before a track is dropped

  template <class V>
  void visit(V& v) {
    using namespace config;
    v("track_link", link, gt(0, "m"));
    v("track_max_extent", max_extent, gt(0, "m"));
    v("track_gate", gate, gt(0, "m"));
    v("track_alpha", alpha, in_open(0, 1));
    v("track_beta", beta, in_open(0, 1));
    v("track_moving_speed", moving_speed, ge(0, "m/s"));
    v("track_confirm_scans", confirm_scans, in(1, 100));
    v("track_forget_scans", forget_scans, in(1, 100));
  }
};

struct Track {
  std::uint32_t id = 0;
  double x = 0, y = 0;    ///< centre [m]
  double vx = 0, vy = 0;  ///< [m/s]
  double radius = 0;      ///< of the cluster about its centre [m]
  int seen = 0;           ///< scans it was seen in
  int missed = 0;         ///< scans in a row it was not
};

class MoverTracker {
 public:
  explicit MoverTracker(const TrackerParams& params) : params_(params) {}
  /// The scan at time t [s] and its fresh columns.
  void update(double t, const std::vector<std::array<double, 2>>& fresh);
  const std::vector<Track>& tracks() const { return tracks_; }
  /// The tracks seen in the last scan, confirm_scans in all, at moving_speed or more.
  std::vector<Track> movers() const;

 private:
  struct Cluster {
    double x = 0, y = 0, extent = 0;
  };
  std::vector<Cluster> cluster(const std::vector<std::array<double, 2>>& fresh) const;

  TrackerParams params_;
  std::vector<Track> tracks_;
  std::uint32_t next_id_ = 1;
  double last_t_ = 0;
  bool started_ = false;
};

}  // namespace gpmppi::costmap

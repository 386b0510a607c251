#include "message_text.hpp"

#include <algorithm>
#include <iomanip>
#include <sstream>

#include "mppi/kernels.hpp"
#include "sim/episode.hpp"

namespace gpmppi::tools {

namespace {

std::string stamp(const builtin_interfaces::msg::Time& t) {
  std::ostringstream o;
  o << "{sec: " << t.sec() << ", nanosec: " << t.nanosec() << "}";
  return o.str();
}

template <class Array>
std::string floats(const Array& a, std::size_t n, std::size_t shown = 6) {
  std::ostringstream o;
  o << "[";
  for (std::size_t i = 0; i < std::min(n, shown); ++i) o << (i ? ", " : "") << a[i];
  if (n > shown) o << ", … (" << n << " values)";
  o << "]";
  return o.str();
}

}  // namespace

std::string to_text(const gpmppi_msgs::msg::PointCloud& m) {
  std::ostringstream o;
  const auto& p = m.sensor_pose();
  o << "stamp: " << stamp(m.stamp()) << "\nseq: " << m.seq() << "\ncount: " << m.count()
    << "\nsensor_pose: {x: " << p.x() << ", y: " << p.y() << ", z: " << p.z() << ", qx: " << p.qx()
    << ", qy: " << p.qy() << ", qz: " << p.qz() << ", qw: " << p.qw() << "}\npoints:";
  const std::size_t n = std::min<std::size_t>(m.count(), m.points().size());
  for (std::size_t i = 0; i < std::min<std::size_t>(n, 3); ++i) {
    const auto& q = m.points()[i];
    o << "\n  - {x: " << q.x() << ", y: " << q.y() << ", z: " << q.z()
      << ", intensity: " << q.intensity() << "}";
  }
  if (n > 3) o << "\n  - … (" << n << " points)";
  return o.str();
}

std::string to_text(const gpmppi_msgs::msg::Odometry& m) {
  std::ostringstream o;
  o << "stamp: " << stamp(m.stamp()) << "\nx: " << m.x() << "\ny: " << m.y() << "\nyaw: " << m.yaw()
    << "\nlinear_velocity: " << m.linear_velocity()
    << "\nangular_velocity: " << m.angular_velocity();
  return o.str();
}

std::string to_text(const gpmppi_msgs::msg::Goal& m) {
  std::ostringstream o;
  o << "stamp: " << stamp(m.stamp()) << "\nid: " << m.id() << "\nx: " << m.x() << "\ny: " << m.y()
    << "\nyaw: " << m.yaw();
  return o.str();
}

std::string to_text(const gpmppi_msgs::msg::Episode& m) {
  std::ostringstream o;
  o << "stamp: " << stamp(m.stamp()) << "\noutcome: " << m.outcome() << " ("
    << sim::to_string(static_cast<sim::Outcome>(m.outcome())) << ")\ntime: " << m.time()
    << "\ndistance: " << m.distance() << "\ncommands: " << m.commands()
    << "\nrefused: " << m.refused();
  return o.str();
}

std::string to_text(const gpmppi_msgs::msg::Costmap& m) {
  std::ostringstream o;
  const std::size_t n =
      std::min<std::size_t>(std::size_t{m.width()} * m.height(), m.cells().size());
  std::size_t free = 0, lethal = 0, unknown = 0;
  for (std::size_t i = 0; i < n; ++i) {
    const auto c = m.cells()[i];
    free += c == 0;
    lethal += c >= 253 && c <= 254;
    unknown += c == 255;
  }
  o << "stamp: " << stamp(m.stamp()) << "\nsource_stamp: " << stamp(m.source_stamp())
    << "\norigin: {x: " << m.origin_x() << ", y: " << m.origin_y()
    << "}\nresolution: " << m.resolution() << "\nwidth: " << m.width() << "\nheight: " << m.height()
    << "\ncells: {free: " << free << ", inflated: " << n - free - lethal - unknown
    << ", lethal_or_inscribed: " << lethal << ", unknown: " << unknown << "}";
  const std::uint32_t movers = std::min<std::uint32_t>(m.mover_count(), m.movers().size());
  o << "\nmovers:" << (movers == 0 ? " []" : "");
  for (std::uint32_t i = 0; i < movers; ++i) {
    const auto& t = m.movers()[i];
    o << "\n  - {id: " << t.id() << ", x: " << t.x() << ", y: " << t.y() << ", vx: " << t.vx()
      << ", vy: " << t.vy() << ", radius: " << t.radius() << "}";
  }
  return o.str();
}

std::string to_text(const visualization_msgs::msg::MarkerArray& m) {
  std::ostringstream o;
  o << "markers:" << (m.markers().empty() ? " []" : "");
  for (const auto& k : m.markers()) {
    o << "\n  - {ns: " << k.ns() << ", id: " << k.id() << ", text: " << k.text()
      << ", x: " << k.pose().position().x() << ", y: " << k.pose().position().y() << "}";
  }
  return o.str();
}

std::string to_text(const gpmppi_msgs::msg::Subgoal& m) {
  std::ostringstream o;
  static const char* kStatus[] = {"NO_FRONTIER", "FRONTIER",       "GOAL_VISIBLE", "NO_GOAL",
                                  "BAD_INPUT",   "TOO_FEW_POINTS", "FIT_FAILED"};
  o << "stamp: " << stamp(m.stamp()) << "\nsource_stamp: " << stamp(m.source_stamp())
    << "\nstatus: " << (m.status() < 7 ? kStatus[m.status()] : "?") << "\nx: " << m.x()
    << "\ny: " << m.y() << "\nselected: " << m.selected() << "\ncandidates:";
  for (std::size_t i = 0; i < std::min<std::size_t>(m.candidate_count(), m.candidates().size());
       ++i) {
    const auto& c = m.candidates()[i];
    o << "\n  - {x: " << c.x() << ", y: " << c.y() << ", azimuth: " << c.azimuth()
      << ", cost: " << c.cost() << "}";
  }
  return o.str();
}

std::string term_costs_text(const float* costs) {
  std::ostringstream o;
  o << std::setprecision(4) << "term_costs: {";
  for (int t = 0; t < mppi::kernels::kTerms; ++t) {
    o << (t ? ", " : "") << mppi::kernels::kTermNames[t] << ": " << costs[t];
  }
  o << "}";
  return o.str();
}

std::string lethal_share_text(const float* share) {
  namespace k = mppi::kernels;
  std::ostringstream o;
  o << std::setprecision(3) << "lethal_share: {" << k::kTermNames[k::kCollision] << ": "
    << share[k::kCollision] << ", " << k::kTermNames[k::kInscribed] << ": " << share[k::kInscribed]
    << "}";
  return o.str();
}

std::string to_text(const gpmppi_msgs::msg::Plan& m) {
  std::ostringstream o;
  static const char* kMode[] = {"DIRECT", "SM", "RM"};
  o << "stamp: " << stamp(m.stamp()) << "\nsource_stamp: " << stamp(m.source_stamp())
    << "\nmode: " << (m.mode() < 3 ? kMode[m.mode()] : "?") << "\nmean_speed: " << m.mean_speed()
    << "\ntarget: {x: " << m.target_x() << ", y: " << m.target_y() << "}\nposes: " << m.count();
  if (m.count() > 0 && m.count() <= m.poses().size()) {
    const auto& last = m.poses()[m.count() - 1];
    o << " (last: {x: " << last.x() << ", y: " << last.y() << ", yaw: " << last.yaw() << "})";
  }
  o << "\n"
    << term_costs_text(m.term_costs().data()) << "\n"
    << lethal_share_text(m.lethal_share().data());
  return o.str();
}

std::string to_text(const gpmppi_msgs::msg::Surface& m) {
  std::ostringstream o;
  const std::size_t n =
      std::min<std::size_t>(std::size_t{m.azimuth_count()} * m.elevation_count(), m.mean().size());
  o << "stamp: " << stamp(m.stamp()) << "\nsource_stamp: " << stamp(m.source_stamp())
    << "\ngrid: " << m.azimuth_count() << " x " << m.elevation_count()
    << "\nvariance_threshold: " << m.variance_threshold() << "\nmean: " << floats(m.mean(), n)
    << "\nvariance: " << floats(m.variance(), n) << "\nfrontiers: " << m.frontier_count();
  return o.str();
}

std::string to_text(const gpmppi_msgs::msg::Clock& m) {
  std::ostringstream o;
  o << "stamp: " << stamp(m.stamp()) << "\ntick: " << m.tick() << "\nscan_tick: " << m.scan_tick();
  return o.str();
}

std::string to_text(const gpmppi_msgs::msg::Diagnostics& m) {
  std::ostringstream o;
  const auto text = [](const auto& padded) {
    std::string t(padded.begin(), padded.end());
    t.resize(t.find('\0') == std::string::npos ? t.size() : t.find('\0'));
    return t;
  };
  o << "stamp: " << stamp(m.stamp()) << "\nname: " << text(m.name()) << "\ncycles: " << m.cycles()
    << "\ndropped: " << m.dropped() << "\nrejected: " << m.rejected()
    << "\ncycle_ms_mean: " << m.cycle_ms_mean() << "\ncycle_ms_max: " << m.cycle_ms_max()
    << "\nstate: " << text(m.state());
  return o.str();
}

std::string to_text(const geometry_msgs::msg::Twist& m) {
  std::ostringstream o;
  o << "linear: {x: " << m.linear().x() << ", y: " << m.linear().y() << ", z: " << m.linear().z()
    << "}\nangular: {x: " << m.angular().x() << ", y: " << m.angular().y()
    << ", z: " << m.angular().z() << "}";
  return o.str();
}

}  // namespace gpmppi::tools

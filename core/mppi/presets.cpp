#include "mppi/presets.hpp"

namespace gpmppi::mppi {

const std::vector<std::string>& preset_names() {
  static const std::vector<std::string> names{"gpmppi", "paper", "authors"};
  return names;
}

namespace {

void paper(MppiParams& m, GuidanceParams& g, EscapeParams& r) {
  m.crash_stop_time = 0;
  m.primitive_speeds = 0;
  m.primitive_pivots = false;
  m.crash_level = 1;  // any cell above 0
  m.footprint_padding = 0;
  m.padding_per_speed = 0;
  m.way_rollouts = 0;
  m.proximity_cost = 0;
  m.mover_cost = 0;
  m.q_distance = 0;
  m.approach_radius = 0;
  m.align_radius = 0;
  g.hysteresis = 0;
  g.sm_goal_radius = 0;
  g.subgoal_margin = 0;
  g.visited_cost = 0;
  g.stall_on_goal_only = false;
  g.subgoal_stall = 0;
  g.engage_on_blocked_plan = false;
  r.stall_time = 0;
}

}  // namespace

void apply_preset(Preset preset, MppiParams& mppi, GuidanceParams& guidance, EscapeParams& escape) {
  switch (preset) {
    case Preset::kGpmppi:  // the structs' own defaults
      return;
    case Preset::kPaper:
      paper(mppi, guidance, escape);
      return;
    case Preset::kAuthors:
      paper(mppi, guidance, escape);
      mppi.dt_scaled_cost = true;
      mppi.rollout_clamp = 0.6;
      mppi.aim_heading = true;
      mppi.q_yaw_heading = 30;
      return;
  }
}

}  // namespace gpmppi::mppi

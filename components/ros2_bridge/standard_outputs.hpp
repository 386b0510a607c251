#pragma once
// The stack's outputs as standard ROS 2 messages, for the bridge (which publishes them) and the
// recorder (the costmap's grid, the guidance's markers): the messages' buffers are kept from one
// to the next, and the markers keep what they need of the last plan.

#include <optional>
#include <string>
#include <utility>

#include "nav_msgs/msg/OccupancyGrid.h"
#include "nav_msgs/msg/Path.h"
#include "ros2_bridge/conversions.hpp"
#include "visualization_msgs/msg/MarkerArray.h"

namespace gpmppi::ros2_bridge {

class StandardOutputs {
 public:
  explicit StandardOutputs(std::string frame) : frame_(std::move(frame)) {}

  const nav_msgs::msg::OccupancyGrid& of(const gpmppi_msgs::msg::Costmap& costmap) {
    to_occupancy_grid(costmap, frame_, grid_);
    return grid_;
  }
  const nav_msgs::msg::Path& of(const gpmppi_msgs::msg::Plan& plan) {
    to_path(plan, frame_, path_);
    marks_ = marks_of(plan);
    return path_;
  }
  /// What the markers show of a plan, without its Path.
  void remember(const gpmppi_msgs::msg::Plan& plan) { marks_ = marks_of(plan); }
  const visualization_msgs::msg::MarkerArray& of(const gpmppi_msgs::msg::Subgoal& subgoal) {
    to_markers(subgoal, marks_, frame_, markers_);
    return markers_;
  }

 private:
  std::string frame_;
  nav_msgs::msg::OccupancyGrid grid_;
  nav_msgs::msg::Path path_;
  visualization_msgs::msg::MarkerArray markers_;
  std::optional<PlanMarks> marks_;
};

}  // namespace gpmppi::ros2_bridge

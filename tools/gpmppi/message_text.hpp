#pragma once
// Human-readable text of each message type, for `gpmppi topic echo`. Large arrays are summarised.

#include <string>

#include "runtime/dds/message_types.hpp"

namespace gpmppi::tools {

std::string to_text(const gpmppi_msgs::msg::PointCloud& m);
std::string to_text(const gpmppi_msgs::msg::Odometry& m);
std::string to_text(const gpmppi_msgs::msg::Goal& m);
std::string to_text(const gpmppi_msgs::msg::Costmap& m);
std::string to_text(const gpmppi_msgs::msg::Subgoal& m);
std::string to_text(const gpmppi_msgs::msg::Plan& m);
std::string to_text(const gpmppi_msgs::msg::Surface& m);
std::string to_text(const gpmppi_msgs::msg::Clock& m);
std::string to_text(const gpmppi_msgs::msg::Diagnostics& m);
std::string to_text(const gpmppi_msgs::msg::Episode& m);
std::string to_text(const geometry_msgs::msg::Twist& m);
std::string to_text(const visualization_msgs::msg::MarkerArray& m);

/// A Plan's cost per term, "term_costs: {goal: 559, …}", from its kernels::kTerms values.
std::string term_costs_text(const float* costs);
/// The share of rollouts each crash term made pay, "lethal_share: {collision: 0.08, …}".
std::string lethal_share_text(const float* share);

}  // namespace gpmppi::tools

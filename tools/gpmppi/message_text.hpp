#pragma once
// Human-readable text of each message type, for `gpmppi topic echo`. Large arrays are summarised.

#include <string>

#include "runtime/message_types.hpp"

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

}  // namespace gpmppi::tools

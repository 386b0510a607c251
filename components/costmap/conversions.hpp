#pragma once
// Between costmap messages and core types; every incoming message is checked here.

#include <optional>
#include <string>
#include <vector>

#include "costmap/local_costmap.hpp"
#include "costmap/mover_tracker.hpp"

namespace gpmppi_msgs::msg {
class PointCloud;
class Costmap;
}  // namespace gpmppi_msgs::msg

namespace gpmppi::costmap {

/// The cloud's points in the world frame and the sensor origin, or an error naming why the whole
/// cloud is refused (a count beyond capacity, a non-finite or non-unit sensor pose). Non-finite
/// points pass through: the mapper drops and counts them.
std::optional<std::string> to_world(const gpmppi_msgs::msg::PointCloud& cloud,
                                    std::vector<Point3>& points, Point3& origin);

/// Fills a Costmap message (stamps are set by the caller).
void to_message(const LocalCostmap& map, gpmppi_msgs::msg::Costmap& out);
/// The movers, the first MOVER_CAPACITY of them.
void to_message(const std::vector<Track>& movers, gpmppi_msgs::msg::Costmap& out);

}  // namespace gpmppi::costmap

#pragma once
// nav2's cost values and inflation (nav2_costmap_2d InflationLayer), with an exact Euclidean
// distance transform instead of a per-cell search.

#include <cstdint>
#include <string>
#include <vector>

#include "config/field.hpp"

namespace gpmppi::costmap {

inline constexpr std::uint8_t kFree = 0;
inline constexpr std::uint8_t kInscribed = 253;
inline constexpr std::uint8_t kLethal = 254;
inline constexpr std::uint8_t kUnknown = 255;

struct InflationParams {
  /// [m]: the planner's footprint_half (0.22) and footprint_padding (0.02); the planner counts
  /// the footprint's centre on this band a crash. The paper's is 0.22.
  double inscribed_radius = 0.24;
  /// [m]; the paper inflates by 0.22 m. Beyond the inscribed radius the cost decays (nav2's
  /// formula); the planner pays it as proximity, and crashes only within 0.22 m.
  double inflation_radius = 0.6;
  double cost_scaling_factor = 3.0;  ///< [1/m]

  /// Messages worded costmap.<field>: the costmap component reads these keys flat.
  std::vector<std::string> validate() const;
  template <class V>
  void visit(V& v) {
    using namespace config;
    v("inscribed_radius", inscribed_radius, ge(0, "m"));
    v("inflation_radius", inflation_radius, rule(">= inscribed_radius", "m"));
    v("cost_scaling_factor", cost_scaling_factor, gt(0, "1/m"));
  }
};

/// nav2's cost at a distance [m] from the nearest lethal cell: 254 at 0, 253 within the inscribed
/// radius, 252 exp(-factor (d - inscribed)) out to the inflation radius, 0 beyond.
std::uint8_t inflation_cost(double distance, const InflationParams& params);

/// Inflates lethal cells of a width x height grid in place; unknown cells stay unknown.
/// scratch is reused between calls.
class Inflator {
 public:
  void inflate(std::uint8_t* cells, int width, int height, double resolution,
               const InflationParams& params);

 private:
  std::vector<double> dist_, f_, d_, z_;
  std::vector<int> v_;
  std::vector<std::uint8_t> table_;
};

}  // namespace gpmppi::costmap

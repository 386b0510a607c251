#pragma once
// The physical bounds inputs are checked against, one definition for every component.

namespace gpmppi::runtime {

/// Positions within this of the origin [m]: 1,000 km, where float positions are still good to
/// 6 cm. Finite but larger values (x = 3e38) made every rollout's cost non-finite.
inline constexpr double kWorldExtent = 1e6;

}  // namespace gpmppi::runtime

#pragma once
// Small synthetic maps for the world and sensor tests.

#include <memory>

#include "asvsim/world/land_map.hpp"
#include "asvsim/world/world.hpp"

namespace asvsim::testing {

/// A 1 km square map with land for x >= coast_x (a straight coast running
/// east-west, the vessel at the origin facing it when heading north).
inline std::shared_ptr<const LandMap> straightCoastMap(double coast_x = 20.0, double coast_height = 1.0) {
  Box2 b;
  b.add({-500, -500});
  b.add({500, 500});
  MapOptions opt;
  opt.coast_height_m = coast_height;
  return std::make_shared<const LandMap>(
      makeMapFromRings({{{coast_x, -600}, {coast_x, 600}, {700, 600}, {700, -600}}}, b, opt));
}

/// A 1 km square map with no land.
inline std::shared_ptr<const LandMap> openSeaMap() {
  Box2 b;
  b.add({-500, -500});
  b.add({500, 500});
  return std::make_shared<const LandMap>(makeMapFromRings({}, b));
}

}  // namespace asvsim::testing

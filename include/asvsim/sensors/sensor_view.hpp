#pragma once
/// \file
/// What a controller may know of the world around its vessel: the vessel's
/// own sensor readings, never the simulator's ground truth of obstacles
/// (docs/navigation.md, "What the navigation knows"). The runner fills it
/// in-process from the vessel's sensor suite; asvsim-nav fills it from the
/// service's `laser` and `ais` topics, so both see the same numbers.

#include <vector>

#include "asvsim/sensors/ais.hpp"
#include "asvsim/sensors/laser.hpp"

namespace asvsim {

struct SensorView {
  const LaserParams* laser_params = nullptr;     ///< null: no laser fitted
  const LaserScan* laser = nullptr;              ///< the latest scan; null: none yet
  const std::vector<AisTarget>* ais = nullptr;   ///< the AIS targets heard; null: no AIS receiver
};

}  // namespace asvsim

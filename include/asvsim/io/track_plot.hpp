#pragma once
/// \file
/// A picture of a run: the vessels' tracks over the map (land, water), with
/// the boats, shallows, mission waypoints and events, and a scale bar. PNG.

#include <string>
#include <vector>

#include "asvsim/sim/simulation.hpp"
#include "asvsim/world/geometry.hpp"

namespace asvsim {

struct TrackPlotInput {
  const SimModel* model = nullptr;             ///< map and vessels
  const SimState* state = nullptr;             ///< boats and shallows as they are at the end, events
  std::vector<std::vector<Vec2>> tracks;       ///< per vessel, world frame [m]
  std::vector<std::vector<Vec2>> waypoints;    ///< per vessel, the mission's goals [m] (may be empty)
  int max_size_px = 1000;                      ///< the longer side of the image
  double min_extent_m = 200.0;                 ///< the smallest area shown
};

/// Writes the PNG; throws std::runtime_error naming the path on failure.
void writeTrackPlot(const std::string& path, const TrackPlotInput& in);

}  // namespace asvsim

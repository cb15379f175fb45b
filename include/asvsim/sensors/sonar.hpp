#pragma once
/// \file
/// Mechanically scanned sonar (docs/sensors.md; a Tritech Micron DST,
/// thesis 3.3.2.4). The head sweeps a sector ahead (default 180 deg) back and
/// forth in `scanlines` steps; scanline i looks at the bearing
/// -sector/2 + i * sector/(scanlines-1) from the bow (clockwise positive, so
/// line 0 is to port). One ping per scanline takes the two-way travel time
/// 2 * range / c (c = 1500 m/s): a 100-line sweep at 25 m takes 3.333 s
/// (thesis chapter 4.5). Range: 25 m below 1.2 m/s, 50 m above.
///
/// A scanline is a horizontal segment from the vessel; a bin (range/bins
/// long) reads 100 when any of these overlaps it, else 0:
///  - land (every stretch of the line over land, found from the coast
///    crossings and the land flag at the vessel),
///  - boat hulls (they all reach below the waterline; convex-polygon clip),
///  - shallows (exact line-ellipse intersection; a line that starts or ends
///    inside an ellipse is clipped, thesis 3.3.2.4).
/// Like the seed, there is no acoustic shadow behind a target, and waves are
/// ignored.

#include <cstdint>
#include <vector>

#include "asvsim/core/time.hpp"
#include "asvsim/core/units.hpp"
#include "asvsim/sensors/pose.hpp"
#include "asvsim/world/world.hpp"

namespace asvsim {

struct SonarParams {
  double sector_rad = kPi;              ///< swept sector, centred ahead [rad]
  int scanlines = 100;                  ///< scanlines per sweep
  int bins = 100;                       ///< bins per scanline
  double range_slow_m = 25.0;           ///< range below speed_threshold_mps [m]
  double range_fast_m = 50.0;           ///< range at or above it [m]
  double speed_threshold_mps = 1.2;     ///< [m/s]
  double sound_speed_mps = 1500.0;      ///< [m/s]
};

inline constexpr std::uint8_t kSonarEcho = 100;

/// The sonar's evolving state: where the head is and the latest sweep.
struct SonarState {
  int line = 0;                       ///< scanline of the next ping, written by pingSonar
  int direction = 1;                  ///< +1 sweeping to starboard, -1 to port, written by pingSonar
  std::vector<std::uint8_t> matrix;   ///< scanlines x bins (row = scanline), 0 or 100, written by pingSonar
};

/// One ping's result.
struct SonarPing {
  int line = 0;                      ///< scanline index
  double bearing_rad = 0.0;          ///< from the bow, clockwise [rad]
  double range_m = 0.0;              ///< range of this ping [m]
  SimTimeNs duration_ns = 0;         ///< two-way travel time [ns]: schedule the next ping after it
  std::vector<std::uint8_t> bins;    ///< bins values, 0 or 100, bin 0 nearest
};

SonarState makeSonarState(const SonarParams& p);

/// Range for the vessel's speed [m].
inline double sonarRange(const SonarParams& p, double speed_mps) {
  return speed_mps < p.speed_threshold_mps ? p.range_slow_m : p.range_fast_m;
}
/// Two-way travel time of one ping [ns].
inline SimTimeNs sonarPingNs(const SonarParams& p, double range_m) { return secondsToNs(2.0 * range_m / p.sound_speed_mps); }
/// Bearing of scanline i from the bow, clockwise [rad].
inline double sonarLineBearing(const SonarParams& p, int i) {
  return p.scanlines > 1 ? -0.5 * p.sector_rad + i * p.sector_rad / (p.scanlines - 1) : 0.0;
}

/// Fills bins (size = p.bins) for a scanline at world bearing bearing_rad
/// (from north, clockwise) from (x, y) with the given range. Pure.
void sonarScanline(const SonarParams& p, const World& world, double x_m, double y_m, double bearing_rad, double range_m,
                   std::uint8_t* bins);

/// Pings the current scanline, writes it into the sweep matrix and moves the
/// head to the next line (back and forth across the sector).
SonarPing pingSonar(const SonarParams& p, const World& world, const VesselPose& pose, SonarState& state);

/// A whole sweep (every scanline once, in order) into state.matrix; returns
/// its duration [ns]. It gathers the coast edges, hulls and shallows within
/// range once and crosses each with the lines it spans; bin for bin it gives
/// what sonarScanline gives for each line.
SimTimeNs sweepSonar(const SonarParams& p, const World& world, const VesselPose& pose, SonarState& state);

}  // namespace asvsim

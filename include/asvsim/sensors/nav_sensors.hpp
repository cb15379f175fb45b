#pragma once
/// \file
/// GPS, compass and depth sounder (docs/sensors.md): plain functions over
/// the vessel's pose and velocity, each with an optional seeded Gaussian noise.
/// Their rates are kept by the vessel's sensor suite (sensors/suite.hpp).

#include "asvsim/core/random.hpp"
#include "asvsim/geo/georef.hpp"
#include "asvsim/sensors/pose.hpp"
#include "asvsim/world/world.hpp"

namespace asvsim {

struct GpsParams {
  double rate_hz = 1.0;               ///< fixes per second [Hz]
  double position_std_m = 0.0;        ///< horizontal noise per axis (north, east) [m]
  double sog_std_mps = 0.0;           ///< speed over ground noise [m/s]
  double cog_std_rad = 0.0;           ///< course over ground noise [rad]
};

struct GpsFix {
  LatLon position;        ///< WGS84 [deg]
  double sog_mps = 0.0;   ///< speed over ground [m/s], >= 0
  double cog_rad = 0.0;   ///< course over ground from north, clockwise, [0, 2 pi) [rad]
};

/// A fix: the position (plus noise) through the georeference; SOG and COG
/// from the velocity over ground. rng may be null when all noise is 0.
GpsFix readGps(const GpsParams& p, const Georef& georef, const VesselPose& pose, Rng* rng = nullptr);

struct CompassParams {
  double rate_hz = 10.0;         ///< [Hz]
  double heading_std_rad = 0.0;  ///< noise [rad]
};

/// Heading from north, clockwise, in [0, 2 pi) [rad].
double readCompass(const CompassParams& p, const VesselPose& pose, Rng* rng = nullptr);

struct DepthSounderParams {
  double rate_hz = 5.0;            ///< [Hz]
  double transducer_depth_m = 0.3; ///< depth of the transducer below the waterline (the keel) [m]
  double std_m = 0.0;              ///< noise [m]
  double max_depth_m = 200.0;      ///< readings are clamped to [0, max] [m]
};

/// Depth of water under the transducer [m]: the map's bathymetry, or the top
/// of a shallow the vessel is over if that is shallower, minus the
/// transducer's depth; 0 on land.
double readDepth(const DepthSounderParams& p, const World& world, const VesselPose& pose, Rng* rng = nullptr);

}  // namespace asvsim

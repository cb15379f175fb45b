#pragma once
/// \file
/// What the sensors need to know about the vessel: its pose and velocity in
/// the world frame (NED, docs/architecture.md, "Frames and units"). The integration fills it from
/// the vessel state and the wave at the vessel.

namespace asvsim {

struct VesselPose {
  double x_m = 0.0;        ///< north [m]
  double y_m = 0.0;        ///< east [m]
  double psi_rad = 0.0;    ///< heading from north, clockwise [rad]
  double roll_rad = 0.0;   ///< roll, positive starboard side down [rad] (from the wave slope)
  double pitch_rad = 0.0;  ///< pitch, positive bow up [rad] (from the wave slope)
  double heave_m = 0.0;    ///< elevation of the waterline, up [m] (the wave elevation at the vessel)
  double vn_mps = 0.0;     ///< velocity over ground, north [m/s]
  double ve_mps = 0.0;     ///< velocity over ground, east [m/s]
};

}  // namespace asvsim

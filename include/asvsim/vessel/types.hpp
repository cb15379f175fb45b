#pragma once
/// \file
/// Small plain types shared by the vessel models.

namespace asvsim {

/// Body-frame velocity relative to the water and its time derivative share this shape.
struct BodyVelocity {
  double u = 0.0;  ///< surge [m/s] (or [m/s^2] as a derivative)
  double v = 0.0;  ///< sway, positive to starboard [m/s]
  double r = 0.0;  ///< yaw rate, positive to starboard [rad/s]
};

/// Actual (not commanded) actuator positions, the inputs of the hull model.
struct ActuatorState {
  double rudder_rad = 0.0;  ///< actual rudder angle [rad], written by actuator dynamics
  double nL_rpm = 0.0;      ///< actual left propeller speed [rpm], written by actuator dynamics
  double nR_rpm = 0.0;      ///< actual right propeller speed [rpm], written by actuator dynamics
};

}  // namespace asvsim

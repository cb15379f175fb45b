#pragma once
/// \file
/// The thesis's surge/yaw model (thesis 3.2.1, after Caccia et al.
/// [14] there), with the differential-thrust yaw term the thesis's text
/// describes but its equation lacks (docs/models.md):
///
///   (m + ma) du/dt = Xu u + Xuu u|u| + Xuuu u|u|^2 + Xuuuu u|u|^3
///                    + Knn (nL|nL| + nR|nR|) + Xu2d2 u^2 delta^2
///   Iz dr/dt       = Krr r + Kr |r| r + Kud u delta + Kdiff (nL|nL| - nR|nR|)
///
/// Sway is not modelled (v = 0). Units: u [m/s], r [rad/s], n [rpm], delta [rad].

#include "asvsim/vessel/types.hpp"

namespace asvsim {

struct BodyForce;  // loads.hpp

/// Coefficients of the surge/yaw model. The defaults are the `hydronet`
/// parameter set (docs/models.md): HydroNet's own coefficients are
/// unpublished, so this is an Otter-class 2 m catamaran, 85.5 kg with added mass,
/// giving about 1.0 m/s at 500 rpm and 1.5 m/s at 707 rpm.
struct SurgeYawParams {
  double mass_kg = 85.5;      ///< m + ma [kg]
  double Xu = -20.0;          ///< linear surge drag [N s/m]
  double Xuu = -40.0;         ///< quadratic surge drag [N s^2/m^2]
  double Xuuu = 0.0;          ///< cubic surge drag [N s^3/m^3]
  double Xuuuu = 0.0;         ///< quartic surge drag [N s^4/m^4]
  double Knn = 1.2e-4;        ///< thrust per propeller [N/rpm^2]
  double Xu2d2 = -10.0;       ///< rudder braking [N s^2/(m^2 rad^2)]
  double Iz = 42.65;          ///< yaw inertia with added inertia [kg m^2]
  double Krr = -42.65;        ///< linear yaw damping [N m s/rad]
  double Kr = -100.0;         ///< quadratic yaw damping [N m s^2/rad^2]
  double Kud = 41.5;          ///< rudder yaw moment [N m s/(m rad)]
  double Kdiff = 1.2e-4 * 0.395;  ///< differential-thrust yaw moment [N m/rpm^2]
};

/// d(nu_r)/dt of the model for the body velocity through the water and the actual actuators;
/// `tau_ext` (the environmental loads, loads.hpp), when given, adds its surge force
/// and yaw moment (its sway force has nothing to act on: v = 0).
BodyVelocity surgeYawAccelerations(const SurgeYawParams& p, const BodyVelocity& nu_r, const ActuatorState& act,
                                   const BodyForce* tau_ext = nullptr);

}  // namespace asvsim

#pragma once
/// \file
/// Fossen's 3-DOF (surge, sway, yaw) manoeuvring model:
///
///   M dnu_r/dt + C(nu_r) nu_r + D(nu_r) nu_r = tau
///
/// (T. I. Fossen, Handbook of Marine Craft Hydrodynamics and Motion Control,
/// 2nd ed., Wiley 2021, ch. 6-7 and 10). See fossen3dof.cpp for the terms.

#include "asvsim/vessel/types.hpp"

namespace asvsim {

/// Parameters of the 3-DOF model. Defaults: the `otter` parameter set (filled in
/// by the implementation, see fossen3dof.cpp for values and sources).
struct Fossen3DofParams {
  // rigid body
  double mass_kg = 0.0;          ///< total mass m [kg]
  double xg_m = 0.0;             ///< centre of gravity ahead of the body origin [m]
  double Iz_kgm2 = 0.0;          ///< yaw moment of inertia about the origin [kg m^2]
  // added mass (positive numbers: -X_udot, -Y_vdot, -N_rdot)
  double Xudot = 0.0;            ///< surge added mass [kg]
  double Yvdot = 0.0;            ///< sway added mass [kg]
  double Nrdot = 0.0;            ///< yaw added inertia [kg m^2]
  // linear damping (positive numbers: -Xu, -Yv, -Nr)
  double Xu = 0.0;               ///< [N s/m]
  double Yv = 0.0;               ///< [N s/m]
  double Nr = 0.0;               ///< [N m s]
  // cross-flow drag (strip theory over the hull length)
  double length_m = 0.0;         ///< hull length L [m]
  double draft_m = 0.0;          ///< draft T [m]
  double Cd_2d = 0.0;            ///< 2-D cross-flow drag coefficient [-]
  double rho_kgm3 = 1025.0;      ///< sea-water density [kg/m^3]
  // propellers: T = k_pos n|n| forward, k_neg n|n| in reverse, n in rad/s
  double k_pos = 0.0;            ///< forward thrust coefficient [N s^2]
  double k_neg = 0.0;            ///< reverse thrust coefficient [N s^2]
  double prop_y_m = 0.0;         ///< lateral offset of each propeller from the centre line [m]
  // rudders (optional: zero for the Otter, which steers by differential thrust)
  double Yd = 0.0;               ///< rudder side force per u^2 delta [N s^2/(m^2 rad)]
  double Nd = 0.0;               ///< rudder yaw moment per u^2 delta [N s^2/(m rad)]
};

/// The Maritime Robotics Otter USV as published in Fossen's MSS / PythonVehicleSimulator.
Fossen3DofParams otterParams();

/// d(nu_r)/dt of the model for the body velocity through the water and the actual actuators.
BodyVelocity fossen3dofAccelerations(const Fossen3DofParams& p, const BodyVelocity& nu_r, const ActuatorState& act);

}  // namespace asvsim

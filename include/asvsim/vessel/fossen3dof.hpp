#pragma once
/// \file
/// Fossen's 3-DOF (surge, sway, yaw) manoeuvring model in relative velocities
/// (T. I. Fossen, Handbook of Marine Craft Hydrodynamics and Motion Control,
/// 2nd ed., Wiley 2021, ch. 6, 7 and 10):
///
///   M dnu_r/dt + C(nu_r) nu_r + D(nu_r) nu_r = tau,     nu_r = [u, v, r] - nu_c
///
/// with, about the body origin CO (midships, on the centre line), the CG at
/// x = x_g ahead of CO and the added-mass derivatives given as positive numbers
/// (Xudot = -X_udot etc.):
///
///   M = M_RB + M_A = [ m + Xudot   0            0            ]
///                    [ 0           m + Yvdot    m x_g        ]
///                    [ 0           m x_g        Iz + Nrdot   ]
///
///   C_RB(nu) = [ 0      -m r   -m x_g r ]     (otter.py: H(r_g)^T [m S(w), 0; 0, -S(I_g w)] H(r_g),
///              [ m r     0      0       ]      the rigid-body Coriolis matrix at the CG moved
///              [ m x_g r 0      0       ]      to CO; the linear-velocity-independent form, ch. 3)
///
///   C_A(nu)  = [ 0            0           -Yvdot v ]   (gnc.py m2c(M_A, nu), ch. 6; the
///              [ 0            0            Xudot u ]    Munk moment (Yvdot - Xudot) u v
///              [ Yvdot v     -Xudot u      0       ]    is kept, as in the current otter.py)
///
///   D(nu_r) nu_r = diag(Xu, Yv, Nr) nu_r + [0, 0, Nrr |r| r] - tau_crossflow
///
///   tau_crossflow = -1/2 rho T Cd_2D sum_i [1, x_i] |v + x_i r| (v + x_i r) dx
///     (strip theory, Fossen 2021 ch. 6; 21 stations x_i = -L/2 + i L/20,
///      i = 0..20, each weighted dx = L/20, exactly as gnc.py's crossFlowDrag)
///
///   tau = [ T_L + T_R,
///           Yd u|u| delta,
///           prop_y (T_L - T_R) + Nd u|u| delta ]
///   T = k_pos n|n| for n > 0, k_neg n|n| for n < 0, n in rad/s.
///
/// The left propeller sits at y = -prop_y (port), so a stronger left propeller
/// gives N > 0 and turns the vessel to starboard (r > 0). With the C_RB form
/// above, which does not depend on the linear velocity, the model in nu_r holds
/// for a constant irrotational current without a separate dnu_c/dt term (Fossen
/// 2021, ch. 10, ocean currents), which is why dnu_r/dt can be integrated directly. Propeller lag and rudder rate are not in
/// this model: they are the actuator dynamics (stepActuators in vessel.hpp).
///
/// The default parameters are the Maritime Robotics Otter USV as published by
/// Fossen in PythonVehicleSimulator, src/python_vehicle_simulator/vehicles/otter.py
/// (github.com/cybergalactic/PythonVehicleSimulator, version with T_sway and the
/// payload at r_p = [0.05, 0, -0.35] m), reduced to surge, sway and yaw; the
/// cross-flow drag follows gnc.py's crossFlowDrag and Hoerner.

#include <numbers>

#include "asvsim/vessel/types.hpp"

namespace asvsim {

struct BodyForce;  // loads.hpp

namespace detail {
/// Square root usable in constant expressions (std::sqrt is not constexpr in C++20).
constexpr double constexprSqrt(double x) {
  if (!(x > 0.0)) return 0.0;
  double y = x > 1.0 ? x : 1.0;
  for (int i = 0; i < 100; ++i) {
    const double next = 0.5 * (y + x / y);
    if (next >= y) break;  // Newton from above decreases monotonically until it converges
    y = next;
  }
  return y;
}
}  // namespace detail

/// Hoerner's 2-D cross-flow drag coefficient of a hull section of beam B and draft T,
/// linearly interpolated in B/(2T) over Hoerner's digitised curve and held constant
/// outside it (S. F. Hoerner, Fluid-Dynamic Drag, 1965, as digitised in gnc.py Hoerner()).
constexpr double hoernerCrossFlowCd(double beam_m, double draft_m) {
  constexpr double kB2T[20] = {0.0109, 0.1766, 0.3530, 0.4519, 0.4728, 0.4929, 0.4933,
                               0.5585, 0.6464, 0.8336, 0.9880, 1.3081, 1.6392, 1.8600,
                               2.3129, 2.6000, 3.0088, 3.4508, 3.7379, 4.0031};
  constexpr double kCd[20] = {1.9661, 1.9657, 1.8976, 1.7872, 1.5837, 1.2786, 1.2108,
                              1.0836, 0.9986, 0.8796, 0.8284, 0.7599, 0.6914, 0.6571,
                              0.6307, 0.5962, 0.5868, 0.5859, 0.5599, 0.5593};
  const double x = beam_m / (2.0 * draft_m);
  if (x <= kB2T[0]) return kCd[0];
  for (int i = 1; i < 20; ++i) {
    if (x <= kB2T[i]) return kCd[i - 1] + (x - kB2T[i - 1]) * (kCd[i] - kCd[i - 1]) / (kB2T[i] - kB2T[i - 1]);
  }
  return kCd[19];
}

/// The Otter's published data (otter.py, PythonVehicleSimulator) and the 3-DOF
/// quantities derived from it the way otter.py derives its 6-DOF matrices.
namespace otter_data {
inline constexpr double kGravity_mps2 = 9.81;         ///< otter.py g [m/s^2]
inline constexpr double kRho_kgm3 = 1025.0;           ///< otter.py rho, used for the displacement [kg/m^3]
inline constexpr double kHullMass_kg = 55.0;          ///< otter.py m [kg]
inline constexpr double kPayloadMass_kg = 25.0;       ///< otter.py mp [kg]
inline constexpr double kHullCgX_m = 0.2;             ///< otter.py rg = [0.2, 0, -0.2] (hull only) [m]
inline constexpr double kPayloadX_m = 0.05;           ///< otter.py rp = [0.05, 0, -0.35] [m]
inline constexpr double kLength_m = 2.0;              ///< otter.py L [m]
inline constexpr double kR66_m = 0.25 * kLength_m;    ///< otter.py R66 = 0.25 L, yaw radius of gyration [m]
inline constexpr double kTSway_s = 1.0;               ///< otter.py T_sway [s]
inline constexpr double kTYaw_s = 1.0;                ///< otter.py T_yaw [s]
inline constexpr double kUMax_mps = 6.0 * 0.5144;     ///< otter.py Umax = 6 knots [m/s]
inline constexpr double kPontoonBeam_m = 0.25;        ///< otter.py B_pont [m]
inline constexpr double kPontoonY_m = 0.395;          ///< otter.py y_pont, also the propeller lever arm [m]
inline constexpr double kPontoonCb = 0.4;             ///< otter.py Cb_pont [-]
inline constexpr double kBollardFwd_kgf = 24.4;       ///< otter.py forward bollard pull, both propellers [kgf]
inline constexpr double kBollardRev_kgf = 13.6;       ///< otter.py reverse bollard pull, both propellers [kgf]
inline constexpr double kKPos_Ns2 = 0.02216 / 2.0;    ///< otter.py k_pos, one propeller [N s^2]
inline constexpr double kKNeg_Ns2 = 0.01289 / 2.0;    ///< otter.py k_neg, one propeller [N s^2]

/// m + mp = 80 kg.
inline constexpr double kMass_kg = kHullMass_kg + kPayloadMass_kg;
/// CG corrected for the payload, (m rg + mp rp) / (m + mp): 0.153125 m.
inline constexpr double kXg_m = (kHullMass_kg * kHullCgX_m + kPayloadMass_kg * kPayloadX_m) / kMass_kg;
/// otter.py Ig[2,2] = m R66^2 - m S(rg)^2 - mp S(rp)^2 in zz, with rg the corrected CG
/// and y = 0: m R66^2 + m x_g^2 + mp x_p^2 = 15.1021 kg m^2.
inline constexpr double kIgZ_kgm2 =
    kHullMass_kg * kR66_m * kR66_m + kHullMass_kg * kXg_m * kXg_m + kPayloadMass_kg * kPayloadX_m * kPayloadX_m;
/// Rigid-body yaw inertia about CO, (H^T M_RB,CG H)[5,5] = Ig_zz + (m + mp) x_g^2 = 16.9779 kg m^2.
inline constexpr double kIz_kgm2 = kIgZ_kgm2 + kMass_kg * kXg_m * kXg_m;
/// Displaced volume (m + mp) / rho [m^3].
inline constexpr double kDisplacement_m3 = kMass_kg / kRho_kgm3;
/// Draft nabla / (2 Cb B_pont L) = 0.1951 m.
inline constexpr double kDraft_m = kDisplacement_m3 / (2.0 * kPontoonCb * kPontoonBeam_m * kLength_m);
/// Largest forward shaft speed sqrt(0.5 * 24.4 g / k_pos) = 103.93 rad/s (otter.py n_max).
inline constexpr double kNMax_radps = detail::constexprSqrt(0.5 * kBollardFwd_kgf * kGravity_mps2 / kKPos_Ns2);
/// Largest reverse shaft speed -sqrt(0.5 * 13.6 g / k_neg) = -101.74 rad/s (otter.py n_min).
inline constexpr double kNMin_radps = -detail::constexprSqrt(0.5 * kBollardRev_kgf * kGravity_mps2 / kKNeg_Ns2);
}  // namespace otter_data

/// The Otter's propeller limits in rpm, from otter.py's n_max / n_min
/// (n_max = sqrt(0.5 * 24.4 kgf * g / k_pos) = 103.93 rad/s = 992.5 rpm,
/// n_min = -sqrt(0.5 * 13.6 kgf * g / k_neg) = -101.74 rad/s = -971.5 rpm).
/// For ActuatorParams::rpm_max / rpm_min when the `otter` preset is chosen.
inline constexpr double kOtterRpmMax = otter_data::kNMax_radps * 30.0 / std::numbers::pi;
inline constexpr double kOtterRpmMin = otter_data::kNMin_radps * 30.0 / std::numbers::pi;

/// Parameters of the 3-DOF model. `Fossen3DofParams{}` is the `otter` parameter
/// set (otter.py; see the file comment and otter_data for the derivation).
/// Added-mass and damping derivatives are stored as positive numbers.
struct Fossen3DofParams {
  // rigid body, about CO
  double mass_kg = otter_data::kMass_kg;   ///< total mass m [kg]; otter.py m + mp = 80
  double xg_m = otter_data::kXg_m;         ///< CG ahead of CO [m]; otter.py rg[0] after the payload correction, 0.153125
  double Iz_kgm2 = otter_data::kIz_kgm2;   ///< rigid-body yaw inertia about CO [kg m^2]; otter.py MRB[5,5], 16.978
  // added mass (-X_udot, -Y_vdot, -N_rdot)
  double Xudot = 0.1 * otter_data::kHullMass_kg;  ///< surge added mass [kg]; otter.py Xudot = -0.1 m, 5.5
  double Yvdot = 1.5 * otter_data::kHullMass_kg;  ///< sway added mass [kg]; otter.py Yvdot = -1.5 m, 82.5
  double Nrdot = 1.7 * otter_data::kIgZ_kgm2;     ///< yaw added inertia [kg m^2]; otter.py Nrdot = -1.7 Ig[2,2], 25.674
  // linear damping (-Xu, -Yv, -Nr) and quadratic yaw damping (-N_|r|r)
  double Xu = otter_data::kBollardFwd_kgf * otter_data::kGravity_mps2 /
              otter_data::kUMax_mps;  ///< [N s/m]; otter.py Xu = -24.4 g / Umax, 77.554
  double Yv = (otter_data::kMass_kg + 1.5 * otter_data::kHullMass_kg) /
              otter_data::kTSway_s;  ///< [N s/m]; otter.py Yv = -M[1,1] / T_sway, 162.5
  double Nr = (otter_data::kIz_kgm2 + 1.7 * otter_data::kIgZ_kgm2) /
              otter_data::kTYaw_s;  ///< [N m s]; otter.py Nr = -M[5,5] / T_yaw, 42.651
  double Nrr = 10.0 * (otter_data::kIz_kgm2 + 1.7 * otter_data::kIgZ_kgm2) /
               otter_data::kTYaw_s;  ///< [N m s^2]; otter.py adds -10 D[5,5] |r| r in yaw, 426.51
  // cross-flow drag (strip theory over the hull length)
  double length_m = otter_data::kLength_m;  ///< hull length L [m]; otter.py L
  double draft_m = otter_data::kDraft_m;    ///< draft T [m]; otter.py T = nabla / (2 Cb_pont B_pont L), 0.19512
  double Cd_2d = hoernerCrossFlowCd(otter_data::kPontoonBeam_m,
                                    otter_data::kDraft_m);  ///< 2-D cross-flow drag coefficient [-]; Hoerner(B_pont, T), 1.0042
  double rho_kgm3 = 1026.0;  ///< water density in the cross-flow drag [kg/m^3]; gnc.py crossFlowDrag uses 1026
  // propellers: T = k_pos n|n| forward, k_neg n|n| in reverse, n in rad/s
  double k_pos = otter_data::kKPos_Ns2;       ///< forward thrust coefficient, one propeller [N s^2]; otter.py 0.02216 / 2
  double k_neg = otter_data::kKNeg_Ns2;       ///< reverse thrust coefficient, one propeller [N s^2]; otter.py 0.01289 / 2
  double prop_y_m = otter_data::kPontoonY_m;  ///< lateral offset of each propeller from the centre line [m]; otter.py l2 = -l1
  // rudders (optional: zero for the Otter, which steers by differential thrust)
  double Yd = 0.0;  ///< rudder side force Y = Yd u|u| delta [N s^2/(m^2 rad)]
  double Nd = 0.0;  ///< rudder yaw moment N = Nd u|u| delta [N s^2/(m rad)]; > 0 makes delta > 0 turn to starboard
};

/// The Maritime Robotics Otter USV as published in Fossen's MSS / PythonVehicleSimulator.
Fossen3DofParams otterParams();

/// Thrust of one propeller [N] at `n_rpm`: k_pos n|n| forward, k_neg n|n| in reverse (n in rad/s).
double fossen3dofPropellerThrust(const Fossen3DofParams& p, double n_rpm);

/// d(nu_r)/dt of the model for the body velocity through the water and the actual actuators;
/// `tau_ext` (the environmental loads, loads.hpp), when given, is added to tau.
/// The model's matrices (M, C, D, the cross-flow drag, tau) are in fossen3dof_matrices.hpp.
BodyVelocity fossen3dofAccelerations(const Fossen3DofParams& p, const BodyVelocity& nu_r, const ActuatorState& act,
                                     const BodyForce* tau_ext = nullptr);

}  // namespace asvsim

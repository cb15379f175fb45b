#pragma once
/// \file
/// Environmental loads on the hull (docs/models.md "Hull loads"): the wind on
/// the hull's projected areas and the mean (second-order) wave-drift force.
/// The current needs no load of its own: the hull models work in the velocity
/// through the water nu_r = nu - nu_c (vessel.hpp), so the current acts through
/// their damping and cross-flow drag.
///
/// Frames: body x forward, y starboard, N > 0 turns the bow to starboard; the
/// world's vectors are NED (x north, y east) and the waves' directions are
/// where they travel toward, clockwise from north.
///
/// Wind (T. I. Fossen, Handbook of Marine Craft Hydrodynamics and Motion
/// Control, 2nd ed., Wiley 2021, section 10.1, the approximation for a craft
/// at rest or at low speed):
///
///   u_rw = u - u_w,  v_rw = v - v_w       (velocity over ground minus the wind, body axes)
///   V_rw = sqrt(u_rw^2 + v_rw^2),  gamma_rw = -atan2(v_rw, u_rw)   (0: head wind)
///   X = 1/2 rho_a V_rw^2 C_X A_Fw,   C_X = -c_x cos(gamma_rw)
///   Y = 1/2 rho_a V_rw^2 C_Y A_Lw,   C_Y =  c_y sin(gamma_rw)
///   N = 1/2 rho_a V_rw^2 C_N A_Lw L_oa,  C_N = c_n sin(2 gamma_rw)
///
/// with Fossen's ranges c_x 0.50-0.90, c_y 0.70-0.95, c_n 0.05-0.20.
///
/// Mean wave drift on a wall-sided hull (O. M. Faltinsen, Sea Loads on Ships
/// and Offshore Structures, Cambridge 1990, ch. 5, the wall-sided body; its
/// waterline here the rectangle L x B about CO): each component (a, omega, k,
/// direction chi relative to the bow) pushes every side that faces it with
///
///   F = 1/2 rho g a^2 R(k T)^2 l (n . e)^2       along the wave direction's projection on -n,
///
/// summed over the sides of length l and outward normal n with n . e < 0, e the
/// direction the component travels. For the rectangle:
///
///   X = 1/2 rho g B sum_i a_i^2 R_i^2 cos chi_i |cos chi_i|
///   Y = 1/2 rho g L sum_i a_i^2 R_i^2 sin chi_i |sin chi_i|,   N = 0
///
/// Faltinsen's formula is the short-wave limit (full reflection, R = 1). For
/// waves long against the draft T the hull reflects less: R is the reflection
/// coefficient of a fixed vertical barrier of draft T in deep water (F. Ursell,
/// Proc. Cambridge Phil. Soc. 43, 1947), R = pi I1(kT) / sqrt(pi^2 I1(kT)^2 + K1(kT)^2),
/// and the drift force of a reflecting body is 1/2 rho g a^2 R^2 per unit
/// length (Maruo 1960). In an irregular sea the mean force is the sum over the
/// components, so it grows as Hs^2.

#include <cstdint>

#include "asvsim/environment/environment.hpp"
#include "asvsim/vessel/types.hpp"

namespace asvsim {

/// A force and moment in body axes [N, N, N m].
struct BodyForce {
  double X_n = 0.0;   ///< surge force, forward positive [N]
  double Y_n = 0.0;   ///< sway force, starboard positive [N]
  double N_nm = 0.0;  ///< yaw moment, bow to starboard positive [N m]
};

inline BodyForce operator+(const BodyForce& a, const BodyForce& b) {
  return {a.X_n + b.X_n, a.Y_n + b.Y_n, a.N_nm + b.N_nm};
}

/// Wind load on the hull's projected areas (Fossen 2021, 10.1).
struct WindLoadParams {
  bool enabled = false;              ///< off: no wind load (the default, so old runs are unchanged)
  double air_density_kgm3 = 1.224;   ///< rho_a [kg/m^3] (Fossen's value, air at 15 deg C)
  double frontal_area_m2 = 0.0;      ///< A_Fw, area seen from ahead above the waterline [m^2]
  double lateral_area_m2 = 0.0;      ///< A_Lw, area seen from the side above the waterline [m^2]
  double length_m = 0.0;             ///< L_oa, length overall for the yaw moment [m]
  double cx = 0.5;                   ///< c_x [-], Fossen's range 0.50-0.90
  double cy = 0.7;                   ///< c_y [-], Fossen's range 0.70-0.95
  double cn = 0.08;                  ///< c_n [-], Fossen's range 0.05-0.20
};

/// Mean wave drift on the wall-sided waterline rectangle L x B of draft T.
struct WaveDriftParams {
  bool enabled = false;                ///< off: no drift force (the default)
  double water_density_kgm3 = 1025.0;  ///< rho [kg/m^3]
  double length_m = 0.0;               ///< L, the waterline's length [m]
  double beam_m = 0.0;                 ///< B, the waterline's overall beam [m]
  double draft_m = 0.0;                ///< T, the reflecting depth in R(kT) [m]
};

/// A vessel's environmental loads, switched on per vessel in the scenario.
struct HullLoadParams {
  WindLoadParams wind;
  WaveDriftParams wave_drift;
  bool any() const { return wind.enabled || wave_drift.enabled; }
};

/// Wind areas of the `otter` preset: the Otter's 2.0 m x 1.08 m hull with a
/// mean height of 0.3 m above the waterline (hull sides, deck and its box;
/// an estimate: Maritime Robotics publishes no wind areas).
WindLoadParams otterWindLoad();
/// Wind areas of the `hydronet` preset: the thesis's 1.991 m x 1.164 m
/// catamaran with a mean height of 0.4 m above the waterline (an estimate
/// from its dimensions, thesis 2.1).
WindLoadParams hydronetWindLoad();
/// The drift rectangle of a hull of length L, beam B and draft T.
WaveDriftParams waveDriftFor(double length_m, double beam_m, double draft_m);

/// The wind load for the vessel's velocity over ground `nu_ground` (body axes),
/// its heading and the true wind (the velocity the air moves with, NED).
BodyForce windLoad(const WindLoadParams& p, double psi_rad, const BodyVelocity& nu_ground, const VelocityNed& wind);

/// Ursell's (1947) reflection coefficient R of a fixed vertical barrier of
/// draft T in deep water for kT = x >= 0: 0 at 0, rising to 1 for short waves.
double barrierReflection(double kT);

/// The mean wave-drift force on the hull at heading psi in the sea `waves` (the
/// regular wave, or every component of the irregular field).
BodyForce waveDriftLoad(const WaveDriftParams& p, double psi_rad, const WaveState& waves);

}  // namespace asvsim

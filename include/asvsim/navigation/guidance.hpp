#pragma once
/// \file
/// Guidance laws of the reference navigation, as pure functions (unit-tested
/// in tests/navigation/guidance_test.cpp). docs/navigation.md derives them.
///
/// Line-of-sight path following (Fossen, Handbook of Marine Craft
/// Hydrodynamics and Motion Control, 2nd ed. 2021, section 12.4): for a
/// straight path from p1 to p2 with path angle gamma, the vessel's along-track
/// distance s and cross-track error e (positive to starboard of the path) are
///
///   s =  (x - x1) cos(gamma) + (y - y1) sin(gamma)
///   e = -(x - x1) sin(gamma) + (y - y1) cos(gamma)
///
/// and the desired course is chi_d = gamma - atan(e / Delta) with lookahead
/// distance Delta. Integral LOS (ILOS, Borhaug, Pavlov and Pettersen 2008;
/// Fossen 2021 eq. 12.108) adds an integral state y_int so that a heading
/// command cancels a constant current:
///
///   psi_d = gamma - atan((e + sigma y_int) / Delta),
///   dy_int/dt = Delta e / (Delta^2 + (e + sigma y_int)^2).

#include "asvsim/geo/georef.hpp"

namespace asvsim {

/// A vessel's position relative to a straight path.
struct PathErrors {
  double along_m = 0.0;   ///< along-track distance from p1 [m]
  double cross_m = 0.0;   ///< cross-track error, positive to starboard of the path [m]
  double length_m = 0.0;  ///< |p2 - p1| [m]
  double angle_rad = 0.0; ///< path angle gamma from north, clockwise [rad]
};

/// Along- and cross-track errors of point `p` against the path p1 -> p2.
PathErrors pathErrors(const PointNed& p1, const PointNed& p2, const PointNed& p);

/// LOS course: gamma - atan(e / lookahead) [rad], wrapped to [0, 2pi).
double losCourse(double path_angle_rad, double cross_track_m, double lookahead_m);

/// Velocity of the water over ground (the current) as seen from the state
/// estimate: ground velocity minus the body velocity through the water turned
/// into the world frame (what GPS minus a speed log gives).
struct CurrentEstimate {
  double vn_mps = 0.0;  ///< north [m/s]
  double ve_mps = 0.0;  ///< east [m/s]
};
CurrentEstimate estimateCurrent(double vn_mps, double ve_mps, double psi_rad, double u_mps, double v_mps);

/// Heading and water speed that make the ground track point along `course_rad`
/// in the current `c` (the crab angle of the thesis chapter 4.4).
struct CrabSolution {
  double heading_rad = 0.0;      ///< heading to steer [rad], in [0, 2pi)
  double water_speed_mps = 0.0;  ///< surge speed through the water it takes [m/s]
  bool feasible = true;          ///< false: the current's cross component exceeds the water speed
};

/// Speed given through the water: solves U sin(psi - chi) = -c_perp, with
/// c_perp = -c_n sin(chi) + c_e cos(chi), so psi = chi - asin(c_perp / U).
/// When |c_perp| > U the course cannot be held; the heading then points
/// straight across the current (asin clamped) and `feasible` is false.
CrabSolution crabForWaterSpeed(double course_rad, double water_speed_mps, const CurrentEstimate& c);

/// Speed given over ground: the water velocity is w = S (cos chi, sin chi) - c,
/// psi = atan2(w_e, w_n), U = |w|. When the current along the course exceeds
/// S (w would point astern) the bow is kept forward and `feasible` is false.
CrabSolution crabForGroundSpeed(double course_rad, double ground_speed_mps, const CurrentEstimate& c);

}  // namespace asvsim

#pragma once
/// \file
/// Physical constants and unit conversions. asvsim is SI inside (m, s, rad,
/// kg, N); degrees, knots and rpm appear only at the edges (scenario files,
/// GUI, wire protocols) and are converted once, here.

#include <cmath>
#include <numbers>

namespace asvsim {

inline constexpr double kPi = std::numbers::pi;
inline constexpr double kTwoPi = 2.0 * std::numbers::pi;

/// Standard gravity [m/s^2] (the thesis chapter 4.6 uses 9.80665).
inline constexpr double kGravity = 9.80665;

/// One knot in metres per second (1852 m per hour).
inline constexpr double kKnotToMps = 1852.0 / 3600.0;

inline constexpr double degToRad(double deg) { return deg * (kPi / 180.0); }
inline constexpr double radToDeg(double rad) { return rad * (180.0 / kPi); }
inline constexpr double knotsToMps(double kn) { return kn * kKnotToMps; }
inline constexpr double mpsToKnots(double mps) { return mps / kKnotToMps; }

/// Wraps an angle to [0, 2*pi).
inline double wrapTwoPi(double a) {
  double w = std::fmod(a, kTwoPi);
  if (w < 0.0) w += kTwoPi;
  // fmod of a value just below 0 can round up to exactly 2*pi
  return w >= kTwoPi ? 0.0 : w;
}

/// Wraps an angle to [-pi, pi).
inline double wrapPi(double a) { return wrapTwoPi(a + kPi) - kPi; }

/// Wraps an angle in degrees to [0, 360).
inline double wrap360(double deg) {
  double w = std::fmod(deg, 360.0);
  if (w < 0.0) w += 360.0;
  return w >= 360.0 ? 0.0 : w;
}

/// Course in [0, 2*pi) of a NED velocity (north, east); 0 when the vector is zero.
inline double courseOf(double v_north, double v_east) {
  if (v_north == 0.0 && v_east == 0.0) return 0.0;
  return wrapTwoPi(std::atan2(v_east, v_north));
}

}  // namespace asvsim

#include "asvsim/vessel/loads.hpp"

#include <array>
#include <cmath>
#include <numbers>

#include "asvsim/environment/wave_field.hpp"

namespace asvsim {

namespace {

constexpr double kGravity_mps2 = 9.80665;

// R^2(kT) tabulated once: the Bessel functions cost far more than a step of the
// hull, and the sea's components are summed every physics step. Past kT = 8,
// 1 - R^2 < 1e-13.
constexpr double kTableMaxKT = 8.0;
constexpr int kTableSteps = 8192;

double reflectionSquaredTabulated(double kT) {
  static const std::array<double, kTableSteps + 1> table = [] {
    std::array<double, kTableSteps + 1> t{};
    for (int i = 0; i <= kTableSteps; ++i) {
      const double r = barrierReflection(kTableMaxKT * i / kTableSteps);
      t[i] = r * r;
    }
    return t;
  }();
  if (!(kT > 0.0)) return 0.0;
  if (kT >= kTableMaxKT) return 1.0;
  const double pos = kT * (kTableSteps / kTableMaxKT);
  const int i = static_cast<int>(pos);
  const double f = pos - i;
  return table[i] + f * (table[i + 1] - table[i]);
}

// one component's push on the rectangle; c, s: the direction it travels, body axes
void addDrift(const WaveDriftParams& p, double a_m, double k_radpm, double c, double s, BodyForce& f) {
  const double q = 0.5 * p.water_density_kgm3 * kGravity_mps2 * a_m * a_m * reflectionSquaredTabulated(k_radpm * p.draft_m);
  f.X_n += q * p.beam_m * c * std::abs(c);
  f.Y_n += q * p.length_m * s * std::abs(s);
}

}  // namespace

WindLoadParams otterWindLoad() {
  WindLoadParams w;
  constexpr double kHeight_m = 0.3;
  w.frontal_area_m2 = 1.08 * kHeight_m;
  w.lateral_area_m2 = 2.0 * kHeight_m;
  w.length_m = 2.0;
  return w;
}

WindLoadParams hydronetWindLoad() {
  WindLoadParams w;
  constexpr double kHeight_m = 0.4;
  w.frontal_area_m2 = 1.164 * kHeight_m;
  w.lateral_area_m2 = 1.991 * kHeight_m;
  w.length_m = 1.991;
  return w;
}

WaveDriftParams waveDriftFor(double length_m, double beam_m, double draft_m) {
  WaveDriftParams d;
  d.length_m = length_m;
  d.beam_m = beam_m;
  d.draft_m = draft_m;
  return d;
}

BodyForce windLoad(const WindLoadParams& p, double psi_rad, const BodyVelocity& nu_ground, const VelocityNed& wind) {
  const double c = std::cos(psi_rad), s = std::sin(psi_rad);
  // the wind in body axes, then the hull's velocity relative to the air
  const double u_w = c * wind.vn_mps + s * wind.ve_mps;
  const double v_w = -s * wind.vn_mps + c * wind.ve_mps;
  const double u_rw = nu_ground.u - u_w;
  const double v_rw = nu_ground.v - v_w;
  const double V_rw = std::hypot(u_rw, v_rw);
  // V^2 cos(gamma) = V u_rw, V^2 sin(gamma) = -V v_rw, V^2 sin(2 gamma) = -2 u_rw v_rw: no angle needed
  const double q = 0.5 * p.air_density_kgm3;
  return {-q * p.cx * p.frontal_area_m2 * V_rw * u_rw,
          -q * p.cy * p.lateral_area_m2 * V_rw * v_rw,
          -2.0 * q * p.cn * p.lateral_area_m2 * p.length_m * u_rw * v_rw};
}

double barrierReflection(double kT) {
  if (!(kT > 0.0)) return 0.0;
  if (kT > 200.0) return 1.0;  // I1 overflows far beyond where R differs from 1
  const double i1 = std::cyl_bessel_i(1.0, kT);
  const double k1 = std::cyl_bessel_k(1.0, kT);
  const double pi_i1 = std::numbers::pi * i1;
  return pi_i1 / std::sqrt(pi_i1 * pi_i1 + k1 * k1);
}

BodyForce waveDriftLoad(const WaveDriftParams& p, double psi_rad, const WaveState& waves) {
  BodyForce f;
  const double cp = std::cos(psi_rad), sp = std::sin(psi_rad);
  if (waves.field) {
    for (const WaveComponent& w : waves.field->components()) {
      // (cos chi, sin chi) of chi = toward - psi, from the wave-number vector
      const double inv_k = 1.0 / w.k_radpm;
      const double ex = w.kx * inv_k, ey = w.ky * inv_k;
      addDrift(p, w.amplitude_m, w.k_radpm, cp * ex + sp * ey, -sp * ex + cp * ey, f);
    }
    return f;
  }
  if (!(waves.period_s > 0.0) || !(waves.length_m > 0.0)) return f;
  const double chi = waves.toward_rad - psi_rad;
  addDrift(p, waves.amplitude_m, 2.0 * std::numbers::pi / waves.length_m, std::cos(chi), std::sin(chi), f);
  return f;
}

}  // namespace asvsim

// The hull loads against their closed forms (docs/models.md "Hull loads"):
// Fossen's wind coefficients at the cardinal angles and against the angle form,
// Ursell's reflection coefficient's limits, the wall-sided drift force of a
// regular wave, and the irregular sea's drift force growing as Hs^2 and
// matching the spectral integral.

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "asvsim/environment/wave_field.hpp"
#include "asvsim/vessel/loads.hpp"

namespace asvsim {
namespace {

constexpr double kPi = std::numbers::pi;
constexpr double kG = 9.80665;

WindLoadParams someWind() {
  WindLoadParams w = otterWindLoad();
  w.enabled = true;
  w.cx = 0.6;
  w.cy = 0.8;
  w.cn = 0.1;
  return w;
}

// the wind blowing from `from_deg` (NED) at V: the velocity the air moves with
VelocityNed windFrom(double from_deg, double V) {
  const double toward = (from_deg + 180.0) * kPi / 180.0;
  return {V * std::cos(toward), V * std::sin(toward)};
}

TEST(WindLoad, HeadWindPushesAsternOnTheFrontalArea) {
  const WindLoadParams w = someWind();
  const BodyForce f = windLoad(w, 0.0, {}, windFrom(0.0, 10.0));
  EXPECT_NEAR(f.X_n, -0.5 * w.air_density_kgm3 * w.cx * w.frontal_area_m2 * 100.0, 1e-12);
  EXPECT_NEAR(f.Y_n, 0.0, 1e-12);
  EXPECT_NEAR(f.N_nm, 0.0, 1e-12);
}

TEST(WindLoad, BeamWindPushesToLeewardOnTheLateralArea) {
  const WindLoadParams w = someWind();
  // heading north, the wind from the east (starboard): pushed to port
  const BodyForce f = windLoad(w, 0.0, {}, windFrom(90.0, 10.0));
  EXPECT_NEAR(f.X_n, 0.0, 1e-9);
  EXPECT_NEAR(f.Y_n, -0.5 * w.air_density_kgm3 * w.cy * w.lateral_area_m2 * 100.0, 1e-12);
  EXPECT_NEAR(f.N_nm, 0.0, 1e-9);
}

TEST(WindLoad, BowQuarteringWindTurnsTheBowAway) {
  const WindLoadParams w = someWind();
  // the wind 45 deg on the starboard bow: gamma = -45 deg, C_N = c_n sin(-90 deg) = -c_n, bow to port
  const BodyForce f = windLoad(w, 0.0, {}, windFrom(45.0, 10.0));
  EXPECT_NEAR(f.N_nm, -0.5 * w.air_density_kgm3 * w.cn * w.lateral_area_m2 * w.length_m * 100.0, 1e-12);
}

TEST(WindLoad, MatchesFossensAngleFormAtEveryHeading) {
  const WindLoadParams w = someWind();
  const BodyVelocity nu{0.7, -0.2, 0.05};
  const VelocityNed wind{-3.0, 5.5};
  for (double psi_deg = 0.0; psi_deg < 360.0; psi_deg += 7.5) {
    const double psi = psi_deg * kPi / 180.0;
    const double u_w = std::cos(psi) * wind.vn_mps + std::sin(psi) * wind.ve_mps;
    const double v_w = -std::sin(psi) * wind.vn_mps + std::cos(psi) * wind.ve_mps;
    const double u_rw = nu.u - u_w, v_rw = nu.v - v_w;
    const double V2 = u_rw * u_rw + v_rw * v_rw;
    const double gamma = -std::atan2(v_rw, u_rw);
    const double q = 0.5 * w.air_density_kgm3 * V2;
    const BodyForce f = windLoad(w, psi, nu, wind);
    EXPECT_NEAR(f.X_n, q * -w.cx * std::cos(gamma) * w.frontal_area_m2, 1e-10) << psi_deg;
    EXPECT_NEAR(f.Y_n, q * w.cy * std::sin(gamma) * w.lateral_area_m2, 1e-10) << psi_deg;
    EXPECT_NEAR(f.N_nm, q * w.cn * std::sin(2.0 * gamma) * w.lateral_area_m2 * w.length_m, 1e-10) << psi_deg;
  }
}

TEST(WindLoad, DependsOnlyOnTheVelocityRelativeToTheAir) {
  // a hull running at 3 m/s through still air feels the head wind of 3 m/s
  const WindLoadParams w = someWind();
  const BodyForce moving = windLoad(w, 0.4, {3.0, 0.0, 0.0}, {});
  const BodyForce still = windLoad(w, 0.4, {}, {3.0 * std::cos(0.4 + kPi), 3.0 * std::sin(0.4 + kPi)});
  EXPECT_NEAR(moving.X_n, still.X_n, 1e-12);
  EXPECT_NEAR(moving.Y_n, still.Y_n, 1e-12);
  EXPECT_NEAR(moving.N_nm, still.N_nm, 1e-12);
}

TEST(WaveDrift, UrsellsReflectionGoesFromZeroToFullReflection) {
  EXPECT_EQ(barrierReflection(0.0), 0.0);
  // small kT: I1 ~ x/2, K1 ~ 1/x, so R ~ pi x^2 / 2
  EXPECT_NEAR(barrierReflection(1e-3) / (kPi * 1e-6 / 2.0), 1.0, 1e-4);
  EXPECT_NEAR(barrierReflection(10.0), 1.0, 1e-12);
  double prev = 0.0;
  for (double x = 0.01; x < 6.0; x += 0.01) {
    const double r = barrierReflection(x);
    EXPECT_GT(r, prev) << x;
    EXPECT_LE(r, 1.0);
    prev = r;
  }
}

WaveDriftParams deepHull() {
  // a draft far beyond the waves' reach: R = 1, Faltinsen's short-wave limit
  WaveDriftParams d = waveDriftFor(2.0, 1.08, 50.0);
  d.enabled = true;
  return d;
}

WaveState regularWave(double amplitude_m, double length_m, double toward_deg) {
  WaveState w;
  w.amplitude_m = amplitude_m;
  w.length_m = length_m;
  w.period_s = 5.0;
  w.toward_rad = toward_deg * kPi / 180.0;
  return w;
}

TEST(WaveDrift, ARegularWaveFullyReflectedPushesHalfRhoGASquaredPerMetre) {
  const WaveDriftParams d = deepHull();
  const double A = 0.4;
  const double q = 0.5 * d.water_density_kgm3 * kG * A * A;
  // head sea: waves travel aft along the hull, the bow face reflects them
  BodyForce f = waveDriftLoad(d, 0.0, regularWave(A, 20.0, 180.0));
  EXPECT_NEAR(f.X_n, -q * d.beam_m, 1e-9);
  EXPECT_NEAR(f.Y_n, 0.0, 1e-9);
  // beam sea from port (travelling toward starboard): the port side, pushed to starboard
  f = waveDriftLoad(d, 0.0, regularWave(A, 20.0, 90.0));
  EXPECT_NEAR(f.X_n, 0.0, 1e-9);
  EXPECT_NEAR(f.Y_n, q * d.length_m, 1e-9);
  // the same sea seen from a hull heading east is a following sea
  f = waveDriftLoad(d, kPi / 2.0, regularWave(A, 20.0, 90.0));
  EXPECT_NEAR(f.X_n, q * d.beam_m, 1e-9);
  EXPECT_NEAR(f.Y_n, 0.0, 1e-9);
  // oblique, 30 deg off the stern: each face takes cos^2 / sin^2 of the incidence
  f = waveDriftLoad(d, 0.0, regularWave(A, 20.0, 30.0));
  EXPECT_NEAR(f.X_n, q * d.beam_m * 0.75, 1e-9);
  EXPECT_NEAR(f.Y_n, q * d.length_m * 0.25, 1e-9);
  EXPECT_EQ(f.N_nm, 0.0);
}

TEST(WaveDrift, LongWavesPastAShallowDraftPushLess) {
  WaveDriftParams d = deepHull();
  d.draft_m = 0.2;
  for (double length : {2.0, 5.0, 20.0, 80.0}) {
    const double kT = 2.0 * kPi / length * d.draft_m;
    const double R = barrierReflection(kT);
    const BodyForce f = waveDriftLoad(d, 0.0, regularWave(0.5, length, 180.0));
    // the tabulated R^2 against Ursell's closed form
    EXPECT_NEAR(f.X_n / (-0.5 * d.water_density_kgm3 * kG * 0.25 * d.beam_m), R * R, 2e-6) << length;
  }
}

IrregularSeaParams headSea(double hs_m) {
  IrregularSeaParams p;
  p.wind_sea.hs_m = hs_m;
  p.wind_sea.tp_s = 3.0;
  p.wind_sea.gamma = 3.3;
  p.wind_sea.toward_rad = kPi;  // toward south: a head sea for a hull heading north
  p.wind_sea.spreading = SpreadingType::kNone;
  p.components = 64;
  p.depth_m = 200.0;
  return p;
}

WaveState seaOf(const IrregularSeaParams& p) {
  WaveState w;
  w.field = std::make_shared<const WaveField>(makeWaveField(p, 7));
  return w;
}

TEST(WaveDrift, TheIrregularSeasDriftForceGrowsAsHsSquared) {
  WaveDriftParams d = deepHull();
  d.draft_m = 0.2;
  const BodyForce f1 = waveDriftLoad(d, 0.3, seaOf(headSea(0.5)));
  const BodyForce f2 = waveDriftLoad(d, 0.3, seaOf(headSea(1.0)));
  const BodyForce f4 = waveDriftLoad(d, 0.3, seaOf(headSea(2.0)));
  ASSERT_LT(f1.X_n, 0.0);
  EXPECT_NEAR(f2.X_n / f1.X_n, 4.0, 1e-9);
  EXPECT_NEAR(f4.X_n / f1.X_n, 16.0, 1e-9);
  EXPECT_NEAR(f2.Y_n / f1.Y_n, 4.0, 1e-9);
}

TEST(WaveDrift, FullReflectionOfAnIrregularSeaIsRhoGBHsSquaredOver16) {
  // sum a_i^2 = 2 m0 = Hs^2 / 8, each fully reflected by the bow face
  const WaveDriftParams d = deepHull();
  const double hs = 1.2;
  const BodyForce f = waveDriftLoad(d, 0.0, seaOf(headSea(hs)));
  EXPECT_NEAR(f.X_n, -d.water_density_kgm3 * kG * d.beam_m * hs * hs / 16.0, 1e-9);
  EXPECT_NEAR(f.Y_n, 0.0, 1e-9);
}

TEST(WaveDrift, TheComponentsSumTheSpectralIntegral) {
  // mean drift = rho g B int S(omega) R(k T)^2 d omega over the drawn band
  WaveDriftParams d = deepHull();
  d.draft_m = 0.4;
  IrregularSeaParams p = headSea(1.0);
  p.wind_sea.tp_s = 1.5;  // kT near 0.7 at the peak: R^2 varies across the band, neither 0 nor 1
  const BodyForce f = waveDriftLoad(d, 0.0, seaOf(p));
  double lo = 0.0, hi = 0.0;
  spectrumBand(p.wind_sea, lo, hi);
  const int n = 20000;
  double integral = 0.0, m0 = 0.0;
  for (int i = 0; i < n; ++i) {
    const double w = lo + (hi - lo) * (i + 0.5) / n;
    const double R = barrierReflection(waveNumber(w, p.depth_m) * d.draft_m);
    integral += waveSpectrum(p.wind_sea, w) * R * R;
    m0 += waveSpectrum(p.wind_sea, w);
  }
  // the drawn sea's m0 is Hs^2 / 16 over the band: the integral scaled to it
  const double expected = -d.water_density_kgm3 * kG * d.beam_m * integral / m0 * (1.0 / 16.0);
  EXPECT_NEAR(f.X_n / expected, 1.0, 0.03);
}

}  // namespace
}  // namespace asvsim

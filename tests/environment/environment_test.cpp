// Environment physics: wave numbers from the wind, Hunt's dispersion
// approximation, field interpolation and the bounded Gauss-Markov processes.

#include <gtest/gtest.h>

#include <cmath>

#include "asvsim/core/units.hpp"
#include "asvsim/environment/environment.hpp"

namespace asvsim {
namespace {

// exact finite-depth dispersion relation omega^2 = g k tanh(k d), solved by Newton
double exactWaveLength(double period_s, double depth_m) {
  const double omega = kTwoPi / period_s;
  double k = omega * omega / kGravity;  // deep-water start
  for (int i = 0; i < 100; ++i) {
    const double f = kGravity * k * std::tanh(k * depth_m) - omega * omega;
    const double c = std::cosh(k * depth_m);
    const double df = kGravity * std::tanh(k * depth_m) + kGravity * k * depth_m / (c * c);
    k -= f / df;
  }
  return kTwoPi / k;
}

TEST(Waves, EighteenKnotWindGivesTheSeedsWave) {
  // thesis chapter 4.6: wind 18 kn -> A = 0.92 m, T = 6.74 s, lambda = 67.64 m (depth 20 m)
  const WaveState w = wavesFromWind(knotsToMps(18.0), 0.0, 20.0);
  EXPECT_NEAR(w.amplitude_m, 0.92, 0.005);
  EXPECT_NEAR(w.period_s, 6.74, 0.005);
  EXPECT_NEAR(w.length_m, 67.64, 0.02);
  // the formulas themselves
  const double V = 18.0 * 1852.0 / 3600.0;
  EXPECT_DOUBLE_EQ(w.amplitude_m, 0.5 * 0.21 * V * V / 9.80665);
  EXPECT_DOUBLE_EQ(w.period_s, kTwoPi * V / (0.88 * 9.80665));
}

TEST(Waves, HuntMatchesTheExactDispersionRelationWithinATenthOfAPercent) {
  for (double depth : {1.0, 5.0, 20.0, 100.0, 1000.0}) {
    for (double period : {1.0, 3.0, 6.74, 10.0, 20.0}) {
      const double exact = exactWaveLength(period, depth);
      EXPECT_NEAR(huntWaveLength(period, depth) / exact, 1.0, 1e-3) << "T=" << period << " d=" << depth;
    }
  }
}

TEST(Waves, DeepWaterLimit) {
  // d >> lambda: lambda = g T^2 / (2 pi)
  const double T = 5.0;
  EXPECT_NEAR(huntWaveLength(T, 5000.0), kGravity * T * T / kTwoPi, 1e-3 * kGravity * T * T / kTwoPi);
}

TEST(Waves, CalmWindGivesNoWaves) {
  const WaveState w = wavesFromWind(0.0, 0.0, 20.0);
  EXPECT_EQ(w.period_s, 0.0);
  EXPECT_EQ(waveElevation(w, 10.0, 3.0), 0.0);
}

TEST(Waves, SlopeIsTheGradientOfTheElevation) {
  WaveState w;
  w.amplitude_m = 0.8;
  w.period_s = 6.0;
  w.length_m = 50.0;
  w.toward_rad = degToRad(30.0);
  w.phase_rad = 1.1;
  const double h = 1e-4;
  for (double x : {-20.0, 0.0, 13.0}) {
    for (double y : {-7.0, 4.0}) {
      double gx = 0, gy = 0;
      waveSlope(w, x, y, gx, gy);
      EXPECT_NEAR(gx, (waveElevation(w, x + h, y) - waveElevation(w, x - h, y)) / (2 * h), 1e-7);
      EXPECT_NEAR(gy, (waveElevation(w, x, y + h) - waveElevation(w, x, y - h)) / (2 * h), 1e-7);
    }
  }
  // crests travel toward `toward`: the elevation pattern moves with the phase
  EXPECT_NEAR(waveElevation(w, 0.0, 0.0), 0.8 * std::cos(1.1), 1e-12);
}

TEST(Waves, ManualWavesStayAsSetAndThePhaseAdvancesAtOmega) {
  EnvironmentParams p;
  p.current.manual = true;
  p.wind.manual = true;
  p.waves.mode = WaveParams::Mode::kManual;
  p.waves.amplitude_m = 0.5;
  p.waves.period_s = 4.0;
  p.waves.length_m = 25.0;
  p.waves.toward_rad = 1.0;
  EnvironmentState s = makeEnvironmentState(p);
  const double dt = 0.01;
  for (int i = 1; i <= 100; ++i) stepEnvironment(p, s, i * dt, dt, 0.0, 0.0);
  EXPECT_EQ(s.waves.amplitude_m, 0.5);
  EXPECT_EQ(s.waves.length_m, 25.0);
  EXPECT_NEAR(s.waves.phase_rad, kTwoPi / 4.0 * 1.0, 1e-9);
}

VectorFieldParams grid2x2() {
  VectorFieldParams f;
  f.rows = 2;
  f.cols = 2;
  f.spacing_m = 100.0;
  return f;
}

std::vector<Arrow> arrows2x2(double toward_deg[4], double speed = 1.0) {
  std::vector<Arrow> a(4);
  for (int i = 0; i < 4; ++i) {
    a[i].x_m = (i / 2) * 100.0;
    a[i].y_m = (i % 2) * 100.0;
    a[i].speed_mps = speed;
    a[i].toward_rad = degToRad(toward_deg[i]);
  }
  return a;
}

TEST(Field, InterpolatesVectorsAcrossTheNorthWrap) {
  // two arrows at 359 deg, two at 1 deg: the average must be north (0 deg), not 180 deg
  double dirs[4] = {359.0, 1.0, 1.0, 359.0};
  const VelocityNed v = sampleField(grid2x2(), arrows2x2(dirs), 50.0, 50.0);
  EXPECT_NEAR(radToDeg(courseOf(v.vn_mps, v.ve_mps)), 0.0, 1e-9);
  EXPECT_NEAR(v.vn_mps, std::cos(degToRad(1.0)), 1e-12);
  EXPECT_NEAR(v.ve_mps, 0.0, 1e-12);
}

TEST(Field, InverseDistanceWeights) {
  double dirs[4] = {0.0, 90.0, 180.0, 270.0};
  const auto a = arrows2x2(dirs, 2.0);
  // on an arrow: exactly that arrow
  VelocityNed v = sampleField(grid2x2(), a, 0.0, 100.0);
  EXPECT_NEAR(v.vn_mps, 0.0, 1e-12);
  EXPECT_NEAR(v.ve_mps, 2.0, 1e-12);
  // at (25, 0): distances 25, 103.08, 75, 125 -> thesis eq. 3.19 weights 1/d
  v = sampleField(grid2x2(), a, 25.0, 0.0);
  const double d[4] = {25.0, std::hypot(25.0, 100.0), 75.0, std::hypot(75.0, 100.0)};
  const double vn[4] = {2.0, 0.0, -2.0, 0.0}, ve[4] = {0.0, 2.0, 0.0, -2.0};
  double sw = 0, en = 0, ee = 0;
  for (int i = 0; i < 4; ++i) {
    sw += 1 / d[i];
    en += vn[i] / d[i];
    ee += ve[i] / d[i];
  }
  EXPECT_NEAR(v.vn_mps, en / sw, 1e-12);
  EXPECT_NEAR(v.ve_mps, ee / sw, 1e-12);
}

TEST(Field, ManualIsUniform) {
  VectorFieldParams f;
  f.manual = true;
  f.manual_speed_mps = knotsToMps(2.0);
  f.manual_toward_rad = degToRad(90.0);
  for (double x : {-1000.0, 0.0, 5000.0}) {
    const VelocityNed v = sampleField(f, {}, x, -x);
    EXPECT_NEAR(v.vn_mps, 0.0, 1e-12);
    EXPECT_NEAR(v.ve_mps, 1852.0 / 1800.0, 1e-12);
  }
}

TEST(GaussMarkov, StaysInsideItsBounds) {
  GaussMarkovParams p;
  p.min = 0.0;
  p.max = knotsToMps(4.0);
  p.sigma = 0.3;  // a large noise, so the limiter works hard
  Rng rng(7);
  double v = 0.5 * (p.min + p.max);
  double lo = v, hi = v;
  for (int i = 0; i < 200000; ++i) {
    v = stepGaussMarkov(p, v, 1.0, rng);
    ASSERT_GE(v, p.min);
    ASSERT_LE(v, p.max);
    lo = std::min(lo, v);
    hi = std::max(hi, v);
  }
  // and it explores the band rather than sticking
  EXPECT_LT(lo, p.min + 0.1 * (p.max - p.min));
  EXPECT_GT(hi, p.max - 0.1 * (p.max - p.min));
}

TEST(GaussMarkov, CircularWraps) {
  GaussMarkovParams p;
  p.max = kTwoPi;
  p.circular = true;
  p.sigma = 1.0;
  Rng rng(3);
  double v = 0.1;
  for (int i = 0; i < 10000; ++i) {
    v = stepGaussMarkov(p, v, 1.0, rng);
    ASSERT_GE(v, 0.0);
    ASSERT_LT(v, kTwoPi);
  }
}

TEST(GaussMarkov, RandomWalkVarianceGrowsLinearly) {
  // mu = 0, wide bounds: Var[V(t)] = sigma^2 t
  GaussMarkovParams p;
  p.min = -1e9;
  p.max = 1e9;
  p.sigma = 0.2;
  const int paths = 4000, steps = 100;
  double sum2 = 0;
  for (int k = 0; k < paths; ++k) {
    Rng rng(mixSeed(11, static_cast<std::uint64_t>(k)));
    double v = 0;
    for (int i = 0; i < steps; ++i) v = stepGaussMarkov(p, v, 0.5, rng);
    sum2 += v * v;
  }
  const double var = sum2 / paths;
  EXPECT_NEAR(var, 0.04 * 50.0, 0.1 * 0.04 * 50.0);  // within 10 % (4000 paths)
}

EnvironmentParams autoFields(std::uint64_t seed) {
  EnvironmentParams p;
  p.seed = seed;
  p.current.speed = {0.0, knotsToMps(4.0), 0.0, 0.01, false};
  p.current.direction = {0.0, kTwoPi, 0.0, 0.01, true};
  p.wind.rows = 6;
  p.wind.cols = 9;
  p.wind.speed = {0.0, knotsToMps(30.0), 0.0, 0.05, false};
  p.wind.direction = {0.0, kTwoPi, 0.0, 0.01, true};
  return p;
}

TEST(Fields, SameSeedSameFieldsDifferentSeedDifferentFields) {
  auto run = [](std::uint64_t seed) {
    const EnvironmentParams p = autoFields(seed);
    EnvironmentState s = makeEnvironmentState(p);
    for (int i = 1; i <= 600; ++i) stepEnvironment(p, s, i * 0.1, 0.1, 0.0, 0.0);
    return s;
  };
  const EnvironmentState a = run(42), b = run(42), c = run(43);
  ASSERT_EQ(a.current_arrows.size(), 40u);
  ASSERT_EQ(a.wind_arrows.size(), 54u);
  for (std::size_t i = 0; i < a.current_arrows.size(); ++i) {
    EXPECT_EQ(a.current_arrows[i].speed_mps, b.current_arrows[i].speed_mps);
    EXPECT_EQ(a.current_arrows[i].toward_rad, b.current_arrows[i].toward_rad);
  }
  int differ = 0;
  for (std::size_t i = 0; i < a.current_arrows.size(); ++i) differ += a.current_arrows[i].speed_mps != c.current_arrows[i].speed_mps;
  EXPECT_GT(differ, 30);
  // the waves follow the automatic wind at the point
  const EnvironmentParams p = autoFields(42);
  const VelocityNed w = sampleField(p.wind, a.wind_arrows, 0.0, 0.0);
  EXPECT_NEAR(a.waves.amplitude_m, wavesFromWind(std::hypot(w.vn_mps, w.ve_mps), 0, 20).amplitude_m, 1e-12);
}

}  // namespace
}  // namespace asvsim

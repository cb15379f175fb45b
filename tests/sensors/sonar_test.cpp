#include "asvsim/sensors/sonar.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <memory>

#include "asvsim/core/random.hpp"

#include "../world/test_maps.hpp"

using namespace asvsim;
using asvsim::testing::openSeaMap;
using asvsim::testing::straightCoastMap;

namespace {
std::vector<int> echoBins(const std::uint8_t* bins, int n) {
  std::vector<int> out;
  for (int i = 0; i < n; ++i)
    if (bins[i] == kSonarEcho) out.push_back(i);
  return out;
}
std::vector<int> range(int a, int b) {
  std::vector<int> r;
  for (int i = a; i <= b; ++i) r.push_back(i);
  return r;
}
}  // namespace

TEST(Sonar, TimingOfAPingAndASweep) {
  const SonarParams p;
  EXPECT_DOUBLE_EQ(sonarRange(p, 1.0), 25.0);
  EXPECT_DOUBLE_EQ(sonarRange(p, 1.2), 50.0);
  EXPECT_EQ(sonarPingNs(p, 25.0), 33'333'333);
  // thesis chapter 4.5: 100 lines of 25 m take 3333 ms
  World w(openSeaMap());
  SonarState s = makeSonarState(p);
  const SimTimeNs sweep = sweepSonar(p, w, {}, s);
  EXPECT_NEAR(nsToSeconds(sweep), 3.333, 5e-4);
  EXPECT_DOUBLE_EQ(sonarLineBearing(p, 0), -kPi / 2);
  EXPECT_DOUBLE_EQ(sonarLineBearing(p, 99), kPi / 2);
}

// a shallow 20 m long (north-south), centred 12.1 m ahead: bins 25 m / 100 = 0.25 m;
// it covers 2.1 m .. 22.1 m -> bins 8 .. 88
TEST(Sonar, ShallowAtKnownRange) {
  World w(openSeaMap());
  ShallowDef sh;
  sh.x_m = 12.1;
  sh.length_m = 20;
  sh.width_m = 6;
  sh.depth_m = 3;
  w.addShallow(sh);
  const SonarParams p;
  std::vector<std::uint8_t> bins(100);
  sonarScanline(p, w, 0, 0, 0.0, 25.0, bins.data());
  EXPECT_EQ(echoBins(bins.data(), 100), range(8, 88));
  // a line passing 2 m east of its centre cuts the ellipse where (x-12.1)^2/100 + 4/9 = 1
  const double half = 10.0 * std::sqrt(1.0 - 4.0 / 9.0);
  sonarScanline(p, w, 0, 2, 0.0, 25.0, bins.data());
  EXPECT_EQ(echoBins(bins.data(), 100), range(static_cast<int>((12.1 - half) * 4), static_cast<int>((12.1 + half) * 4)));
  // and one 3.5 m east misses it
  sonarScanline(p, w, 0, 3.5, 0.0, 25.0, bins.data());
  EXPECT_TRUE(echoBins(bins.data(), 100).empty());
}

// the vessel inside the shallow: the echo starts at bin 0; a shallow that
// reaches beyond the range fills to the last bin
TEST(Sonar, BeamStartingOrEndingInsideAShallow) {
  World w(openSeaMap());
  ShallowDef sh;
  sh.x_m = 3.1;
  sh.length_m = 20;  // -6.9 .. 13.1 m
  sh.width_m = 8;
  w.addShallow(sh);
  const SonarParams p;
  std::vector<std::uint8_t> bins(100);
  sonarScanline(p, w, 0, 0, 0.0, 25.0, bins.data());
  EXPECT_EQ(echoBins(bins.data(), 100), range(0, 52));
  sonarScanline(p, w, -20, 0, 0.0, 25.0, bins.data());  // from 13.1 m .. 33.1 m, range 25
  EXPECT_EQ(echoBins(bins.data(), 100), range(52, 99));
  sonarScanline(p, w, 0, 0, kPi, 5.0, bins.data());  // looking south, 5 m, all inside
  EXPECT_EQ(echoBins(bins.data(), 100), range(0, 99));
}

// a boat 8 m long lying across the line 10 m ahead (beam 2 m): 9 .. 11 m -> bins 36 .. 44
TEST(Sonar, BoatAtKnownRange) {
  World w(openSeaMap());
  BoatDef b;
  b.x_m = 10;
  b.width_m = 2;
  b.length_m = 8;
  b.heading_rad = kPi / 2;
  w.addBoat(b);
  const SonarParams p;
  std::vector<std::uint8_t> bins(100);
  sonarScanline(p, w, 0, 0, 0.0, 25.0, bins.data());
  EXPECT_EQ(echoBins(bins.data(), 100), range(36, 44));
}

// the coast 20 m ahead: land from 20 m to the end of the line
TEST(Sonar, LandFillsFromTheShore) {
  World w(straightCoastMap(20.0));
  const SonarParams p;
  std::vector<std::uint8_t> bins(100);
  sonarScanline(p, w, 0, 0, 0.0, 25.0, bins.data());
  EXPECT_EQ(echoBins(bins.data(), 100), range(80, 99));
  sonarScanline(p, w, 0, 0, kPi, 25.0, bins.data());
  EXPECT_TRUE(echoBins(bins.data(), 100).empty());
}

// the head sweeps back and forth and the matrix fills line by line
TEST(Sonar, PingsSweepBackAndForth) {
  World w(straightCoastMap(20.0));
  SonarParams p;
  p.scanlines = 5;
  SonarState s = makeSonarState(p);
  VesselPose pose;
  std::vector<int> lines;
  for (int i = 0; i < 10; ++i) lines.push_back(pingSonar(p, w, pose, s).line);
  EXPECT_EQ(lines, (std::vector<int>{0, 1, 2, 3, 4, 3, 2, 1, 0, 1}));
  // line 2 looks ahead at the coast
  EXPECT_EQ(s.matrix[2 * 100 + 80], kSonarEcho);
  EXPECT_EQ(s.matrix[2 * 100 + 79], 0);
  // at speed the range is 50 m: the coast starts at bin 40
  pose.vn_mps = 1.5;
  s = makeSonarState(p);
  s.line = 2;
  const SonarPing ping = pingSonar(p, w, pose, s);
  EXPECT_DOUBLE_EQ(ping.range_m, 50.0);
  EXPECT_EQ(ping.bins[40], kSonarEcho);
  EXPECT_EQ(ping.bins[39], 0);
}

// the sweep (coast edges, hulls and shallows gathered once, each crossed only
// with the lines it spans) agrees with the per-scanline walk on every bin: the
// Livorno mask with traffic and shallows, the vessel inside a hull or a
// shallow, a full circle of lines, both ranges
TEST(Sonar, SweepAgreesWithScanlines) {
  const auto dir = std::filesystem::path(ASVSIM_SOURCE_DIR) / "data/maps/livorno";
  auto mask = std::make_shared<const LandMap>(loadRasterMap(dir / "livorno_harbour_1m.png"));
  // 100 m north of the benchmark's pose, so that every hull lies on the map
  const PointNed p = mask->georef.toNed({43.5500, 10.3051});
  const Vec2 c{p.x_m + 100.0, p.y_m};
  Rng rng(11);
  World w(mask);
  while (w.boatCount() < 40) {
    BoatDef d;
    d.x_m = c.x + rng.uniform(-45, 45);
    d.y_m = c.y + rng.uniform(-45, 45);
    d.heading_rad = rng.uniform(0, kTwoPi);
    d.length_m = rng.uniform(4, 12);
    d.width_m = rng.uniform(1.5, 4);
    if (std::hypot(d.x_m - c.x, d.y_m - c.y) < 1.0) continue;
    w.addBoat(d);
  }
  for (int i = 0; i < 8; ++i) {
    ShallowDef s;
    s.x_m = c.x + rng.uniform(-30, 30);
    s.y_m = c.y + rng.uniform(-30, 30);
    s.length_m = rng.uniform(2, 25);
    s.width_m = rng.uniform(1, 12);  // sometimes wider than long
    s.axis_rad = rng.uniform(-4, 4);
    w.addShallow(s);
  }
  w.forEachBoat([&](const Boat& b, BoatId) {
    for (const Vec2 v : b.hull) ASSERT_TRUE(mask->inBounds(v));
  });
  int echoes = 0, land_echoes = 0;
  for (int trial = 0; trial < 60; ++trial) {
    SonarParams p_s;
    if (trial % 3 == 1) {
      p_s.scanlines = 37;
      p_s.bins = 64;
      p_s.sector_rad = kTwoPi;
    }
    VesselPose pose;
    pose.x_m = c.x + rng.uniform(-25, 25);
    pose.y_m = c.y + rng.uniform(-25, 25);
    if (trial == 0) {
      pose.x_m = w.boat(w.boatIds()[0]).state.x_m;  // inside a hull
      pose.y_m = w.boat(w.boatIds()[0]).state.y_m;
    }
    pose.psi_rad = rng.uniform(-7, 7);
    pose.vn_mps = trial % 2 == 0 ? 0.5 : 2.0;
    SonarState s = makeSonarState(p_s);
    sweepSonar(p_s, w, pose, s);
    const double range = sonarRange(p_s, pose.vn_mps);
    std::vector<std::uint8_t> bins(static_cast<std::size_t>(p_s.bins));
    World land_only(mask);
    SonarState sl = makeSonarState(p_s);
    sweepSonar(p_s, land_only, pose, sl);
    for (int i = 0; i < p_s.scanlines; ++i) {
      sonarScanline(p_s, w, pose.x_m, pose.y_m, pose.psi_rad + sonarLineBearing(p_s, i), range, bins.data());
      for (int j = 0; j < p_s.bins; ++j) {
        const std::size_t k = static_cast<std::size_t>(i * p_s.bins + j);
        ASSERT_EQ(s.matrix[k], bins[static_cast<std::size_t>(j)]) << "trial " << trial << " line " << i << " bin " << j;
        echoes += s.matrix[k] != 0;
        land_echoes += sl.matrix[k] != 0;
      }
    }
  }
  EXPECT_GT(echoes, 2000);
  EXPECT_GT(land_echoes, 500);
}

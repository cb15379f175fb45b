#include "asvsim/sensors/sonar.hpp"

#include <gtest/gtest.h>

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
  // seed chapter 4.5: 100 lines of 25 m take 3333 ms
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

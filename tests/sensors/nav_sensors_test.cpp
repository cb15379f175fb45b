#include "asvsim/sensors/nav_sensors.hpp"

#include <gtest/gtest.h>

#include "../world/test_maps.hpp"
#include "asvsim/core/units.hpp"
#include "asvsim/sensors/laser.hpp"
#include "asvsim/sensors/sonar.hpp"

using namespace asvsim;
using asvsim::testing::openSeaMap;

TEST(Gps, PositionSpeedAndCourse) {
  const Georef g({43.55, 10.30});
  VesselPose pose;
  pose.x_m = 111.1;  // about 0.001 deg of latitude
  pose.vn_mps = -1.0;
  pose.ve_mps = 1.0;
  const GpsFix f = readGps({}, g, pose);
  EXPECT_NEAR(f.position.lat_deg, 43.551, 1e-5);
  EXPECT_NEAR(f.position.lon_deg, 10.30, 1e-9);
  EXPECT_NEAR(f.sog_mps, std::sqrt(2.0), 1e-12);
  EXPECT_NEAR(f.cog_rad, degToRad(135.0), 1e-12);
}

TEST(Gps, NoiseIsDeterministicBySeed) {
  const Georef g({43.55, 10.30});
  GpsParams p;
  p.position_std_m = 2.0;
  p.sog_std_mps = 0.05;
  Rng a(5), b(5), c(6);
  const GpsFix fa = readGps(p, g, {}, &a), fb = readGps(p, g, {}, &b), fc = readGps(p, g, {}, &c);
  EXPECT_EQ(fa.position.lat_deg, fb.position.lat_deg);
  EXPECT_EQ(fa.sog_mps, fb.sog_mps);
  EXPECT_NE(fa.position.lat_deg, fc.position.lat_deg);
  EXPECT_THROW(readGps(p, g, {}, nullptr), std::invalid_argument);
  // the spread is the configured one
  Rng r(1);
  double s2 = 0;
  const int n = 4000;
  for (int i = 0; i < n; ++i) {
    const PointNed q = g.toNed(readGps(p, g, {}, &r).position);
    s2 += q.x_m * q.x_m;
  }
  EXPECT_NEAR(std::sqrt(s2 / n), 2.0, 0.1);
}

TEST(Compass, WrapsHeading) {
  VesselPose pose;
  pose.psi_rad = -0.5;
  EXPECT_NEAR(readCompass({}, pose), kTwoPi - 0.5, 1e-12);
}

TEST(DepthSounder, BathymetryAndShallows) {
  World w(openSeaMap());
  DepthSounderParams p;
  p.transducer_depth_m = 0.3;
  EXPECT_NEAR(readDepth(p, w, {}), 19.7, 1e-12);
  ShallowDef s;
  s.depth_m = 1.5;
  w.addShallow(s);
  EXPECT_NEAR(readDepth(p, w, {}), 1.2, 1e-12);
  VesselPose away;
  away.x_m = 100;
  EXPECT_NEAR(readDepth(p, w, away), 19.7, 1e-12);
}

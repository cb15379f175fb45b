// The guidance laws as pure functions: path errors, LOS, current estimate and crab angle.

#include <gtest/gtest.h>

#include <cmath>

#include "asvsim/core/units.hpp"
#include "asvsim/navigation/guidance.hpp"

namespace asvsim {
namespace {

TEST(Guidance, PathErrorsSigns) {
  // a path to the north: east of it is starboard (positive cross-track)
  const PathErrors e = pathErrors({0, 0}, {100, 0}, {30, 5});
  EXPECT_NEAR(e.along_m, 30.0, 1e-12);
  EXPECT_NEAR(e.cross_m, 5.0, 1e-12);
  EXPECT_NEAR(e.length_m, 100.0, 1e-12);
  EXPECT_NEAR(e.angle_rad, 0.0, 1e-12);
  // a path to the east: south of it is starboard
  const PathErrors f = pathErrors({0, 0}, {0, 100}, {-4, 20});
  EXPECT_NEAR(f.angle_rad, kPi / 2, 1e-12);
  EXPECT_NEAR(f.along_m, 20.0, 1e-12);
  EXPECT_NEAR(f.cross_m, 4.0, 1e-12);
}

TEST(Guidance, LosSteersBackToThePath) {
  EXPECT_NEAR(losCourse(0.0, 0.0, 10.0), 0.0, 1e-12);
  // 10 m starboard of a northbound path with 10 m lookahead: steer 45 deg to port
  EXPECT_NEAR(losCourse(0.0, 10.0, 10.0), degToRad(315.0), 1e-12);
  EXPECT_NEAR(losCourse(kPi / 2, -10.0, 10.0), degToRad(135.0), 1e-12);
  // far off the path the course approaches the perpendicular
  EXPECT_NEAR(losCourse(0.0, 1e6, 10.0), degToRad(270.0), 1e-4);
}

TEST(Guidance, CurrentEstimateIsGroundMinusWaterVelocity) {
  // heading east at 1.5 m/s through the water, 0.3 m/s sway to starboard (south), a 1 m/s northward current
  const double psi = kPi / 2;
  const double vn = -0.3 + 1.0, ve = 1.5;
  const CurrentEstimate c = estimateCurrent(vn, ve, psi, 1.5, 0.3);
  EXPECT_NEAR(c.vn_mps, 1.0, 1e-12);
  EXPECT_NEAR(c.ve_mps, 0.0, 1e-12);
}

TEST(Guidance, Seed44CrabAngle) {
  // 1.5 m/s through the water, 2 kn toward 90 deg, track 236.09 deg: heading 258.58 deg (thesis 4.4)
  const CurrentEstimate c{0.0, knotsToMps(2.0)};
  const CrabSolution s = crabForWaterSpeed(degToRad(236.09), 1.5, c);
  EXPECT_TRUE(s.feasible);
  EXPECT_NEAR(radToDeg(s.heading_rad), 258.58, 0.02);
  // the resulting ground velocity points along the track
  const double vn = 1.5 * std::cos(s.heading_rad) + c.vn_mps;
  const double ve = 1.5 * std::sin(s.heading_rad) + c.ve_mps;
  EXPECT_NEAR(radToDeg(courseOf(vn, ve)), 236.09, 1e-9);
  EXPECT_NEAR(std::hypot(vn, ve), 0.532, 0.001);
}

TEST(Guidance, CrabIsInfeasibleWhenTheCrossCurrentIsTooStrong) {
  const CrabSolution s = crabForWaterSpeed(0.0, 1.0, {0.0, 2.0});
  EXPECT_FALSE(s.feasible);
  EXPECT_NEAR(radToDeg(s.heading_rad), 270.0, 1e-9);  // straight into the current
}

TEST(Guidance, CrabForGroundSpeed) {
  const CurrentEstimate c{0.0, 0.5};
  const CrabSolution s = crabForGroundSpeed(0.0, 1.5, c);
  EXPECT_TRUE(s.feasible);
  EXPECT_NEAR(s.water_speed_mps, std::hypot(1.5, 0.5), 1e-12);
  EXPECT_NEAR(s.heading_rad, wrapTwoPi(std::atan2(-0.5, 1.5)), 1e-12);
  // a following current faster than the wanted ground speed: the bow stays forward
  const CrabSolution f = crabForGroundSpeed(0.0, 0.5, {1.0, 0.0});
  EXPECT_FALSE(f.feasible);
  EXPECT_NEAR(wrapPi(f.heading_rad), 0.0, 1e-9);
}

}  // namespace
}  // namespace asvsim

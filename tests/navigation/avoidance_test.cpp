// The reference avoidance's pure functions (navigation/avoidance.hpp) on
// hand-built situations: head-on turns to starboard, a crossing target from
// starboard is passed astern, a stand-on vessel holds course until the
// rule-17 range, a laser wall ahead is turned away from, no threat leaves the
// desired course and speed as they are; and the hazards built from a laser
// scan and AIS targets lie where the geometry puts them.

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "asvsim/core/units.hpp"
#include "asvsim/navigation/avoidance.hpp"

namespace asvsim {
namespace {

constexpr double kSpeed = 1.5;

AvoidanceHazard vessel(double x, double y, double course_deg, double speed, double radius = 18.0) {
  AvoidanceHazard h;
  h.x_m = x;
  h.y_m = y;
  h.vn_mps = speed * std::cos(degToRad(course_deg));
  h.ve_mps = speed * std::sin(degToRad(course_deg));
  h.radius_m = radius;
  h.moving = true;
  return h;
}

// own ship at the origin heading north at 1.5 m/s, the guidance asking to hold it
AvoidanceSituation northbound(std::vector<AvoidanceHazard> hazards) {
  return {0.0, 0.0, 0.0, 0.0, kSpeed, std::move(hazards)};
}

// the predicted CPA and along-track offset (ahead of the target's bow > 0) of a chosen candidate
struct Passing {
  double cpa_m, along_m;
};
Passing predict(const AvoidanceSituation& s, const AvoidanceDecision& d, const AvoidanceHazard& h, double horizon_s) {
  const double chi = s.course_d_rad + d.course_offset_rad;
  const double vn = d.speed_factor * s.speed_d_mps * std::cos(chi), ve = d.speed_factor * s.speed_d_mps * std::sin(chi);
  double best = 1e300, along = 0.0;
  for (double t = 0.0; t <= horizon_s; t += 0.01) {
    const double dn = h.x_m + h.vn_mps * t - vn * t, de = h.y_m + h.ve_mps * t - ve * t;
    const double dist = std::hypot(dn, de);
    if (dist < best) {
      best = dist;
      along = -(dn * h.vn_mps + de * h.ve_mps) / std::hypot(h.vn_mps, h.ve_mps);
    }
  }
  return {best, along};
}

TEST(Avoidance, NoThreatKeepsTheDesiredCourseAndSpeed) {
  AvoidanceParams p;
  // a boat 200 m off to port sailing away, a laser return far off the track
  const AvoidanceSituation s = northbound({vessel(0.0, -200.0, 270.0, 2.0), AvoidanceHazard{30.0, 40.0, 0, 0, 6.0, false}});
  const AvoidanceDecision d = chooseManoeuvre(p, s);
  EXPECT_EQ(d.course_offset_rad, 0.0);
  EXPECT_EQ(d.speed_factor, 1.0);
  EXPECT_EQ(d.threats, 0u);
  EXPECT_EQ(d.cost, 0.0);
  EXPECT_EQ(d.nominal_cost, 0.0);
}

TEST(Avoidance, HeadOnAltersToStarboardAndClearsTheRadius) {
  AvoidanceParams p;
  const AvoidanceHazard target = vessel(100.0, 0.0, 180.0, kSpeed);
  const AvoidanceSituation s = northbound({target});
  const AvoidanceDecision d = chooseManoeuvre(p, s);
  EXPECT_EQ(d.threats, 1u);
  EXPECT_GT(d.course_offset_rad, 0.0) << "rule 14: alter course to starboard";
  EXPECT_GE(predict(s, d, target, p.horizon_s).cpa_m, target.radius_m);
  EXPECT_LT(d.cost, p.w_collision) << "the chosen candidate has no collision cost";
  // the mirror image (target slightly to port) still goes to starboard
  const AvoidanceSituation s2 = northbound({vessel(100.0, -3.0, 180.0, kSpeed)});
  EXPECT_GT(chooseManoeuvre(p, s2).course_offset_rad, 0.0);
}

TEST(Avoidance, CrossingFromStarboardGivesWayToStarboardOrSlowsAndPassesAstern) {
  AvoidanceParams p;
  // a target 60 m ahead and 60 m to starboard sailing west: both reach (60, 0) at t = 40 s
  const AvoidanceHazard target = vessel(60.0, 60.0, 270.0, kSpeed);
  const AvoidanceSituation s = northbound({target});
  const AvoidanceDecision d = chooseManoeuvre(p, s);
  EXPECT_EQ(d.threats, 1u);
  EXPECT_TRUE(d.course_offset_rad > 0.0 || d.speed_factor < 1.0) << "rule 15/16: starboard or slow";
  EXPECT_GE(d.course_offset_rad, 0.0) << "never to port for a vessel on the starboard side";
  const Passing pass = predict(s, d, target, p.horizon_s);
  EXPECT_GE(pass.cpa_m, target.radius_m);
  EXPECT_LT(pass.along_m, 0.0) << "passes astern of the stand-on vessel";
}

TEST(Avoidance, StandOnHoldsCourseAndSpeedBeyondTheRule17Range) {
  AvoidanceParams p;
  // the mirror: the target comes from port (we are the stand-on vessel), 85 m away
  const AvoidanceSituation far = northbound({vessel(60.0, -60.0, 90.0, kSpeed)});
  const AvoidanceDecision d = chooseManoeuvre(p, far);
  EXPECT_EQ(d.threats, 1u);
  EXPECT_EQ(d.course_offset_rad, 0.0);
  EXPECT_EQ(d.speed_factor, 1.0);
  // inside the rule-17 range it acts, and not to port (17(c))
  const AvoidanceHazard close = vessel(20.0, -20.0, 90.0, kSpeed);
  const AvoidanceSituation near = northbound({close});
  const AvoidanceDecision d2 = chooseManoeuvre(p, near);
  EXPECT_TRUE(d2.course_offset_rad > 0.0 || d2.speed_factor < 1.0);
  EXPECT_GE(d2.course_offset_rad, 0.0);
}

// a scan of the UTM-30LX with a straight wall across the bow 20 m ahead, 30 m wide
LaserScan wallScan(const LaserParams& lp) {
  LaserScan scan;
  const auto max_mm = static_cast<std::uint32_t>(std::lround(lp.max_range_m * 1000.0));
  scan.ranges_mm.assign(static_cast<std::size_t>(lp.beam_count), max_mm);
  scan.hits.assign(static_cast<std::size_t>(lp.beam_count), LaserHit::kNone);
  for (int i = 0; i < lp.beam_count; ++i) {
    const double a = laserBeamAngle(lp, i);
    if (std::cos(a) <= 0.0) continue;
    const double r = 20.0 / std::cos(a);
    if (std::abs(r * std::sin(a)) > 15.0 || r >= lp.max_range_m) continue;
    scan.ranges_mm[static_cast<std::size_t>(i)] = static_cast<std::uint32_t>(std::lround(r * 1000.0));
    scan.hits[static_cast<std::size_t>(i)] = LaserHit::kCoast;
  }
  return scan;
}

TEST(Avoidance, LaserWallAheadTurnsAway) {
  AvoidanceParams p;
  const LaserParams lp = hokuyoUtm30lx();
  const LaserScan scan = wallScan(lp);
  const SensorView view{&lp, &scan, nullptr};
  AvoidanceSituation s = northbound(hazardsFromSensors(p, view, 0.0, 0.0, 0.0, 0.0));
  ASSERT_FALSE(s.hazards.empty());
  for (const AvoidanceHazard& h : s.hazards) {
    EXPECT_NEAR(h.x_m, 20.0, 1e-3);  // the wall's points, from the ranges and beam angles
    EXPECT_LE(std::abs(h.y_m), 15.0 + 1e-3);
    EXPECT_FALSE(h.moving);
  }
  const AvoidanceDecision d = chooseManoeuvre(p, s);
  EXPECT_GT(d.threats, 0u);
  EXPECT_GE(std::abs(d.course_offset_rad), degToRad(45.0)) << "turns well away from the wall";
  EXPECT_LT(d.cost, p.w_collision) << "the chosen course keeps static_radius_m from every return";
}

TEST(Avoidance, HazardsFromSensorsPlaceLaserReturnsAndDeadReckonAis) {
  AvoidanceParams p;
  LaserParams lp = hokuyoUtm30lx();
  lp.mount_x_m = 0.5;
  LaserScan scan;
  const auto max_mm = static_cast<std::uint32_t>(std::lround(lp.max_range_m * 1000.0));
  scan.ranges_mm.assign(static_cast<std::size_t>(lp.beam_count), max_mm);
  scan.ranges_mm[540] = 10000;  // straight ahead, 10 m
  scan.ranges_mm[0] = 5000;     // 135 deg to starboard, 5 m
  std::vector<AisTarget> ais(1);
  ais[0].stamp_ns = 2'000'000'000;  // reported at t = 2 s at (100, 50), sailing east at 2 m/s
  ais[0].x_m = 100.0;
  ais[0].y_m = 50.0;
  ais[0].cog_rad = degToRad(90.0);
  ais[0].sog_mps = 2.0;
  ais[0].length_m = 8.0;
  const SensorView view{&lp, &scan, &ais};
  // the vessel at (10, 20) heading east, at t = 5 s
  const std::vector<AvoidanceHazard> h = hazardsFromSensors(p, view, 5.0, 10.0, 20.0, degToRad(90.0));
  ASSERT_EQ(h.size(), 3u);
  EXPECT_TRUE(h[0].moving);
  EXPECT_NEAR(h[0].x_m, 100.0, 1e-9);
  EXPECT_NEAR(h[0].y_m, 56.0, 1e-9);  // 3 s of 2 m/s east
  EXPECT_NEAR(h[0].ve_mps, 2.0, 1e-12);
  EXPECT_NEAR(h[0].radius_m, p.safety_radius_m + 4.0, 1e-12);
  // beam 0 looks 135 deg to starboard of the bow: bearing 90 + 135 = 225 deg from the mount at (10, 20.5)
  EXPECT_NEAR(h[1].x_m, 10.0 + 5.0 * std::cos(degToRad(225.0)), 1e-9);
  EXPECT_NEAR(h[1].y_m, 20.5 + 5.0 * std::sin(degToRad(225.0)), 1e-9);
  EXPECT_NEAR(h[2].x_m, 10.0, 1e-9);  // ahead: east
  EXPECT_NEAR(h[2].y_m, 30.5, 1e-9);
  EXPECT_EQ(h[2].radius_m, p.static_radius_m);
}

TEST(Avoidance, TheChoiceIsDeterministicAndPrefersTheSmallerChange) {
  AvoidanceParams p;
  const AvoidanceSituation s = northbound({vessel(100.0, 0.0, 180.0, kSpeed)});
  const AvoidanceDecision a = chooseManoeuvre(p, s), b = chooseManoeuvre(p, s);
  EXPECT_EQ(a.course_offset_rad, b.course_offset_rad);
  EXPECT_EQ(a.speed_factor, b.speed_factor);
  EXPECT_EQ(a.cost, b.cost);
  // keeping the previous offset costs less than a fresh change: a held manoeuvre does not chatter
  const AvoidanceDecision held = chooseManoeuvre(p, s, s.course_d_rad + a.course_offset_rad);
  EXPECT_EQ(held.course_offset_rad, a.course_offset_rad);
}

}  // namespace
}  // namespace asvsim

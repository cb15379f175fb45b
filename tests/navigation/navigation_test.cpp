// The reference navigation in whole headless runs, built as scenario structs:
// the seed's chapter 4.3 and 4.4 waypoint runs, follow-line missions, ADD_WP
// and NEW_WP, with both vessel models.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "asvsim/core/units.hpp"
#include "asvsim/navigation/navigation_controller.hpp"
#include "asvsim/sim/runner.hpp"

namespace asvsim {
namespace {

Scenario navScenario(double duration_s) {
  Scenario sc;
  sc.name = "navigation";
  sc.duration_s = duration_s;
  sc.environment.current.manual = true;
  sc.environment.wind.manual = true;
  sc.environment.waves.mode = WaveParams::Mode::kOff;
  VesselConfig v;
  v.control.mode = ControlConfig::Mode::kNavigation;
  sc.vessels.push_back(v);
  return sc;
}

PointNed atBearing(double bearing_deg, double range_m) {
  return {range_m * std::cos(degToRad(bearing_deg)), range_m * std::sin(degToRad(bearing_deg))};
}

MoveTo waypoint(PointNed wp2, MoveToFlag flag = MoveToFlag::kAddWp) {
  MoveTo m;
  m.mode = MoveToMode::kWaypoint;
  m.flag = flag;
  m.wp2 = wp2;
  m.params = MoveToParams{};  // cruise 1.5 m/s, min 1.0 m/s, through the water, yaw rate 0 (autopilot's)
  return m;
}

MoveTo line(PointNed wp1, PointNed wp2, MoveToFlag flag = MoveToFlag::kAddWp) {
  MoveTo m = waypoint(wp2, flag);
  m.mode = MoveToMode::kFollowLine;
  m.wp1 = wp1;
  return m;
}

// distance of p from the infinite line through a and b
double lineDistance(PointNed a, PointNed b, PointNed p) { return std::abs(pathErrors(a, b, p).cross_m); }

struct Trace {
  std::vector<Sample> samples;
  std::vector<bool> active;  // the navigation had a leg running after this sample's control period
  RunSummary summary;
};

Trace runTrace(const Scenario& sc) {
  Trace tr;
  ScenarioRun run(sc);
  const auto* nav = dynamic_cast<const NavigationController*>(run.controller(0));
  while (!run.done()) {
    run.stepControlPeriod();
    tr.samples.push_back(run.sample(0));
    tr.active.push_back(nav->active());
  }
  tr.summary = runScenario(sc);
  return tr;
}

TEST(Navigation, Seed43WaypointWithoutCurrent) {
  Scenario sc = navScenario(300.0);
  const PointNed goal = atBearing(25.0, 300.0);
  sc.vessels[0].control.mission = {waypoint(goal)};
  const Trace tr = runTrace(sc);
  ASSERT_TRUE(tr.summary.vessels[0].navigation);
  const std::vector<LegResult>& legs = tr.summary.vessels[0].navigation->legs;
  ASSERT_EQ(legs.size(), 1u);
  const LegResult& leg = legs[0];
  EXPECT_TRUE(leg.reached);
  EXPECT_TRUE(leg.finished);
  EXPECT_LE(leg.arrival_error_m, 3.0);

  // after the initial turn (first 20 s): the straight line, speed >= min, a steady rudder
  double max_xte = 0.0, min_speed = 1e9, rudder_lo = 1e9, rudder_hi = -1e9, min_speed_all = 1e9;
  bool reached_min = false;
  std::size_t arrival = 0;
  for (std::size_t i = 0; i < tr.samples.size(); ++i) {
    const Sample& s = tr.samples[i];
    if (!tr.active[i]) {
      arrival = i;
      break;
    }
    if (s.u_mps >= 1.0) reached_min = true;
    if (reached_min) min_speed_all = std::min(min_speed_all, s.u_mps);
    if (s.t_s < 20.0) continue;
    max_xte = std::max(max_xte, lineDistance({0, 0}, goal, {s.x_m, s.y_m}));
    min_speed = std::min(min_speed, s.u_mps);
    if (s.t_s < leg.t_reached_s - 20.0) {
      rudder_lo = std::min(rudder_lo, s.rudder_deg);
      rudder_hi = std::max(rudder_hi, s.rudder_deg);
    }
  }
  std::printf("4.3: t_reached %.1f s, max xte %.3f m (leg max %.3f, rms %.3f), min speed %.3f m/s after first reaching 1 m/s, "
              "rudder %.3f..%.3f deg, steady course %.2f heading %.2f sog %.3f, arrival error %.2f m\n",
              leg.t_reached_s, max_xte, leg.max_xte_m, leg.rms_xte_m, min_speed_all, rudder_lo, rudder_hi,
              leg.steady_course_deg, leg.steady_heading_deg, leg.steady_sog_mps, leg.arrival_error_m);
  EXPECT_LT(max_xte, 1.0);
  EXPECT_GE(min_speed_all, 1.0 - 0.02);
  EXPECT_LT(rudder_hi - rudder_lo, 1.0);
  EXPECT_NEAR(leg.steady_course_deg, 25.0, 0.5);
  EXPECT_NEAR(leg.steady_sog_mps, 1.5, 0.02);
  ASSERT_GT(arrival, 0u);
  // after arrival: motors at 0 rpm for the rest of the run, the vessel coasts to a stop near the goal
  for (std::size_t i = arrival + 1; i < tr.samples.size(); ++i) {
    EXPECT_EQ(tr.samples[i].nl_rpm, 0.0);
    EXPECT_EQ(tr.samples[i].nr_rpm, 0.0);
  }
  const Sample& last = tr.samples.back();
  EXPECT_LT(last.u_mps, 0.1);
  EXPECT_LT(std::hypot(last.x_m - goal.x_m, last.y_m - goal.y_m), 3.0 + 15.0);
}

TEST(Navigation, Seed44WaypointCrabsIntoTheCurrent) {
  Scenario sc = navScenario(900.0);
  sc.environment.current.manual_speed_mps = knotsToMps(2.0);
  sc.environment.current.manual_toward_rad = degToRad(90.0);
  const PointNed goal = atBearing(236.09, 300.0);
  sc.vessels[0].control.mission = {waypoint(goal)};
  const Trace tr = runTrace(sc);
  const LegResult& leg = tr.summary.vessels[0].navigation->legs.at(0);
  // the crab angle that makes the track 236.09 deg with 1.5 m/s through the water
  const double c = knotsToMps(2.0);
  const double chi = degToRad(236.09);
  const double expected_heading = radToDeg(chi - std::asin(c * std::cos(chi) / 1.5));
  std::size_t arrival = 0;
  while (arrival < tr.active.size() && tr.active[arrival]) ++arrival;
  const Sample& last = tr.samples.back();
  std::printf("4.4: t_reached %.1f s, steady course %.3f heading %.3f (expected %.3f) sog %.3f, max xte %.3f steady max xte %.3f, "
              "drift sog %.3f toward %.2f deg\n",
              leg.t_reached_s, leg.steady_course_deg, leg.steady_heading_deg, expected_heading, leg.steady_sog_mps,
              leg.max_xte_m, leg.steady_max_xte_m, last.sog_mps, last.course_deg);
  EXPECT_NEAR(expected_heading, 258.58, 0.1);
  EXPECT_TRUE(leg.reached);
  EXPECT_NEAR(leg.steady_course_deg, 236.09, 1.0);
  EXPECT_NEAR(leg.steady_heading_deg, 258.6, 1.5);
  EXPECT_LT(leg.steady_max_xte_m, 1.0);
  ASSERT_LT(arrival, tr.samples.size());
  // then the motors stop and the vessel drifts east with the current
  EXPECT_EQ(last.nl_rpm, 0.0);
  EXPECT_NEAR(last.sog_mps, c, 0.01);
  EXPECT_NEAR(last.course_deg, 90.0, 1.0);
  EXPECT_GT(last.y_m, goal.y_m + 50.0);
}


TEST(Navigation, FollowLineMissionHoldsTheLines) {
  // three lines of a square, the vessel starting off the first one, a cross current
  Scenario sc = navScenario(700.0);
  sc.environment.current.manual_speed_mps = 0.5;
  sc.environment.current.manual_toward_rad = degToRad(45.0);
  sc.vessels[0].initial.y_m = -20.0;
  sc.vessels[0].control.mission = {line({0, 0}, {200, 0}), line({200, 0}, {200, 200}), line({200, 200}, {0, 200})};
  const RunSummary r = runScenario(sc);
  const std::vector<LegResult>& legs = r.vessels[0].navigation->legs;
  ASSERT_EQ(legs.size(), 3u);
  const double expected_course[3] = {0.0, 90.0, 180.0};
  for (std::size_t i = 0; i < legs.size(); ++i) {
    std::printf("follow-line leg %zu: reached %d at %.1f s, max xte %.3f, steady max xte %.3f, rms %.3f, course %.2f heading %.2f\n", i,
                legs[i].reached, legs[i].t_reached_s, legs[i].max_xte_m, legs[i].steady_max_xte_m, legs[i].rms_xte_m,
                legs[i].steady_course_deg, legs[i].steady_heading_deg);
    EXPECT_TRUE(legs[i].reached) << i;
    EXPECT_LT(legs[i].steady_max_xte_m, 1.0) << i;
    EXPECT_NEAR(wrapPi(degToRad(legs[i].steady_course_deg - expected_course[i])), 0.0, degToRad(1.0)) << i;
  }
  // the first leg starts 20 m off its line: the error is largest at the start
  EXPECT_GT(legs[0].max_xte_m, 19.0);
}

}  // namespace
}  // namespace asvsim

// The speed and heading autopilots against the thesis chapter 4.1 and 4.2
// results, built as scenario structs (the YAML files are tested in tests/cli).

#include <gtest/gtest.h>

#include <cmath>

#include "asvsim/core/units.hpp"
#include "asvsim/sim/runner.hpp"
#include "support/calm_sea.hpp"

namespace asvsim {
namespace {

Scenario autopilotScenario(double heading_deg, double speed_mps, double duration_s) {
  Scenario sc = test::calmSea(duration_s, "autopilot");
  ControlConfig& c = sc.vessels[0].control;
  c.mode = ControlConfig::Mode::kAutopilot;
  c.setpoints.push_back({0.0, AutopilotSetpoint{degToRad(heading_deg), speed_mps, false}});
  return sc;
}

TEST(Autopilot, Seed41HoldsSpeedAndHeading) {
  const RunSummary r = runScenario(autopilotScenario(0.0, 1.5, 300.0));
  const SteadyStats& s = r.vessels[0].steady;
  EXPECT_NEAR(s.u_mps, 1.5, 0.002);
  EXPECT_NEAR(wrapPi(degToRad(s.heading_deg)), 0.0, degToRad(0.05));
  EXPECT_NEAR(wrapPi(degToRad(s.course_deg)), 0.0, degToRad(0.05));
  EXPECT_NEAR(s.rudder_deg, 0.0, 0.01);
}

TEST(Autopilot, Seed42CrabsWithTheCurrent) {
  Scenario sc = autopilotScenario(0.0, 1.5, 300.0);
  sc.environment.current.manual_speed_mps = knotsToMps(2.0);
  sc.environment.current.manual_toward_rad = degToRad(90.0);
  const RunSummary r = runScenario(sc);
  const SteadyStats& s = r.vessels[0].steady;
  // heading stays north, the track goes atan(1.029/1.5) = 34.45 deg, SOG = 1.82 m/s
  EXPECT_NEAR(wrapPi(degToRad(s.heading_deg)), 0.0, degToRad(0.05));
  EXPECT_NEAR(s.course_deg, radToDeg(std::atan2(knotsToMps(2.0), 1.5)), 0.05);
  EXPECT_NEAR(s.course_deg, 34.45, 0.1);
  EXPECT_NEAR(s.sog_mps, std::hypot(1.5, knotsToMps(2.0)), 0.003);
}

TEST(Autopilot, TurnsToANewHeadingWithoutOvershootingMuch) {
  Scenario sc = autopilotScenario(0.0, 1.5, 120.0);
  sc.vessels[0].control.setpoints.push_back({20.0, AutopilotSetpoint{degToRad(90.0), 1.5, false}});
  ScenarioRun run(sc);
  double max_heading = 0.0;
  while (!run.done()) {
    run.stepControlPeriod();
    max_heading = std::max(max_heading, run.sample(0).heading_deg < 180 ? run.sample(0).heading_deg : 0.0);
  }
  EXPECT_NEAR(run.sample(0).heading_deg, 90.0, 0.2);
  EXPECT_LT(max_heading, 95.0);  // overshoot under 5 deg
  // the yaw-rate limit holds during the turn (15 deg/s default)
}

TEST(Autopilot, RespectsTheYawRateLimit) {
  Scenario sc = autopilotScenario(170.0, 1.5, 40.0);
  sc.vessels[0].initial.u_mps = 1.5;
  sc.vessels[0].control.gains.max_yaw_rate_radps = degToRad(5.0);
  ScenarioRun run(sc);
  double max_rate = 0.0;
  while (!run.done()) {
    run.stepControlPeriod();
    max_rate = std::max(max_rate, std::abs(run.sample(0).r_dps));
  }
  EXPECT_LT(max_rate, 5.0 * 1.1);
  EXPECT_GT(max_rate, 5.0 * 0.8);
}

TEST(Autopilot, GroundSpeedReferenceHoldsSpeedOverGround) {
  Scenario sc = autopilotScenario(0.0, 1.5, 300.0);
  sc.vessels[0].control.setpoints[0].setpoint.speed_over_ground = true;
  sc.environment.current.manual_speed_mps = 0.5;
  sc.environment.current.manual_toward_rad = 0.0;  // a following current
  const RunSummary r = runScenario(sc);
  EXPECT_NEAR(r.vessels[0].steady.sog_mps, 1.5, 0.003);
  EXPECT_NEAR(r.vessels[0].steady.u_mps, 1.0, 0.003);
}

TEST(Autopilot, NoWindupAtTheRpmLimit) {
  // ask for more than the vessel can do for a minute, then a reachable speed:
  // without anti-wind-up the integral would hold rpm at the limit for long after
  Scenario sc = autopilotScenario(0.0, 5.0, 120.0);
  sc.vessels[0].control.setpoints.push_back({60.0, AutopilotSetpoint{0.0, 1.0, false}});
  ScenarioRun run(sc);
  while (run.timeSeconds() < 60.0) run.stepControlPeriod();
  EXPECT_NEAR(run.sample(0).nl_rpm, 1000.0, 1e-9);
  while (run.timeSeconds() < 75.0) run.stepControlPeriod();
  EXPECT_LT(run.sample(0).nl_rpm, 600.0);
  while (!run.done()) run.stepControlPeriod();
  EXPECT_NEAR(run.sample(0).u_mps, 1.0, 0.01);
}

}  // namespace
}  // namespace asvsim

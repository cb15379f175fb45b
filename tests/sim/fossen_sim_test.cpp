// Whole-simulation checks of the fossen3dof (Otter) model: drift with the
// current, steady speed, and the autopilots steering by differential thrust.

#include <gtest/gtest.h>

#include <cmath>

#include "asvsim/core/units.hpp"
#include "asvsim/sim/runner.hpp"
#include "support/calm_sea.hpp"

namespace asvsim {
namespace {

Scenario otterScenario(double duration_s) {
  Scenario sc = test::calmSea(duration_s, "otter");
  test::useOtter(sc.vessels[0]);
  return sc;
}

TEST(Fossen3DofSim, HullWithPropellersOffTakesTheCurrentsVelocity) {
  Scenario sc = otterScenario(200.0);
  sc.environment.current.manual_speed_mps = knotsToMps(2.0);
  sc.environment.current.manual_toward_rad = degToRad(90.0);
  sc.vessels[0].initial.heading_rad = degToRad(45.0);  // the current hits the hull at an angle
  sc.vessels[0].control.direct.push_back({0.0, ActuatorCommand{}});
  const RunSummary r = runScenario(sc);
  const Sample& f = r.vessels[0].final;
  // at rest in the water the hull moves with the current: velocity over ground = current
  EXPECT_NEAR(f.sog_mps, knotsToMps(2.0), 1e-9);
  EXPECT_NEAR(f.course_deg, 90.0, 1e-6);
  EXPECT_NEAR(std::hypot(f.u_mps, f.v_mps), 0.0, 1e-9);
  EXPECT_NEAR(f.y_m, knotsToMps(2.0) * 200.0, 1e-6);
}

TEST(Fossen3DofSim, ReachesTheAnalyticSteadySpeed) {
  Scenario sc = otterScenario(120.0);
  sc.vessels[0].control.direct.push_back({0.0, ActuatorCommand{0.0, 800.0, 800.0}});
  const RunSummary r = runScenario(sc);
  const Fossen3DofParams p;
  const double n = 800.0 * kTwoPi / 60.0;
  EXPECT_NEAR(r.vessels[0].final.u_mps, 2.0 * p.k_pos * n * n / p.Xu, 1e-6);
  EXPECT_NEAR(r.vessels[0].final.v_mps, 0.0, 1e-12);
}

TEST(Fossen3DofSim, StrongerLeftPropellerTurnsToStarboard) {
  Scenario sc = otterScenario(10.0);
  sc.vessels[0].control.direct.push_back({0.0, ActuatorCommand{0.0, 800.0, 500.0}});
  const RunSummary r = runScenario(sc);
  EXPECT_GT(r.vessels[0].final.r_dps, 0.0);
  EXPECT_GT(r.vessels[0].final.y_m, 0.0);
}

TEST(Fossen3DofSim, AutopilotCrabsWithTheCurrentLikeSeedCase42) {
  Scenario sc = otterScenario(300.0);
  sc.vessels[0].control.mode = ControlConfig::Mode::kAutopilot;
  sc.vessels[0].control.setpoints.push_back({0.0, AutopilotSetpoint{0.0, 1.5, false}});
  sc.environment.current.manual_speed_mps = knotsToMps(2.0);
  sc.environment.current.manual_toward_rad = degToRad(90.0);
  const RunSummary r = runScenario(sc);
  const SteadyStats& s = r.vessels[0].steady;
  EXPECT_NEAR(wrapPi(degToRad(s.heading_deg)), 0.0, degToRad(0.1));
  EXPECT_NEAR(s.u_mps, 1.5, 0.005);
  EXPECT_NEAR(s.v_mps, 0.0, 0.01);
  EXPECT_NEAR(s.course_deg, 34.45, 0.3);
  EXPECT_NEAR(s.sog_mps, 1.82, 0.01);
}

}  // namespace
}  // namespace asvsim

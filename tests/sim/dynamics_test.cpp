// Whole-simulation physics with the surge/yaw model: steady speed, drift with
// the current, yaw sign conventions, RK4 convergence order, determinism.

#include <gtest/gtest.h>

#include <cmath>

#include "asvsim/core/units.hpp"
#include "asvsim/scenario/scenario.hpp"
#include "asvsim/sim/runner.hpp"
#include "asvsim/sim/simulation.hpp"
#include "support/calm_sea.hpp"

namespace asvsim {
namespace {

Scenario directScenario(double rpm_left, double rpm_right, double rudder_deg, double duration_s) {
  Scenario sc = test::calmSea(duration_s);
  sc.vessels[0].control.direct.push_back({0.0, ActuatorCommand{degToRad(rudder_deg), rpm_left, rpm_right}});
  return sc;
}

TEST(SurgeYaw, SteadySpeedWhereThrustBalancesDrag) {
  // hydronet: 2 Knn n^2 = -Xu u - Xuu u^2 -> 1.0 m/s at 500 rpm, 1.5 m/s at 707.1 rpm
  const SurgeYawParams p;
  for (double u : {0.5, 1.0, 1.5, 2.0}) {
    const double n = std::sqrt((-p.Xu * u - p.Xuu * u * u) / (2.0 * p.Knn));
    EXPECT_NEAR(steadySurgeSpeed(p, n), u, 1e-9);
  }
  EXPECT_NEAR(steadySurgeSpeed(p, 500.0), 1.0, 1e-9);
  // and the simulation gets there
  const RunSummary r = runScenario(directScenario(500.0, 500.0, 0.0, 60.0));
  EXPECT_NEAR(r.vessels[0].final.u_mps, 1.0, 1e-6);
  EXPECT_NEAR(r.vessels[0].final.heading_deg, 0.0, 1e-9);
  EXPECT_NEAR(r.vessels[0].final.y_m, 0.0, 1e-9);
}

TEST(SurgeYaw, HullWithPropellersOffDriftsWithTheCurrent) {
  Scenario sc = directScenario(0.0, 0.0, 0.0, 100.0);
  sc.environment.current.manual_speed_mps = knotsToMps(2.0);
  sc.environment.current.manual_toward_rad = degToRad(90.0);
  sc.vessels[0].initial.heading_rad = degToRad(30.0);
  const RunSummary r = runScenario(sc);
  const Sample& f = r.vessels[0].final;
  EXPECT_NEAR(f.sog_mps, knotsToMps(2.0), 1e-12);
  EXPECT_NEAR(f.course_deg, 90.0, 1e-9);
  EXPECT_NEAR(f.y_m, knotsToMps(2.0) * 100.0, 1e-6);
  EXPECT_NEAR(f.x_m, 0.0, 1e-9);
  EXPECT_NEAR(f.u_mps, 0.0, 1e-12);  // no speed through the water
}

TEST(SurgeYaw, PositiveRudderTurnsToStarboard) {
  Scenario sc = directScenario(600.0, 600.0, 10.0, 5.0);
  sc.vessels[0].initial.u_mps = 1.2;
  const RunSummary r = runScenario(sc);
  EXPECT_GT(r.vessels[0].final.r_dps, 0.0);
  EXPECT_GT(r.vessels[0].final.heading_deg, 0.0);
  EXPECT_LT(r.vessels[0].final.heading_deg, 180.0);
  EXPECT_GT(r.vessels[0].final.y_m, 0.0);  // heading north, turning east
}

TEST(SurgeYaw, StrongerLeftPropellerTurnsToStarboard) {
  const RunSummary r = runScenario(directScenario(700.0, 400.0, 0.0, 5.0));
  EXPECT_GT(r.vessels[0].final.r_dps, 0.0);
  EXPECT_GT(r.vessels[0].final.y_m, 0.0);
  const RunSummary l = runScenario(directScenario(400.0, 700.0, 0.0, 5.0));
  EXPECT_LT(l.vessels[0].final.r_dps, 0.0);
  EXPECT_NEAR(l.vessels[0].final.r_dps, -r.vessels[0].final.r_dps, 1e-9);  // mirror symmetry
}

TEST(SurgeYaw, Rk4ErrorFallsWithTheFourthPowerOfTheStep) {
  // a turning manoeuvre with the actuators held: compare against a very fine step
  VesselParams p;
  VesselState s0;
  s0.nu_r.u = 0.8;
  s0.actuators = {degToRad(25.0), 800.0, 500.0};
  const VelocityNed current{0.3, -0.2};
  auto integrate = [&](double dt, double T) {
    VesselState s = s0;
    const int n = static_cast<int>(std::lround(T / dt));
    for (int i = 0; i < n; ++i) integrateVesselRk4(p, s, dt, [&](double, double) { return current; });
    return s;
  };
  const double T = 8.0;
  const VesselState ref = integrate(0.0005, T);
  auto err = [&](double dt) {
    const VesselState s = integrate(dt, T);
    return std::hypot(s.x_m - ref.x_m, s.y_m - ref.y_m) + std::abs(wrapPi(s.psi_rad - ref.psi_rad));
  };
  const double e1 = err(0.08), e2 = err(0.04), e3 = err(0.02);
  const double order1 = std::log2(e1 / e2), order2 = std::log2(e2 / e3);
  EXPECT_NEAR(order1, 4.0, 0.4) << e1 << " " << e2;
  EXPECT_NEAR(order2, 4.0, 0.4) << e2 << " " << e3;
}

Scenario autoFieldScenario(std::uint64_t seed) {
  Scenario sc = directScenario(600.0, 580.0, 3.0, 120.0);
  sc.seed = seed;
  sc.environment.current.manual = false;
  sc.environment.current.spacing_m = 200.0;
  sc.environment.current.origin_x_m = -400.0;
  sc.environment.current.origin_y_m = -700.0;
  sc.environment.current.speed = {0.0, knotsToMps(4.0), 0.0, 0.01, false};
  sc.environment.current.direction = {0.0, kTwoPi, 0.0, 0.01, true};
  sc.environment.wind.manual = false;
  sc.environment.wind.rows = 6;
  sc.environment.wind.cols = 9;
  sc.environment.wind.speed = {0.0, knotsToMps(30.0), 0.0, 0.1, false};
  sc.environment.wind.direction = {0.0, kTwoPi, 0.0, 0.01, true};
  sc.environment.waves.mode = WaveParams::Mode::kFromWind;
  return sc;
}

TEST(Determinism, SameScenarioAndSeedGiveABitIdenticalState) {
  const RunSummary a = runScenario(autoFieldScenario(5));
  const RunSummary b = runScenario(autoFieldScenario(5));
  EXPECT_EQ(a.state_hash, b.state_hash);
  EXPECT_EQ(a.vessels[0].final.x_m, b.vessels[0].final.x_m);
  EXPECT_EQ(a.vessels[0].final.pitch_deg, b.vessels[0].final.pitch_deg);
  const RunSummary c = runScenario(autoFieldScenario(6));
  EXPECT_NE(a.state_hash, c.state_hash);
  EXPECT_NE(a.vessels[0].final.x_m, c.vessels[0].final.x_m);
  EXPECT_NE(a.vessels[0].final.wave_amplitude_m, c.vessels[0].final.wave_amplitude_m);
}

TEST(Determinism, ACopiedRunContinuesIdentically) {
  ScenarioRun a(autoFieldScenario(9));
  for (int i = 0; i < 100; ++i) a.stepControlPeriod();
  ScenarioRun b(a);
  for (int i = 0; i < 100; ++i) {
    a.stepControlPeriod();
    b.stepControlPeriod();
  }
  EXPECT_EQ(stateHash(a.state()), stateHash(b.state()));
}

TEST(Vessels, SeveralVesselsMoveIndependently) {
  Scenario sc = directScenario(500.0, 500.0, 0.0, 30.0);
  VesselConfig second = sc.vessels[0];
  second.params.name = "second";
  second.initial = {100.0, 50.0, degToRad(90.0), 0.0};
  second.control.direct[0].command = {0.0, 707.1, 707.1};
  sc.vessels.push_back(second);
  const RunSummary r = runScenario(sc);
  ASSERT_EQ(r.vessels.size(), 2u);
  EXPECT_NEAR(r.vessels[0].final.y_m, 0.0, 1e-9);
  EXPECT_NEAR(r.vessels[1].final.x_m, 100.0, 1e-6);
  EXPECT_GT(r.vessels[1].final.y_m, 50.0 + 30.0);
  EXPECT_NEAR(r.vessels[1].final.u_mps, 1.5, 0.01);
}

TEST(Flowmeter, ReadsFasterWhenTheVesselIsFaster) {
  Scenario sc = directScenario(707.1, 707.1, 0.0, 60.0);
  sc.vessels[0].initial.u_mps = 1.5;
  ScenarioRun run(sc);
  int updates_fast = 0;
  double last = run.state().vessels[0].flow_next_s;
  while (!run.done()) {
    run.stepControlPeriod();
    if (run.state().vessels[0].flow_next_s != last) ++updates_fast;
    last = run.state().vessels[0].flow_next_s;
  }
  // 0.5 m per reading at 1.5 m/s: one reading every 1/3 s -> about 180 in 60 s
  EXPECT_NEAR(updates_fast, 180, 6);
  EXPECT_NEAR(run.state().vessels[0].uflow_mps, 1.5, 0.01);
}

}  // namespace
}  // namespace asvsim

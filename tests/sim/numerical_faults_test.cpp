// Numerical trouble at run time a NaN or an infinity in an
// actuator command is rejected in the step and logged once per burst; a model
// that blows up stops the run with a NumericalError naming vessel, time and
// field. Nothing non-finite reaches the samples.

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <string>

#include "asvsim/sim/runner.hpp"
#include "support/calm_sea.hpp"

namespace asvsim {
namespace {

constexpr double kNan = std::numeric_limits<double>::quiet_NaN();
constexpr double kInf = std::numeric_limits<double>::infinity();

bool finiteSample(const Sample& s) {
  for (double v : sampleValues(s)) {
    if (!std::isfinite(v)) return false;
  }
  return true;
}

std::vector<SimEvent> eventsOfKind(const std::vector<SimEvent>& events, const std::string& kind) {
  std::vector<SimEvent> out;
  for (const SimEvent& e : events) {
    if (e.kind == kind) out.push_back(e);
  }
  return out;
}

TEST(BadCommand, NanFromTheControllerIsRejectedAndTheLastValidCommandHeld) {
  Scenario sc = test::calmSea(8.0);
  sc.outputs.steady_fraction = 1.0;
  // 500 rpm, then a NaN burst 2..4 s, 500 rpm again, then an infinity burst from 6 s
  sc.vessels[0].control.direct = {{0.0, {0.0, 500.0, 500.0}},
                                  {2.0, {0.0, kNan, 500.0}},
                                  {4.0, {0.0, 500.0, 500.0}},
                                  {6.0, {kInf, 500.0, 500.0}}};
  bool all_finite = true;
  double nl_min = 1e9, nl_max = -1e9, rudder_max = 0.0;
  FunctionObserver cb([&](const ScenarioRun&, const StepOutputs& out) {
    for (const Sample& s : out.samples) {
      all_finite = all_finite && finiteSample(s);
      if (s.t_s > 0.5) {
        nl_min = std::min(nl_min, s.nl_rpm);
        nl_max = std::max(nl_max, s.nl_rpm);
        rudder_max = std::max(rudder_max, std::abs(s.rudder_deg));
      }
    }
  });
  const RunSummary r = runScenario(sc, {&cb});
  EXPECT_TRUE(all_finite);
  // the propeller never left 500 rpm and the rudder never moved
  EXPECT_DOUBLE_EQ(nl_min, 500.0);
  EXPECT_DOUBLE_EQ(nl_max, 500.0);
  EXPECT_EQ(rudder_max, 0.0);
  // one event per burst, not one per step
  const std::vector<SimEvent> bad = eventsOfKind(r.events, "bad_command");
  ASSERT_EQ(bad.size(), 2u);
  EXPECT_NEAR(bad[0].t_s, 2.0, 0.06);
  EXPECT_EQ(bad[0].other, "vessel 0 nL_rpm = nan (controller)");
  EXPECT_NEAR(bad[1].t_s, 6.0, 0.06);
  EXPECT_EQ(bad[1].other, "vessel 0 rudder_rad = inf (controller)");
  EXPECT_TRUE(std::isfinite(r.vessels[0].final.x_m));
  EXPECT_GT(r.vessels[0].final.x_m, 5.0);  // it kept going ahead under the held 500 rpm
}

TEST(BadCommand, NonFiniteOverrideWithNoValidCommandYetMeansMotorsStopped) {
  Scenario sc = test::calmSea(3.0);
  ScenarioRun run(sc);
  run.setCommandOverride(0, ActuatorCommand{0.1, -kInf, kNan});
  for (int i = 0; i < 20; ++i) run.stepControlPeriod();
  const VesselState& s = run.state().vessels[0];
  EXPECT_EQ(s.actuators.nL_rpm, 0.0);
  EXPECT_EQ(s.actuators.nR_rpm, 0.0);
  EXPECT_EQ(s.nu_r.u, 0.0);
  // the finite rudder of a bad command is not applied either: the whole command is rejected
  EXPECT_EQ(s.actuators.rudder_rad, 0.0);
  const std::vector<SimEvent> bad = eventsOfKind(run.state().events, "bad_command");
  ASSERT_EQ(bad.size(), 1u);
  EXPECT_EQ(bad[0].other, "vessel 0 nL_rpm = -inf, nR_rpm = nan (override)");
  EXPECT_EQ(run.state().bad_command_steps, 20u * 5u);
  EXPECT_TRUE(finiteSample(run.sample(0)));
}

TEST(BadCommand, ABurstEndsWithTheFirstValidCommand) {
  Scenario sc = test::calmSea(3.0);
  ScenarioRun run(sc);
  for (int burst = 0; burst < 3; ++burst) {
    run.setCommandOverride(0, ActuatorCommand{0.0, kNan, 0.0});
    run.stepControlPeriod();
    run.stepControlPeriod();
    run.setCommandOverride(0, ActuatorCommand{0.0, 300.0, 300.0});
    run.stepControlPeriod();
  }
  EXPECT_EQ(eventsOfKind(run.state().events, "bad_command").size(), 3u);
  EXPECT_DOUBLE_EQ(run.state().vessels[0].actuators.nL_rpm, 300.0);
}

// a light hull with strong linear drag: |Xu / m| dt = 100 at a 50 ms step, far
// outside RK4's stability region (|lambda dt| < 2.78)
Scenario unstableScenario() {
  Scenario sc = test::calmSea(20.0);
  sc.physics_step_s = 0.05;
  sc.control_period_s = 0.05;
  SurgeYawParams p;
  p.mass_kg = 0.2;
  p.Xu = -400.0;
  sc.vessels[0].params.dynamics = p;
  sc.vessels[0].initial.u_mps = 1.0;
  sc.vessels[0].control.direct = {{0.0, {0.0, 200.0, 200.0}}};
  return sc;
}

TEST(BlowUp, AnUnstableModelStopsTheRunNamingVesselTimeAndField) {
  const Scenario sc = unstableScenario();
  bool all_finite = true;
  FunctionObserver cb([&](const ScenarioRun&, const StepOutputs& out) {
    for (const Sample& s : out.samples) all_finite = all_finite && finiteSample(s);
  });
  try {
    runScenario(sc, {&cb});
    FAIL() << "expected a NumericalError";
  } catch (const NumericalError& e) {
    const std::string what = e.what();
    EXPECT_EQ(e.vessel(), 0u);
    EXPECT_GT(e.timeSeconds(), 0.0);
    EXPECT_LT(e.timeSeconds(), 2.0);  // it blows up within a few steps
    EXPECT_NE(what.find("vessel 0 (asv) at t = "), std::string::npos) << what;
    EXPECT_NE(what.find("blew up: u = "), std::string::npos) << what;
    EXPECT_NE(what.find("physics_step_s (0.05 s)"), std::string::npos) << what;
    EXPECT_EQ(what.find('\n'), std::string::npos);
  }
  // no sample written before the error carried a non-finite number
  EXPECT_TRUE(all_finite);
}

TEST(BlowUp, TheSameModelIsFineWithASmallEnoughStep) {
  Scenario sc = unstableScenario();
  sc.duration_s = 2.0;
  sc.physics_step_s = 0.0002;  // |lambda dt| = 0.4
  sc.control_period_s = 0.05;
  const RunSummary r = runScenario(sc);
  EXPECT_TRUE(finiteSample(r.vessels[0].final));
  EXPECT_GT(r.vessels[0].final.u_mps, 0.0);
}

TEST(BlowUp, AStateBeyondTheBoundIsCaughtEvenWhenFinite) {
  Scenario sc = test::calmSea(1.0);
  ScenarioRun run(sc);
  run.mutableState().vessels[0].nu_r.u = 2.0 * kBlowUpSpeedMps;
  EXPECT_THROW(run.stepControlPeriod(), NumericalError);
}

}  // namespace
}  // namespace asvsim

// The one controller factory (sim/controller_factory.hpp): each control mode
// gives its controller, and every navigation it makes (the scenario's, one
// taking a vessel over, a copy) checks a moveTo's waypoints against the
// model's land, as the scenario loader checks a mission.

#include <gtest/gtest.h>

#include <memory>
#include <stdexcept>

#include "asvsim/sim/controller_factory.hpp"
#include "asvsim/sim/runner.hpp"
#include "support/calm_sea.hpp"

namespace asvsim {
namespace {

// land: the square x in [100, 200], y in [-50, 50] of a 2 km sea
std::shared_ptr<const LandMap> islandMap() {
  const std::vector<std::vector<Vec2>> rings = {{{100, -50}, {200, -50}, {200, 50}, {100, 50}}};
  return std::make_shared<const LandMap>(makeMapFromRings(rings, Box2{-1000.0, -1000.0, 1000.0, 1000.0}));
}

SimModel islandModel(const Scenario& sc) {
  SimModel m = makeModel(sc);
  m.map = islandMap();
  return m;
}

MoveTo waypoint(double x_m, double y_m) {
  MoveTo m;
  m.wp2 = PointNed{x_m, y_m};
  return m;
}

TEST(ControllerFactory, EachModeGivesItsController) {
  Scenario sc = test::calmSea(10.0);
  const SimModel model = makeModel(sc);
  ControlConfig c;
  c.mode = ControlConfig::Mode::kAutopilot;
  EXPECT_NE(dynamic_cast<AutopilotController*>(makeController(c, model).get()), nullptr);
  c.mode = ControlConfig::Mode::kDirect;
  EXPECT_NE(dynamic_cast<DirectController*>(makeController(c, model).get()), nullptr);
  c.mode = ControlConfig::Mode::kNavigation;
  c.mission = {waypoint(50.0, 0.0)};
  const auto nav = makeController(c, model);
  const auto* n = dynamic_cast<const NavigationController*>(nav.get());
  ASSERT_NE(n, nullptr);
  EXPECT_EQ(n->pendingMoves(), 1u);  // the mission, waiting for the first update
}

TEST(ControllerFactory, TheNavigationRejectsAWaypointOnLandAndTakesOneOnWater) {
  const Scenario sc = test::calmSea(10.0);
  const SimModel model = islandModel(sc);
  ASSERT_TRUE(model.map->isLand({150.0, 0.0}));
  const std::unique_ptr<NavigationController> nav = makeNavigation(sc.vessels[0].control, model);
  EXPECT_EQ(nav->pendingMoves(), 0u);
  try {
    nav->send(waypoint(150.0, 0.0));
    FAIL() << "a waypoint on land was taken";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("land"), std::string::npos) << e.what();
  }
  EXPECT_NO_THROW(nav->send(waypoint(50.0, 0.0)));
  EXPECT_EQ(nav->pendingMoves(), 1u);
  // a mission with a waypoint on land is not made
  EXPECT_THROW(makeNavigation(sc.vessels[0].control, model, {waypoint(150.0, 10.0)}), std::invalid_argument);
}

TEST(ControllerFactory, ACopyKeepsTheLandCheckAfterTheModelIsGone) {
  std::unique_ptr<Controller> copy;
  {
    const Scenario sc = test::calmSea(10.0);
    const SimModel model = islandModel(sc);
    copy = makeNavigation(sc.vessels[0].control, model)->clone();
  }
  auto* nav = dynamic_cast<NavigationController*>(copy.get());
  ASSERT_NE(nav, nullptr);
  EXPECT_THROW(nav->send(waypoint(150.0, 0.0)), std::invalid_argument);
}

TEST(ControllerFactory, TheFactorysNavigationCommandsWhatTheRunnersDoes) {
  // the runner makes its controllers here: same construction, same numbers
  Scenario sc = test::calmSea(20.0);
  sc.vessels[0].control.mode = ControlConfig::Mode::kNavigation;
  sc.vessels[0].control.mission = {waypoint(60.0, 30.0)};
  ScenarioRun run(sc);
  const std::unique_ptr<Controller> own = makeController(sc.vessels[0].control, run.model());
  const double dt = nsToSeconds(run.model().control_period_ns);
  for (int i = 0; i < 50; ++i) {
    const ControllerInput in{run.timeSeconds(), dt, &run.model().vessels[0], &run.state().vessels[0]};
    const ActuatorCommand a = own->update(in);
    run.stepControlPeriod();
    EXPECT_EQ(a.rudder_rad, run.state().commands[0].rudder_rad) << i;
    EXPECT_EQ(a.nL_rpm, run.state().commands[0].nL_rpm) << i;
    EXPECT_EQ(a.nR_rpm, run.state().commands[0].nR_rpm) << i;
  }
}

}  // namespace
}  // namespace asvsim

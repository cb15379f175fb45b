// The reference avoidance in whole runs: the encounter library
// (scenarios/encounters/) with the avoidance on meets each boat without a
// collision, with the expected class, manoeuvre and compliance from the
// encounter metrics (the simulator's ground truth, summary.json's
// `encounters`); for contrast, the head-on and crossing runs without it end in
// a collision. With the avoidance off the navigation is the seed's: the same
// state hash whatever the sensors would show.

#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "asvsim/scenario/scenario.hpp"
#include "asvsim/sim/runner.hpp"

namespace asvsim {
namespace {

std::string library(const std::string& name) { return std::string(ASVSIM_SOURCE_DIR) + "/scenarios/encounters/" + name; }

RunSummary run(const std::string& name, bool avoidance) {
  const Scenario sc = loadScenario(library(name), {std::string("vessel.control.navigation.avoidance.enabled=") +
                                                   (avoidance ? "true" : "false")});
  return runScenario(sc);
}

const Encounter& only(const RunSummary& s) {
  EXPECT_TRUE(s.encounters.has_value());
  EXPECT_EQ(s.encounters->encounters.size(), 1u);
  return s.encounters->encounters.at(0);
}

bool reached(const RunSummary& s) {
  const auto& nav = s.vessels.at(0).navigation;
  return nav && !nav->legs.empty() && nav->legs.back().reached;
}

constexpr double kSafetyM = 10.0;  // the encounter metrics' default safety radius

TEST(AvoidanceRun, HeadOnTurnsToStarboardAndPassesClear) {
  const RunSummary on = run("head-on.yaml", true);
  const Encounter& e = only(on);
  EXPECT_EQ(e.at_detection.kind, EncounterClass::kHeadOn);
  EXPECT_TRUE(e.risk);
  EXPECT_EQ(e.turn, "starboard");
  EXPECT_FALSE(e.collision);
  EXPECT_GT(e.cpa_m, kSafetyM);
  EXPECT_EQ(e.violation, "");
  EXPECT_EQ(on.encounters->collisions, 0u);
  EXPECT_TRUE(reached(on));

  const RunSummary off = run("head-on.yaml", false);
  EXPECT_EQ(off.encounters->collisions, 1u);
  EXPECT_LT(only(off).cpa_m, kSafetyM);
}

TEST(AvoidanceRun, CrossingFromStarboardGivesWayAstern) {
  const RunSummary on = run("crossing-starboard.yaml", true);
  const Encounter& e = only(on);
  EXPECT_EQ(e.at_detection.kind, EncounterClass::kCrossingGiveWay);
  EXPECT_TRUE(e.manoeuvred);
  EXPECT_NE(e.turn, "port");
  EXPECT_FALSE(e.crossed_ahead);
  EXPECT_GT(e.cpa_m, kSafetyM);
  EXPECT_EQ(e.violation, "");
  EXPECT_TRUE(reached(on));

  const RunSummary off = run("crossing-starboard.yaml", false);
  EXPECT_EQ(off.encounters->collisions, 1u);
}

TEST(AvoidanceRun, CrossingFromPortStandsOnThenActsNotToPort) {
  const RunSummary on = run("crossing-port.yaml", true);
  const Encounter& e = only(on);
  EXPECT_EQ(e.at_detection.kind, EncounterClass::kCrossingStandOn);
  EXPECT_TRUE(e.manoeuvred);
  EXPECT_LE(e.range_at_manoeuvre_m, 50.0) << "rule 17: stand on until the rule-17 range";
  EXPECT_NE(e.turn, "port");
  EXPECT_GT(e.cpa_m, kSafetyM);
  EXPECT_EQ(e.violation, "");
  EXPECT_TRUE(reached(on));
}

TEST(AvoidanceRun, OvertakingPassesWithoutCollision) {
  const RunSummary on = run("overtaking.yaml", true);
  const Encounter& e = only(on);
  EXPECT_EQ(e.at_detection.kind, EncounterClass::kOvertaking);
  EXPECT_FALSE(e.collision);
  EXPECT_GT(e.cpa_m, kSafetyM);
  EXPECT_EQ(e.violation, "");
}

TEST(AvoidanceRun, OffIsTheNavigationWithoutSensorsBitForBit) {
  // the same run with the AIS receiver and laser removed: the avoidance off reads none of them,
  // so the vessel's track is the same; only the sensors' own state differs
  const Scenario with = loadScenario(library("head-on.yaml"), {"vessel.control.navigation.avoidance.enabled=false"});
  Scenario without = with;
  without.vessels.at(0).sensors = SensorSuiteParams{};
  const RunSummary a = runScenario(with), b = runScenario(without);
  EXPECT_EQ(a.vessels.at(0).final.x_m, b.vessels.at(0).final.x_m);
  EXPECT_EQ(a.vessels.at(0).final.y_m, b.vessels.at(0).final.y_m);
  EXPECT_EQ(a.vessels.at(0).final.heading_deg, b.vessels.at(0).final.heading_deg);
}

}  // namespace
}  // namespace asvsim

// The scenario writer: a scenario edited at run time saves as YAML that the
// loader reads back into the same world and environment.
#include "asvsim/scenario/scenario_writer.hpp"

#include <fstream>
#include <sstream>

#include <gtest/gtest.h>

#include "asvsim/core/units.hpp"
#include "asvsim/scenario/scenario.hpp"

namespace asvsim {
namespace {

std::string readText(const std::string& path) {
  std::ifstream in(path);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

TEST(ScenarioWriter, EditedWorldReadsBack) {
  const std::string path = std::string(ASVSIM_SOURCE_DIR) + "/scenarios/default.yaml";
  const Scenario base = loadScenario(path);
  ScenarioEdits e;
  e.environment = base.environment;
  BoatDef b;
  b.x_m = 120.5;
  b.y_m = -40.25;
  b.heading_rad = degToRad(75.0);
  b.speed_mps = 1.75;
  b.length_m = 11.0;
  b.width_m = 3.5;
  b.height_m = 1.4;
  b.draft_m = 0.7;
  e.boats.push_back(b);
  ShallowDef s;
  s.x_m = -60.0;
  s.y_m = 30.0;
  s.axis_rad = degToRad(30.0);
  s.length_m = 40.0;
  s.width_m = 12.0;
  s.depth_m = 0.8;
  e.shallows.push_back(s);
  e.environment.wind.manual = true;
  e.environment.wind.manual_speed_mps = knotsToMps(12.0);
  e.environment.wind.manual_toward_rad = degToRad(45.0);
  e.environment.current.manual = true;
  e.environment.current.manual_speed_mps = knotsToMps(1.5);
  e.environment.current.manual_toward_rad = degToRad(200.0);
  e.environment.waves.mode = WaveParams::Mode::kManual;
  e.environment.waves.amplitude_m = 0.4;
  e.environment.waves.period_s = 4.0;
  e.environment.waves.length_m = 25.0;
  e.environment.waves.toward_rad = degToRad(100.0);

  const std::string yaml = writeScenarioYaml(readText(path), e);
  const Scenario back = parseScenario(yaml, path);

  ASSERT_EQ(back.world.boats.size(), 1u);
  EXPECT_DOUBLE_EQ(back.world.boats[0].x_m, 120.5);
  EXPECT_DOUBLE_EQ(back.world.boats[0].y_m, -40.25);
  EXPECT_NEAR(back.world.boats[0].heading_rad, degToRad(75.0), 1e-12);
  EXPECT_DOUBLE_EQ(back.world.boats[0].speed_mps, 1.75);
  EXPECT_DOUBLE_EQ(back.world.boats[0].length_m, 11.0);
  EXPECT_DOUBLE_EQ(back.world.boats[0].draft_m, 0.7);
  ASSERT_EQ(back.world.shallows.size(), 1u);
  EXPECT_DOUBLE_EQ(back.world.shallows[0].x_m, -60.0);
  EXPECT_NEAR(back.world.shallows[0].axis_rad, degToRad(30.0), 1e-12);
  EXPECT_DOUBLE_EQ(back.world.shallows[0].depth_m, 0.8);
  EXPECT_TRUE(back.environment.wind.manual);
  EXPECT_NEAR(back.environment.wind.manual_speed_mps, knotsToMps(12.0), 1e-12);
  EXPECT_NEAR(back.environment.wind.manual_toward_rad, degToRad(45.0), 1e-12);
  EXPECT_TRUE(back.environment.current.manual);
  EXPECT_NEAR(back.environment.current.manual_toward_rad, degToRad(200.0), 1e-12);
  EXPECT_EQ(back.environment.waves.mode, WaveParams::Mode::kManual);
  EXPECT_DOUBLE_EQ(back.environment.waves.amplitude_m, 0.4);
  EXPECT_DOUBLE_EQ(back.environment.waves.length_m, 25.0);
  // the rest of the file is kept: the vessel, its control and the run
  EXPECT_EQ(back.name, base.name);
  EXPECT_DOUBLE_EQ(back.duration_s, base.duration_s);
  EXPECT_EQ(back.seed, base.seed);
  ASSERT_EQ(back.vessels.size(), 1u);
  EXPECT_EQ(back.vessels[0].control.mode, base.vessels[0].control.mode);
  EXPECT_DOUBLE_EQ(back.vessels[0].initial.heading_rad, base.vessels[0].initial.heading_rad);
}

TEST(ScenarioWriter, AutomaticModesReadBack) {
  ScenarioEdits e;
  e.environment.waves.mode = WaveParams::Mode::kFromWind;
  const std::string yaml = writeScenarioYaml("vessel: {name: a}\nworld: {map: none}\n", e);
  const Scenario back = parseScenario(yaml, "<test>");
  EXPECT_FALSE(back.environment.wind.manual);
  EXPECT_FALSE(back.environment.current.manual);
  EXPECT_EQ(back.environment.waves.mode, WaveParams::Mode::kFromWind);
  EXPECT_TRUE(back.world.boats.empty());
  EXPECT_EQ(back.world.map_source, "none");
}

TEST(ScenarioWriter, VesselStartsReplaceEachInitialMap) {
  // one vessel given by lat/lon: the saved start is in x/y (both would be an error)
  const std::string one = "world: {map: none}\norigin: {lat_deg: 43.5, lon_deg: 10.3}\n"
                          "vessel: {name: a, initial: {lat_deg: 43.5001, lon_deg: 10.3002, heading_deg: 10}}\n";
  ScenarioEdits e;
  e.vessel_starts.push_back({12.345678901234567, -7.25, degToRad(271.5), 1.4375});
  const Scenario back = parseScenario(writeScenarioYaml(one, e), "<test>");
  EXPECT_EQ(back.vessels[0].initial.x_m, 12.345678901234567);
  EXPECT_EQ(back.vessels[0].initial.y_m, -7.25);
  EXPECT_NEAR(back.vessels[0].initial.heading_rad, degToRad(271.5), 1e-12);
  EXPECT_EQ(back.vessels[0].initial.u_mps, 1.4375);
  // a list: each its own, in order; a count that does not match is refused
  const std::string two = "world: {map: none}\nvessels:\n  - {name: a}\n  - {name: b, initial: {x_m: 5}}\n";
  e.vessel_starts.push_back({-3.0, 4.0, 0.5, 0.0});
  const Scenario both = parseScenario(writeScenarioYaml(two, e), "<test>");
  EXPECT_EQ(both.vessels[0].initial.x_m, 12.345678901234567);
  EXPECT_EQ(both.vessels[1].initial.x_m, -3.0);
  EXPECT_EQ(both.vessels[1].initial.y_m, 4.0);
  EXPECT_EQ(both.vessels[1].params.name, "b");
  e.vessel_starts.pop_back();
  EXPECT_THROW(writeScenarioYaml(two, e), std::invalid_argument);
  // no starts: the file's initial is kept
  const Scenario kept = parseScenario(writeScenarioYaml(one, ScenarioEdits{}), "<test>");
  EXPECT_NEAR(kept.vessels[0].initial.heading_rad, degToRad(10.0), 1e-12);
}

TEST(ScenarioWriter, RejectsANonMap) { EXPECT_THROW(writeScenarioYaml("[1, 2]", {}), std::invalid_argument); }

}  // namespace
}  // namespace asvsim

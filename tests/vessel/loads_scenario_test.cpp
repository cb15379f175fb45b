// The scenario's `loads:` block of a vessel (docs/scenarios.md): off unless
// given, the preset's wind areas and the hull's drift rectangle unless
// overridden, out-of-range values refused at their key.

#include <gtest/gtest.h>

#include <string>

#include "asvsim/scenario/scenario.hpp"

namespace asvsim {
namespace {

Scenario withVessel(const std::string& vessel_yaml) {
  return parseScenario("name: loads\nduration_s: 10\nvessel:\n" + vessel_yaml, "loads.yaml");
}

TEST(LoadsScenario, LoadsAreOffUnlessTheScenarioGivesThem) {
  const Scenario s = withVessel("  model: fossen3dof\n");
  EXPECT_FALSE(s.vessels[0].params.loads.wind.enabled);
  EXPECT_FALSE(s.vessels[0].params.loads.wave_drift.enabled);
  EXPECT_FALSE(s.vessels[0].params.loads.any());
}

TEST(LoadsScenario, AWindBlockSwitchesTheWindOnWithThePresetsAreas) {
  const Scenario otter = withVessel("  model: fossen3dof\n  loads:\n    wind: {}\n");
  const WindLoadParams& w = otter.vessels[0].params.loads.wind;
  EXPECT_TRUE(w.enabled);
  EXPECT_EQ(w.frontal_area_m2, otterWindLoad().frontal_area_m2);
  EXPECT_EQ(w.lateral_area_m2, otterWindLoad().lateral_area_m2);
  EXPECT_FALSE(otter.vessels[0].params.loads.wave_drift.enabled);
  const Scenario hydronet = withVessel("  model: surge_yaw\n  loads:\n    wind: {cn: 0.15}\n");
  EXPECT_EQ(hydronet.vessels[0].params.loads.wind.lateral_area_m2, hydronetWindLoad().lateral_area_m2);
  EXPECT_EQ(hydronet.vessels[0].params.loads.wind.cn, 0.15);
  const Scenario off = withVessel("  model: fossen3dof\n  loads:\n    wind: {enabled: false}\n");
  EXPECT_FALSE(off.vessels[0].params.loads.wind.enabled);
}

TEST(LoadsScenario, EveryValueCanBeOverridden) {
  const Scenario s = withVessel(
      "  model: fossen3dof\n  hull: {length_m: 3, beam_m: 1.5, draft_m: 0.25}\n  loads:\n"
      "    wind: {frontal_area_m2: 0.5, lateral_area_m2: 1.2, length_m: 3.1, cx: 0.9, cy: 0.95, cn: 0.2,"
      " air_density_kgm3: 1.2}\n"
      "    wave_drift: {water_density_kgm3: 1000}\n");
  const HullLoadParams& l = s.vessels[0].params.loads;
  EXPECT_EQ(l.wind.frontal_area_m2, 0.5);
  EXPECT_EQ(l.wind.lateral_area_m2, 1.2);
  EXPECT_EQ(l.wind.length_m, 3.1);
  EXPECT_EQ(l.wind.cx, 0.9);
  EXPECT_EQ(l.wind.cy, 0.95);
  EXPECT_EQ(l.wind.cn, 0.2);
  EXPECT_EQ(l.wind.air_density_kgm3, 1.2);
  // the drift rectangle follows the hull unless given
  EXPECT_TRUE(l.wave_drift.enabled);
  EXPECT_EQ(l.wave_drift.length_m, 3.0);
  EXPECT_EQ(l.wave_drift.beam_m, 1.5);
  EXPECT_EQ(l.wave_drift.draft_m, 0.25);
  EXPECT_EQ(l.wave_drift.water_density_kgm3, 1000.0);
  const Scenario d = withVessel("  model: fossen3dof\n  loads:\n    wave_drift: {draft_m: 0.5, beam_m: 2}\n");
  EXPECT_EQ(d.vessels[0].params.loads.wave_drift.draft_m, 0.5);
  EXPECT_EQ(d.vessels[0].params.loads.wave_drift.beam_m, 2.0);
}

void expectRefused(const std::string& vessel_yaml, const std::string& key_path, const std::string& says) {
  try {
    withVessel(vessel_yaml);
    ADD_FAILURE() << "accepted: " << vessel_yaml;
  } catch (const ScenarioError& e) {
    EXPECT_EQ(e.keyPath(), key_path) << e.what();
    EXPECT_NE(std::string(e.what()).find(says), std::string::npos) << e.what();
    EXPECT_GT(e.line(), 0) << e.what();
  }
}

TEST(LoadsScenario, BadValuesAreRefusedAtTheirKey) {
  expectRefused("  loads:\n    wind: {cx: 3}\n", "vessel.loads.wind.cx", "3");
  expectRefused("  loads:\n    wind: {frontal_area_m2: -1}\n", "vessel.loads.wind.frontal_area_m2", "-1");
  expectRefused("  loads:\n    wind: {area_m2: 1}\n", "vessel.loads.wind.area_m2", "area_m2");
  expectRefused("  loads:\n    wave_drift: {water_density_kgm3: 10}\n", "vessel.loads.wave_drift.water_density_kgm3",
                "10");
  expectRefused("  loads:\n    current: {}\n", "vessel.loads.current", "current");
  expectRefused("  loads:\n    wind: yes\n", "vessel.loads.wind", "map");
}

}  // namespace
}  // namespace asvsim

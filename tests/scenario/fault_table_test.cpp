// The one fault-name table (kFaultKinds): every kind named once, and the
// scenario loader (hence the service's inject_fault) accepts exactly the
// words and keys the table gives.

#include <gtest/gtest.h>
#include <gmock/gmock.h>

#include <set>
#include <string>

#include "asvsim/scenario/scenario.hpp"
#include "asvsim/faults/faults.hpp"

namespace asvsim {
namespace {

using ::testing::HasSubstr;

// a vessel carrying every sensor a fault can name
Scenario everySensor() {
  return parseScenario(R"(
world: {map: none}
duration_s: 60
vessel: {sensors: {gps: {}, laser: {}, sonar: {}, compass: {}, depth: {}}}
)",
                       "test.yaml");
}

// a value each of a kind's own keys accepts
std::string valueOf(std::string_view key) {
  if (key == "propeller") return "left";
  if (key == "sensor") return "gps";
  if (key == "direction") return "both";
  if (key == "rpm") return "100";
  if (key == "angle_deg") return "5";
  return "2";  // std_m
}

TEST(FaultTable, EveryKindHasOneNameThatReadsBack) {
  std::set<std::string> names;
  for (const FaultKindInfo& k : kFaultKinds) {
    EXPECT_TRUE(names.insert(k.name).second) << k.name;
    EXPECT_EQ(faultKindName(k.kind), std::string(k.name));
    EXPECT_EQ(faultKindFromName(k.name), k.kind);
    EXPECT_EQ(&faultKindInfo(k.kind), &k);
  }
  EXPECT_FALSE(faultKindFromName("warp_core_breach"));
  for (const auto& [sensor, name] : kFaultSensors) EXPECT_EQ(faultSensorName(sensor), std::string(name));
}

TEST(FaultTable, TheLoaderTakesEveryKindWithAllItsKeys) {
  const Scenario sc = everySensor();
  for (const FaultKindInfo& k : kFaultKinds) {
    std::vector<std::pair<std::string, std::string>> fields = {{"kind", k.name}, {"t_s", "1"}, {"duration_s", "3"}};
    for (const std::string_view key : faultKeys(k.kind)) {
      if (key == "t_s" || key == "duration_s" || key == "kind" || key == "vessel") continue;
      fields.emplace_back(std::string(key), valueOf(key));
    }
    fields.emplace_back("vessel", "0");
    try {
      const FaultDef f = parseFault(sc, fields, "inject");
      EXPECT_EQ(f.kind, k.kind) << k.name;
      EXPECT_EQ(f.t_s, 1.0);
    } catch (const ScenarioError& e) {
      ADD_FAILURE() << k.name << ": " << e.what();
    }
  }
}

TEST(FaultTable, AnotherKindsKeyIsRefusedNamingTheKind) {
  const Scenario sc = everySensor();
  for (const FaultKindInfo& k : kFaultKinds) {
    // `sensor` belongs to the sensor faults only, `std_m` to gps_noise_burst only
    const std::string foreign = k.target == FaultTarget::kSensor ? "std_m" : "sensor";
    try {
      parseFault(sc, {{"kind", k.name}, {"t_s", "1"}, {foreign, valueOf(foreign)}}, "inject");
      ADD_FAILURE() << k.name << " took " << foreign;
    } catch (const ScenarioError& e) {
      EXPECT_THAT(e.what(), HasSubstr(std::string("for kind ") + k.name)) << e.what();
    }
  }
}

TEST(FaultTable, AnUnknownKindListsTheTable) {
  try {
    parseFault(everySensor(), {{"kind", "warp_core_breach"}, {"t_s", "1"}}, "inject");
    FAIL() << "accepted";
  } catch (const ScenarioError& e) {
    std::string expected = "expected ";
    for (std::size_t i = 0; i < std::size(kFaultKinds); ++i) {
      if (i) expected += i + 1 == std::size(kFaultKinds) ? " or " : ", ";
      expected += kFaultKinds[i].name;
    }
    EXPECT_THAT(e.what(), HasSubstr(expected + ", found"));
    EXPECT_EQ(e.keyPath(), "fault.kind");
  }
}

}  // namespace
}  // namespace asvsim

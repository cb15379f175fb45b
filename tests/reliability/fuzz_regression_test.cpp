// Inputs the fuzzers (fuzz/, docs/reliability.md) found that broke a loader,
// kept as regression tests: each must now fail with the loader's own error.

#include <gtest/gtest.h>

#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <string>

#include "asvsim/io/can/can_codec.hpp"
#include "asvsim/scenario/scenario.hpp"
#include "asvsim/world/land_map.hpp"

namespace asvsim {
namespace {

TEST(FuzzRegression, CanLayoutWithANullComplexKeyIsACanConfigError) {
  // "?\n:" is a map whose one key is null: the key check used to throw yaml-cpp's BadConversion
  try {
    can::parseCanLayout("?\n:", "layout.yaml");
    FAIL() << "expected a CanConfigError";
  } catch (const can::CanConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("layout.yaml:"), std::string::npos) << e.what();
  }
  EXPECT_THROW(can::parseCanLayout("can:\n  ? [a, b]\n  : 1\n", "layout.yaml"), can::CanConfigError);
}

TEST(FuzzRegression, AGeoJsonPositionFarOutsideTheMapIsRefusedNotAHang) {
  // one stray vertex at lon 84 in a Livorno map made the coast index span a
  // continent: 1.6e9 blocks allocated, minutes of work
  const std::filesystem::path file =
      std::filesystem::temp_directory_path() / ("asvsim_fuzz_regression_" + std::to_string(::getpid()) + ".geojson");
  {
    std::ofstream out(file);
    out << R"({"type":"FeatureCollection","bbox":[10.2,43.45,10.4,43.65],"features":[{"type":"Feature",
      "geometry":{"type":"Polygon","coordinates":[[[10.30,43.55],[10.31,43.55],[84.22,43.56],[10.30,43.55]]]}}]})";
  }
  try {
    loadGeoJsonMap(file);
    FAIL() << "expected a MapLoadError";
  } catch (const MapLoadError& e) {
    EXPECT_NE(std::string(e.what()).find("is a position far outside the map?"), std::string::npos) << e.what();
  }
  std::filesystem::remove(file);
}

TEST(FuzzRegression, YamlThatSentYamlCppsLoadAllIntoAnEndlessLoopIsAScenarioError) {
  // yaml-cpp 0.7's LoadAll never returned on these (upstream #1319): it kept
  // allocating null documents. The loader now asks for at most two documents.
  std::ifstream in(std::string(ASVSIM_SOURCE_DIR) + "/fuzz/regressions/yaml_cpp_runaway.yaml", std::ios::binary);
  ASSERT_TRUE(in) << "fuzz/regressions/yaml_cpp_runaway.yaml";
  const std::string found((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  for (const std::string& text : {found, std::string(",\n"), std::string("[:"), std::string("{:"), std::string("a: [")}) {
    try {
      (void)parseScenario(text, "fuzz.yaml");
      ADD_FAILURE() << "expected a ScenarioError for " << text.substr(0, 40);
    } catch (const ScenarioError& e) {
      EXPECT_NE(std::string(e.what()).find("fuzz.yaml:"), std::string::npos) << e.what();
    }
  }
  // two documents are still told apart from one, and named where the second starts
  try {
    (void)parseScenario("name: a\n---\nname: b\n", "two.yaml");
    ADD_FAILURE() << "expected a ScenarioError";
  } catch (const ScenarioError& e) {
    EXPECT_NE(std::string(e.what()).find("found a second one here"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace asvsim

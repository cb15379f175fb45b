// The scenario loader (scenario/scenario.hpp) on arbitrary YAML text: it must
// return a validated scenario or throw ScenarioError, nothing else, and never
// crash. The first line may carry --set overrides ("#set a.b=1;c=2").

#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <string>
#include <vector>

#include "asvsim/scenario/scenario.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  std::string text(reinterpret_cast<const char*>(data), size);
  std::vector<std::string> overrides;
  if (text.rfind("#set ", 0) == 0) {
    const std::size_t eol = text.find('\n');
    const std::string sets = text.substr(5, eol == std::string::npos ? std::string::npos : eol - 5);
    std::size_t from = 0;
    while (from <= sets.size() && overrides.size() < 8) {
      const std::size_t semi = sets.find(';', from);
      overrides.push_back(sets.substr(from, semi == std::string::npos ? std::string::npos : semi - from));
      if (semi == std::string::npos) break;
      from = semi + 1;
    }
  }
  try {
    // a scenario names its map; keep the fuzzer off the file system but for the shipped maps
    const asvsim::Scenario s = asvsim::parseScenario(text, "/nonexistent/fuzz.yaml", overrides);
    (void)s;
  } catch (const asvsim::ScenarioError&) {
    // the one expected failure
  } catch (const std::exception& e) {
    std::fprintf(stderr, "unexpected exception: %s\n", e.what());
    std::abort();
  }
  return 0;
}

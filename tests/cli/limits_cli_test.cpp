// The scenario limits from the command line: `asvsim run`, `serve` and
// `batch` refuse a scenario beyond a limit with its located message and exit 2
// before any output (run directory, CSV) exists; a run at the vessel limit
// fits in the default 1024 file descriptors (docs/scenarios.md, "Limits").

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string>

#include "asvsim/scenario/limits.hpp"
#include "support/process_support.hpp"

namespace {

namespace fs = std::filesystem;
using asvsim::testing::CliResult;
using asvsim::testing::runCli;

fs::path limitsDir(const std::string& name) { return asvsim::testing::freshTestDir("limits_cli_test", name); }

void writeFile(const fs::path& p, const std::string& text) {
  std::ofstream out(p, std::ios::binary);
  out << text;
}

fs::path boatsScenario(const fs::path& dir, std::size_t n) {
  std::string s = "duration_s: 1\nworld:\n  map: none\n  boats:\n";
  for (std::size_t i = 0; i < n; ++i) s += "    - {x_m: " + std::to_string(100 + i) + ", y_m: 1000, length_m: 5, width_m: 2}\n";
  s += "vessel: {name: a}\n";
  const fs::path p = dir / "boats.yaml";
  writeFile(p, s);
  return p;
}

fs::path vesselsScenario(const fs::path& dir, std::size_t n) {
  std::string s = "duration_s: 0.5\nworld: {map: none}\noutputs: {track_plot: false}\nvessels:\n";
  for (std::size_t i = 0; i < n; ++i) s += "  - {name: v" + std::to_string(i) + ", initial: {x_m: " + std::to_string(10 * i) + ", y_m: 0}}\n";
  const fs::path p = dir / "vessels.yaml";
  writeFile(p, s);
  return p;
}

void expectRefused(const CliResult& r, const std::string& message, const fs::path& output) {
  EXPECT_EQ(r.exit_code, 2) << r.err;
  EXPECT_NE(r.err.find(message), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(output)) << output << " was created";
}

TEST(LimitsCli, TooManyBoatsRefusedByRunServeAndBatch) {
  const fs::path dir = limitsDir("boats");
  const fs::path scenario = boatsScenario(dir, 12000);
  const std::string message = scenario.string() + ":5:5: world.boats: 12000 boats, at most 10000";
  expectRefused(runCli("run " + scenario.string() + " --quiet --out " + (dir / "out").string(), dir), message, dir / "out");
  expectRefused(runCli("serve " + scenario.string() + " --clock fast --duration 1 --run-dir " + (dir / "run").string(), dir),
                message, dir / "run");
  expectRefused(runCli("batch " + scenario.string() + " --seeds 1..2 --quiet --out " + (dir / "batch").string(), dir),
                message, dir / "batch");
}

TEST(LimitsCli, TooManyVesselsRefusedBeforeAnyFile) {
  const fs::path dir = limitsDir("vessels");
  const fs::path scenario = vesselsScenario(dir, 2000);
  expectRefused(runCli("run " + scenario.string() + " --quiet --out " + (dir / "out").string(), dir),
                scenario.string() + ":5:3: vessels: 2000 vessels, at most 100", dir / "out");
}

TEST(LimitsCli, AnOverrideBeyondALimitIsRefusedToo) {
  const fs::path dir = limitsDir("override");
  const fs::path scenario = boatsScenario(dir, 1);
  const CliResult r = runCli("run " + scenario.string() + " --quiet --out " + (dir / "out").string() +
                                 " --set vessels.99999999999999999999.name=x",
                             dir);
  expectRefused(r, "vessels: expected a list to address element 99999999999999999999 of, found nothing", dir / "out");
}

TEST(LimitsCli, AFiftyMegabyteScenarioIsRefused) {
  const fs::path dir = limitsDir("big");
  const fs::path p = dir / "big.yaml";
  {
    std::ofstream out(p, std::ios::binary);
    out << "duration_s: 1\nworld:\n  map: none\n  boats:\n";
    const std::string line = "    - {x_m: 100, y_m: 1000, length_m: 5, width_m: 2}\n";
    for (std::size_t written = 0; written < 50u * 1000 * 1000; written += line.size()) out << line;
  }
  expectRefused(runCli("run " + p.string() + " --quiet --out " + (dir / "out").string(), dir),
                "expected a scenario file of at most 8388608 bytes (8 MiB), found 5000", dir / "out");
  fs::remove(p);
}

TEST(LimitsCli, AtTheVesselLimitARunFitsInTheDefaultDescriptors) {
  // one time series per vessel, all open for the run: 100 of them in `ulimit -n 1024`
  const fs::path dir = limitsDir("fds");
  const fs::path scenario = vesselsScenario(dir, asvsim::kMaxVessels);
  const fs::path err = dir / "stderr.txt";
  const std::string cmd = "ulimit -n 1024 && " + std::string(ASVSIM_CLI) + " run " + scenario.string() +
                          " --quiet --out " + (dir / "out").string() + " 2>" + err.string();
  const int status = std::system(cmd.c_str());
  ASSERT_TRUE(WIFEXITED(status));
  EXPECT_EQ(WEXITSTATUS(status), 0) << asvsim::testing::slurp(err);
  EXPECT_TRUE(fs::exists(dir / "out" / "timeseries.csv"));
  EXPECT_TRUE(fs::exists(dir / "out" / ("timeseries_99_v99.csv")));
}

}  // namespace

// `asvsim serve` as a user runs it: a shipped scenario file, the command
// line's checks, a served run that ends by itself with its summary.

#include <gtest/gtest.h>

#include <cstdlib>

#include "service_test_support.hpp"

namespace asvsim::testing {
namespace {

int runCli(const std::string& args, const fs::path& err) {
  const std::string cmd = std::string(ASVSIM_CLI) + " " + args + " 2>" + err.string() + " >/dev/null";
  const int status = std::system(cmd.c_str());
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

std::string scenario(const std::string& rel) { return std::string(ASVSIM_SOURCE_DIR) + "/scenarios/" + rel; }

TEST(ServeCli, NonLoopbackTcpNeedsBindAny) {
  TempDir tmp("cli_any");
  const fs::path err = tmp.path / "err.txt";
  EXPECT_EQ(runCli("serve " + scenario("validation/4.1-autopilot.yaml") + " --listen tcp:0.0.0.0:0 --run-dir " +
                       (tmp.path / "run").string(),
                   err),
            2);
  EXPECT_NE(slurp(err).find("--bind-any"), std::string::npos) << slurp(err);
  EXPECT_EQ(runCli("serve " + scenario("validation/4.1-autopilot.yaml") + " --listen udp:1234", err), 2);
  EXPECT_NE(slurp(err).find("unix:PATH or tcp:HOST:PORT"), std::string::npos) << slurp(err);
}

TEST(ServeCli, FastRunOfAShippedScenarioEndsWithItsSummary) {
  TempDir tmp("cli_fast");
  const fs::path err = tmp.path / "err.txt";
  const fs::path run = tmp.path / "run";
  ASSERT_EQ(runCli("serve " + scenario("validation/4.1-autopilot.yaml") +
                       " --clock fast --duration 30 --max-wall 60 --run-dir " + run.string(),
                   err),
            0)
      << slurp(err);
  const json sum = json::parse(slurp(run / "summary.json"));
  EXPECT_EQ(sum["reason"], "duration");
  EXPECT_EQ(sum["control_periods"], 600);
  // nobody connected: the scenario's own autopilot drove (seed 4.1: 1.5 m/s north)
  EXPECT_NEAR(sum["vessels"][0]["final"]["u_mps"].get<double>(), 1.5, 0.05);
  EXPECT_NE(slurp(err).find("stopped (duration)"), std::string::npos) << slurp(err);
  EXPECT_TRUE(fs::exists(run / "timeseries.csv"));
  EXPECT_FALSE(fs::exists(run / "asvsim.sock"));
}

}  // namespace
}  // namespace asvsim::testing

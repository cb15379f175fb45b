// `asvsim batch` and `asvsim merge` as a cluster user runs them: results that
// do not depend on the number of jobs or shards, resume after an interrupt
// without losing or redoing rows, failing runs reported in their row.

#include <gtest/gtest.h>

#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <thread>

#include <nlohmann/json.hpp>

#include "support/process_support.hpp"

namespace {

namespace fs = std::filesystem;
using asvsim::testing::cliExitCode;
using asvsim::testing::slurp;

fs::path dir(const std::string& name) { return asvsim::testing::freshTestDir("batch_test", name); }

const std::string kScenario = std::string(ASVSIM_SOURCE_DIR) + "/scenarios/campaign-harbour.yaml";
// a short campaign: 6 seeds of 60 s
const std::string kCampaign = "batch " + kScenario + " --seeds 1..6 --set duration_s=60 --quiet";

int lineCount(const std::string& text) {
  int n = 0;
  for (char c : text) n += c == '\n';
  return n;
}

TEST(Batch, ResultsDoNotDependOnTheNumberOfJobs) {
  const fs::path a = dir("jobs1"), b = dir("jobs2");
  ASSERT_EQ(cliExitCode(kCampaign + " --jobs 1 --out " + a.string(), a / "err"), 0) << slurp(a / "err");
  ASSERT_EQ(cliExitCode(kCampaign + " --jobs 2 --out " + b.string(), b / "err"), 0) << slurp(b / "err");
  const std::string ra = slurp(a / "results.csv");
  EXPECT_EQ(lineCount(ra), 7);  // header + 6 runs
  EXPECT_EQ(ra, slurp(b / "results.csv"));
  EXPECT_EQ(slurp(a / "summary.json"), slurp(b / "summary.json"));
  EXPECT_TRUE(fs::exists(a / "tracks.png"));
  const auto j = nlohmann::json::parse(slurp(a / "summary.json"));
  EXPECT_EQ(j["runs"].get<int>(), 6);
  EXPECT_EQ(j["by_status"]["ok"].get<int>(), 6);
  EXPECT_EQ(j["metrics"]["path_length_m"]["count"].get<int>(), 6);
  EXPECT_GT(j["metrics"]["path_length_m"]["mean"].get<double>(), 40.0);  // 60 s at up to 1.5 m/s
}

TEST(Batch, MergedShardsEqualTheWholeCampaign) {
  const fs::path whole = dir("whole");
  ASSERT_EQ(cliExitCode(kCampaign + " --jobs 2 --out " + whole.string(), whole / "err"), 0) << slurp(whole / "err");
  std::string shard_dirs;
  for (int i = 0; i < 3; ++i) {
    const fs::path s = dir("shard" + std::to_string(i));
    ASSERT_EQ(cliExitCode(kCampaign + " --jobs 1 --shard " + std::to_string(i) + "/3 --out " + s.string(), s / "err"), 0);
    EXPECT_EQ(lineCount(slurp(s / "results.csv")), 3);  // header + runs i and i + 3
    shard_dirs.append(" ").append(s.string());
  }
  const fs::path merged = dir("merged");
  ASSERT_EQ(cliExitCode("merge" + shard_dirs + " --out " + merged.string(), merged / "err"), 0) << slurp(merged / "err");
  EXPECT_EQ(slurp(merged / "results.csv"), slurp(whole / "results.csv"));
  EXPECT_EQ(slurp(merged / "summary.json"), slurp(whole / "summary.json"));
}

TEST(Batch, InterruptedCampaignResumesWithoutRedoingOrLosingRows) {
  const fs::path whole = dir("ref");
  ASSERT_EQ(cliExitCode(kCampaign + " --jobs 2 --out " + whole.string(), whole / "err"), 0);

  // start the same campaign with one job and longer runs' worth of work queued, stop it with SIGINT
  const fs::path out = dir("interrupted");
  const pid_t pid = fork();
  ASSERT_GE(pid, 0);
  if (pid == 0) {
    const std::string err = (out / "err").string();
    freopen(err.c_str(), "w", stderr);
    execl(ASVSIM_CLI, ASVSIM_CLI, "batch", kScenario.c_str(), "--seeds", "1..6", "--set", "duration_s=60", "--quiet",
          "--jobs", "1", "--out", out.c_str(), static_cast<char*>(nullptr));
    _exit(127);
  }
  // wait until at least one run is in the journal, then interrupt
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(60);
  while (std::chrono::steady_clock::now() < deadline && lineCount(slurp(out / "results.partial.csv")) < 2) {
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  kill(pid, SIGINT);
  int status = 0;
  waitpid(pid, &status, 0);
  ASSERT_TRUE(WIFEXITED(status));
  const int code = WEXITSTATUS(status);
  const int kept = lineCount(slurp(out / "results.csv")) - 1;
  if (code == 0) {
    GTEST_SKIP() << "the campaign finished before the interrupt arrived";
  }
  EXPECT_EQ(code, 130) << slurp(out / "err");
  EXPECT_GE(kept, 1);
  EXPECT_LT(kept, 6);
  // every kept row is exactly the row of the uninterrupted campaign
  const std::string ref = slurp(whole / "results.csv");
  std::istringstream rows(slurp(out / "results.csv"));
  std::string line;
  std::getline(rows, line);
  while (std::getline(rows, line)) EXPECT_NE(ref.find(line + "\n"), std::string::npos) << line;

  // a torn last line (a crash in the middle of a write) is dropped, not misread
  { std::ofstream(out / "results.partial.csv", std::ios::app) << "5,6,ok,,60,0,1"; }
  ASSERT_EQ(cliExitCode(kCampaign + " --jobs 2 --resume --out " + out.string() + " --quiet", out / "err2"), 0) << slurp(out / "err2");
  EXPECT_EQ(slurp(out / "results.csv"), ref);
}

TEST(Batch, AFailingRunIsReportedInItsRowAndTheCampaignGoesOn) {
  const fs::path out = dir("failing");
  ASSERT_EQ(cliExitCode("batch " + kScenario +
                    " --seeds 1..2 --set duration_s=20 --sweep environment.current.speed_kn=1,9 --jobs 2 --quiet --out " +
                    out.string(),
                out / "err"),
            0)
      << slurp(out / "err");
  const std::string csv = slurp(out / "results.csv");
  EXPECT_EQ(lineCount(csv), 5);
  std::istringstream in(csv);
  std::string header, line;
  std::getline(in, header);
  EXPECT_EQ(header.substr(0, 46), "run,seed,environment.current.speed_kn,status,e");
  int ok = 0, failed = 0;
  while (std::getline(in, line)) {
    if (line.find(",1,ok,") != std::string::npos) ++ok;
    if (line.find(",9,error,") != std::string::npos) {
      ++failed;
      EXPECT_NE(line.find("environment.current.speed_kn: expected a number in [0, 4], found 9"), std::string::npos) << line;
    }
  }
  EXPECT_EQ(ok, 2);
  EXPECT_EQ(failed, 2);
}

TEST(Batch, BadArgumentsAreRejected) {
  const fs::path out = dir("badargs");
  EXPECT_EQ(cliExitCode("batch " + kScenario + " --seeds 5..1 --out " + out.string(), out / "err"), 2);
  EXPECT_NE(slurp(out / "err").find("--seeds"), std::string::npos);
  EXPECT_EQ(cliExitCode("batch " + kScenario + " --shard 3/3 --out " + out.string(), out / "err"), 2);
  EXPECT_EQ(cliExitCode("batch " + kScenario + " --sweep nokey --out " + out.string(), out / "err"), 2);
}

}  // namespace

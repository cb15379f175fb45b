// `asvsim run` when things go wrong: a model that blows up exits 1 with one
// line; SIGINT/SIGTERM write the results so far and say so; SIGKILL at any
// moment leaves recordings whose every complete line parses; the results
// reader of `asvsim merge` takes a file cut at any byte; scenario keys cannot
// send outputs outside the output directory.

#include <gtest/gtest.h>

#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <random>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include <nlohmann/json.hpp>

#include "support/process_support.hpp"

namespace {

namespace fs = std::filesystem;
using asvsim::testing::CliResult;
using asvsim::testing::runCli;
using asvsim::testing::slurp;

fs::path reliabilityDir(const std::string& name) { return asvsim::testing::freshTestDir("reliability_test", name); }

void writeTextFile(const fs::path& p, const std::string& text) {
  std::ofstream out(p, std::ios::binary);
  out << text;
}

// starts `asvsim run` in the background; stderr to dir/stderr.txt
pid_t spawnRun(const fs::path& scenario, const fs::path& out, const std::vector<std::string>& extra = {}) {
  const pid_t pid = ::fork();
  if (pid == 0) {
    const std::string err = (out / "stderr.txt").string();
    std::freopen(err.c_str(), "w", stderr);
    std::vector<std::string> args{ASVSIM_CLI, "run", scenario.string(), "--quiet", "--out", out.string()};
    args.insert(args.end(), extra.begin(), extra.end());
    std::vector<char*> argv;
    for (std::string& a : args) argv.push_back(a.data());
    argv.push_back(nullptr);
    ::execv(ASVSIM_CLI, argv.data());
    ::_exit(127);
  }
  return pid;
}

int waitExit(pid_t pid, int* signal_out = nullptr) {
  int status = 0;
  ::waitpid(pid, &status, 0);
  if (signal_out) *signal_out = WIFSIGNALED(status) ? WTERMSIG(status) : 0;
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

// waits until the file has at least `bytes` bytes of complete lines (or 30 s
// pass); a time series being written is longer than that, its padding is zeros
void waitForBytes(const fs::path& p, std::uintmax_t bytes) {
  for (int i = 0; i < 3000; ++i) {
    std::error_code ec;
    if (fs::exists(p, ec) && asvsim::testing::completeRows(slurp(p)).size() >= bytes) return;
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
}

// a long run on open sea with the laser: the recordings grow steadily
fs::path longScenario(const fs::path& dir) {
  const fs::path p = dir / "long.yaml";
  writeTextFile(p, R"(name: long
duration_s: 1000000
world: {map: none}
vessel:
  sensors: {laser: {preset: seed}}
  control: {mode: direct, rudder_deg: 5, nL_rpm: 600, nR_rpm: 600}
outputs: {track_plot: false}
)");
  return p;
}

std::vector<std::string> splitLines(const std::string& text, bool* last_complete) {
  std::vector<std::string> lines;
  std::size_t pos = 0;
  while (pos < text.size()) {
    const std::size_t nl = text.find('\n', pos);
    if (nl == std::string::npos) {
      lines.push_back(text.substr(pos));
      *last_complete = false;
      return lines;
    }
    lines.push_back(text.substr(pos, nl - pos));
    pos = nl + 1;
  }
  *last_complete = true;
  return lines;
}

// every complete row of a time series has the header's number of numbers;
// a file left by a kill is read as every reader reads it (its completeRows)
void expectCompleteCsvRowsParse(const std::string& text, std::size_t* rows_out = nullptr, double* last_t = nullptr) {
  bool last_complete = true;
  const std::vector<std::string> lines = splitLines(asvsim::testing::completeRows(text), &last_complete);
  ASSERT_FALSE(lines.empty());
  const std::size_t columns = static_cast<std::size_t>(std::count(lines[0].begin(), lines[0].end(), ',')) + 1;
  ASSERT_EQ(columns, 25u);
  const std::size_t complete = last_complete ? lines.size() : lines.size() - 1;
  for (std::size_t i = 1; i < complete; ++i) {
    std::istringstream ss(lines[i]);
    std::string cell;
    std::size_t n = 0;
    while (std::getline(ss, cell, ',')) {
      char* end = nullptr;
      const double v = std::strtod(cell.c_str(), &end);
      ASSERT_TRUE(end != cell.c_str() && *end == '\0' && std::isfinite(v)) << "row " << i << ": " << lines[i];
      if (n == 0 && last_t) *last_t = v;
      ++n;
    }
    ASSERT_EQ(n, columns) << "row " << i << ": " << lines[i];
  }
  if (rows_out) *rows_out = complete - 1;
}

void expectCompleteJsonLinesParse(const std::string& text, std::size_t* lines_out) {
  bool last_complete = true;
  const std::vector<std::string> lines = splitLines(text, &last_complete);
  const std::size_t complete = last_complete ? lines.size() : lines.size() - 1;
  for (std::size_t i = 0; i < complete; ++i) {
    const nlohmann::json j = nlohmann::json::parse(lines[i], nullptr, false);
    ASSERT_FALSE(j.is_discarded()) << "line " << i;
    ASSERT_EQ(j["ranges_mm"].size(), 1081u);
  }
  *lines_out = complete;
}

TEST(RunReliability, AModelThatBlowsUpExits1WithOneLineNamingVesselTimeAndField) {
  const fs::path dir = reliabilityDir("blowup");
  writeTextFile(dir / "unstable.yaml", R"(physics_step_s: 0.05
world: {map: none}
vessel:
  coefficients: {mass_kg: 0.2, Xu: -400}
  initial: {speed_mps: 1}
  control: {mode: direct, nL_rpm: 200, nR_rpm: 200}
)");
  const CliResult r = runCli("run " + (dir / "unstable.yaml").string() + " --quiet --out " + (dir / "out").string(), dir);
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
  EXPECT_NE(r.err.find("asvsim: error: vessel 0 (asv) at t = "), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("the state blew up: u = "), std::string::npos) << r.err;
  // what was written before the blow-up is whole and finite
  expectCompleteCsvRowsParse(slurp(dir / "out" / "timeseries.csv"));
}

TEST(RunReliability, SigtermAndSigintWriteTheResultsSoFarAndSayInterrupted) {
  for (const int sig : {SIGTERM, SIGINT}) {
    const fs::path dir = reliabilityDir("interrupt_" + std::to_string(sig));
    const fs::path out = dir / "out";
    fs::create_directories(out);
    const pid_t pid = spawnRun(longScenario(dir), out, {"--record", "laser"});
    waitForBytes(out / "timeseries.csv", 20000);
    ASSERT_EQ(::kill(pid, sig), 0);
    EXPECT_EQ(waitExit(pid), 130) << slurp(out / "stderr.txt");
    EXPECT_NE(slurp(out / "stderr.txt").find("interrupted at t = "), std::string::npos);
    const nlohmann::json summary = nlohmann::json::parse(slurp(out / "summary.json"));
    EXPECT_TRUE(summary["interrupted"].get<bool>());
    const double t_end = summary["duration_s"].get<double>();
    EXPECT_GT(t_end, 0.0);
    EXPECT_LT(t_end, 1e6);
    // every row is there, up to the time the summary gives, and none is cut
    const std::string csv = slurp(out / "timeseries.csv");
    ASSERT_FALSE(csv.empty());
    EXPECT_EQ(csv.back(), '\n');
    std::size_t rows = 0;
    double last_t = -1.0;
    expectCompleteCsvRowsParse(csv, &rows, &last_t);
    EXPECT_DOUBLE_EQ(last_t, t_end);
    EXPECT_EQ(rows, static_cast<std::size_t>(std::llround(t_end / 0.05)) + 1);
    const std::string laser = slurp(out / "laser.jsonl");
    EXPECT_EQ(laser.back(), '\n');
    std::size_t scans = 0;
    expectCompleteJsonLinesParse(laser, &scans);
    EXPECT_EQ(scans, summary["vessels"][0]["sensors"]["laser_scans"].get<std::size_t>());
  }
}

TEST(RunReliability, SigkillAtRandomTimesLeavesEveryCompleteLineReadable) {
  std::mt19937 rng(12345);
  std::uniform_int_distribution<int> delay_ms(150, 1200);
  for (int iteration = 0; iteration < 4; ++iteration) {
    const fs::path dir = reliabilityDir("kill_" + std::to_string(iteration));
    const fs::path out = dir / "out";
    fs::create_directories(out);
    const pid_t pid = spawnRun(longScenario(dir), out, {"--record", "laser"});
    waitForBytes(out / "timeseries.csv", 200);
    std::this_thread::sleep_for(std::chrono::milliseconds(delay_ms(rng)));
    ASSERT_EQ(::kill(pid, SIGKILL), 0);
    int sig = 0;
    waitExit(pid, &sig);
    ASSERT_EQ(sig, SIGKILL);
    std::size_t rows = 0, scans = 0;
    expectCompleteCsvRowsParse(slurp(out / "timeseries.csv"), &rows);
    expectCompleteJsonLinesParse(slurp(out / "laser.jsonl"), &scans);
    EXPECT_GT(rows, 10u) << "iteration " << iteration;
    // rows reach the file as they are made: the laser (4 Hz) has one scan per 5 rows
    EXPECT_NEAR(static_cast<double>(scans), static_cast<double>(rows) / 5.0, 3.0);
    EXPECT_FALSE(fs::exists(out / "summary.json"));
  }
}

TEST(MergeReliability, AResultsFileCutAtAnyByteIsReadUpToItsLastCompleteRow) {
  const std::string text =
      "run,seed,status,t_wp_s,label\n"
      "0,1,ok,12.5,\"a, quoted\"\n"
      "1,2,failed,,plain\n"
      "2,3,ok,9.25,\"say \"\"hi\"\"\"\n";
  const fs::path dir = reliabilityDir("merge_cut");
  std::vector<std::size_t> line_ends;
  for (std::size_t i = 0; i < text.size(); ++i) {
    if (text[i] == '\n') line_ends.push_back(i + 1);
  }
  for (std::size_t cut = 0; cut <= text.size(); ++cut) {
    const fs::path shard = dir / "shard";
    fs::remove_all(shard);
    fs::create_directories(shard);
    writeTextFile(shard / "results.partial.csv", text.substr(0, cut));
    const CliResult r = runCli("merge " + shard.string() + " --out " + (dir / "merged").string(), dir);
    if (cut < line_ends[0]) {
      EXPECT_EQ(r.exit_code, 2) << "cut at " << cut << ": " << r.err;  // no header yet: a clear error
      EXPECT_NE(r.err.find("no header line"), std::string::npos) << r.err;
      continue;
    }
    ASSERT_EQ(r.exit_code, 0) << "cut at " << cut << ": " << r.err;
    std::size_t complete_rows = 0;
    for (std::size_t k = 1; k < line_ends.size(); ++k) complete_rows += line_ends[k] <= cut ? 1 : 0;
    const std::string merged = slurp(dir / "merged" / "results.csv");
    EXPECT_EQ(static_cast<std::size_t>(std::count(merged.begin(), merged.end(), '\n')), complete_rows + 1)
        << "cut at " << cut;
  }
}

TEST(MergeReliability, ADamagedRowIsDroppedNotACrash) {
  const fs::path dir = reliabilityDir("merge_damaged");
  fs::create_directories(dir / "shard");
  writeTextFile(dir / "shard" / "results.csv", "run,seed,status\n0,1,ok\nx,2,ok\n,3,ok\n-1,4,ok\n5,5,ok\n");
  const CliResult r = runCli("merge " + (dir / "shard").string() + " --out " + (dir / "merged").string(), dir);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(slurp(dir / "merged" / "results.csv"), "run,seed,status\n0,1,ok\n5,5,ok\n");
}

TEST(OutputsConfinement, NoScenarioKeyNamesAnOutputPath) {
  const fs::path dir = reliabilityDir("confine");
  writeTextFile(dir / "s.yaml", "duration_s: 1\nworld: {map: none}\nvessel: {}\n");
  for (const char* set : {"outputs.x=../../etc", "outputs.dir=/tmp/elsewhere", "outputs.path=../x",
                                 "outputs.timeseries=../../etc/passwd", "out=/tmp/x", "outputs.record=[../x]"}) {
    const CliResult r = runCli("run " + (dir / "s.yaml").string() + " --quiet --set " + std::string(set) + " --out " +
                                   (dir / "out").string(),
                               dir);
    EXPECT_EQ(r.exit_code, 2) << set << ": " << r.err;
    EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << set << ": " << r.err;
  }
  EXPECT_FALSE(fs::exists(dir / "out"));
}

TEST(OutputsConfinement, VesselNamesCannotLeadOutOfTheOutputDirectory) {
  // a vessel's name is part of its time series' file name: names with path separators are refused
  const fs::path dir = reliabilityDir("confine_names");
  fs::create_directories(dir / "out" / "timeseries_1_x");  // a first path component that exists
  writeTextFile(dir / "s.yaml", R"(duration_s: 1
world: {map: none}
vessels:
  - {name: a}
  - {name: "x/../../escaped"}
outputs: {track_plot: false}
)");
  const CliResult r = runCli("run " + (dir / "s.yaml").string() + " --quiet --out " + (dir / "out").string(), dir);
  EXPECT_EQ(r.exit_code, 2) << r.err;
  EXPECT_NE(r.err.find("vessels.1.name: expected a name without '/'"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(dir / "escaped.csv"));
  EXPECT_FALSE(fs::exists(dir / "out" / "timeseries.csv"));
}

}  // namespace

// `asvsim batch`: a thread pool over the runs of this shard; every finished
// run's row goes at once to results.partial.csv (so Ctrl-C, a crash or a kill
// loses no finished run, and --resume picks up from it); at the end the rows
// are sorted into results.csv with summary.json and tracks.png.
// `asvsim merge`: joins the results of shards into one campaign.

#include "batch.hpp"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <charconv>
#include <csignal>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <mutex>
#include <string_view>
#include <thread>

#include "asvsim/batch/campaign.hpp"
#include "asvsim/io/mapped_file.hpp"
#include "asvsim/io/recorder.hpp"
#include "asvsim/io/track_plot.hpp"
#include "asvsim/scenario/scenario.hpp"
#include "asvsim/sim/runner.hpp"

namespace asvsim::cli {
namespace {

namespace fs = std::filesystem;

constexpr int kExitRuntime = 1;
constexpr int kExitBadInput = 2;
constexpr int kExitInterrupted = 130;

struct BatchArgs {
  std::string scenario;
  std::string seeds = "1..10";
  int jobs = 0;
  std::string shard = "0/1";
  std::vector<std::string> overrides;
  std::vector<std::string> sweeps;
  std::string out;
  bool resume = false;
  bool quiet = false;
} g_batch;

struct MergeArgs {
  std::vector<std::string> dirs;
  std::string out;
} g_merge;

std::atomic<bool> g_stop{false};

extern "C" void onSignal(int) { g_stop.store(true); }

/// Rows of a results file (results.csv or results.partial.csv); a last line
/// cut short by a crash (no newline, or the wrong number of fields) is dropped,
/// and so is zero padding after the last line (completeLines: what a crash of
/// the machine can leave, and the padding of a killed MappedAppendFile).
bool readResults(const fs::path& file, std::vector<std::string>& header, std::vector<std::vector<std::string>>& rows,
                 std::string& error) {
  std::ifstream in(file, std::ios::binary);
  if (!in) return false;
  const std::string raw((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  const std::string_view text = completeLines(raw);
  std::size_t pos = 0;
  bool first = true;
  while (pos < text.size()) {
    const std::size_t nl = text.find('\n', pos);
    if (nl == std::string::npos) break;  // an incomplete last record
    const std::string line(text.substr(pos, nl - pos));
    pos = nl + 1;
    std::vector<std::string> fields = parseCsvLine(line);
    if (first) {
      header = std::move(fields);
      first = false;
      continue;
    }
    if (fields.size() != header.size()) continue;
    // a damaged line whose run number does not read is dropped like a cut one
    unsigned long long run = 0;
    const std::string& f0 = fields.front();
    const auto [end, ec] = std::from_chars(f0.data(), f0.data() + f0.size(), run);
    if (f0.empty() || ec != std::errc() || end != f0.data() + f0.size()) continue;
    rows.push_back(std::move(fields));
  }
  if (first) {
    error = file.string() + ": no header line";
    return false;
  }
  return true;
}

void sortByRun(std::vector<std::vector<std::string>>& rows) {
  std::sort(rows.begin(), rows.end(), [](const auto& a, const auto& b) { return std::stoull(a[0]) < std::stoull(b[0]); });
}

void writeResults(const fs::path& dir, const std::vector<std::string>& header, std::vector<std::vector<std::string>> rows) {
  sortByRun(rows);
  std::string text = csvLine(header) + "\n";
  for (const auto& r : rows) text += csvLine(r) + "\n";
  writeFileAtomically((dir / "results.csv").string(), text);
  writeFileAtomically((dir / "summary.json").string(), campaignSummaryJson(header, rows));
}

void progress(std::size_t done, std::size_t total, double elapsed_s, std::size_t failed) {
  const int width = 30;
  const int filled = total ? static_cast<int>(width * done / total) : width;
  const double rate = elapsed_s > 0 ? static_cast<double>(done) / elapsed_s : 0.0;
  const double eta = rate > 0 ? static_cast<double>(total - done) / rate : 0.0;
  std::fprintf(stderr, "\r[%s%s] %zu/%zu runs  %.1f runs/s  ETA %.0f s%s   ", std::string(filled, '#').c_str(),
               std::string(width - filled, '.').c_str(), done, total, rate, eta,
               failed ? ("  (" + std::to_string(failed) + " failed)").c_str() : "");
  std::fflush(stderr);
}

}  // namespace

CLI::App* addBatchCommand(CLI::App& app) {
  CLI::App* b = app.add_subcommand("batch", "Run a scenario once per seed (and per swept value) on a thread pool");
  b->add_option("scenario", g_batch.scenario, "Scenario file (YAML)")->required();
  b->add_option("--seeds", g_batch.seeds, "Seeds A..B (inclusive)")->capture_default_str();
  b->add_option("--jobs,-j", g_batch.jobs, "Worker threads (default: the number of cores)");
  b->add_option("--shard", g_batch.shard, "Run only every N-th run, starting at i: i/N")->capture_default_str();
  b->add_option("--set", g_batch.overrides, "Override a scenario key for every run: key.path=value (repeatable)");
  b->add_option("--sweep", g_batch.sweeps, "Sweep a key over values: key.path=v1,v2,... (repeatable: all combinations)");
  b->add_option("--out,-o", g_batch.out, "Output directory")->required();
  b->add_flag("--resume", g_batch.resume, "Skip the runs already in DIR/results.partial.csv");
  b->add_flag("--quiet,-q", g_batch.quiet, "No progress bar");
  return b;
}

int runBatchCommand() {
  CampaignSpec spec;
  spec.scenario_path = g_batch.scenario;
  spec.overrides = g_batch.overrides;
  try {
    parseSeeds(g_batch.seeds, spec.seed_first, spec.seed_last);
    parseShard(g_batch.shard, spec.shard_index, spec.shard_count);
    for (const std::string& s : g_batch.sweeps) spec.sweeps.push_back(parseSweep(s));
  } catch (const std::invalid_argument& e) {
    std::fprintf(stderr, "asvsim: error: %s\n", e.what());
    return kExitBadInput;
  }
  if (g_batch.jobs < 0 || g_batch.jobs > 1024) {
    std::fprintf(stderr, "asvsim: error: --jobs: expected 1..1024, found %d\n", g_batch.jobs);
    return kExitBadInput;
  }
  const unsigned jobs = g_batch.jobs > 0 ? static_cast<unsigned>(g_batch.jobs) : std::max(1u, std::thread::hardware_concurrency());

  // the base scenario fixes the table's columns; a broken base is bad input
  TableShape shape;
  Scenario base;
  try {
    shape = tableShape(spec);
    base = loadScenario(spec.scenario_path, [&] {
      auto o = spec.overrides;
      o.push_back("seed=" + std::to_string(spec.seed_first));
      return o;
    }());
  } catch (const ScenarioError& e) {
    std::fprintf(stderr, "asvsim: error: %s\n", e.what());
    return kExitBadInput;
  }
  const std::vector<std::string> header = resultColumns(shape);

  const fs::path out(g_batch.out);
  std::error_code ec;
  fs::create_directories(out, ec);
  if (ec) {
    std::fprintf(stderr, "asvsim: error: %s: cannot create output directory: %s\n", out.c_str(), ec.message().c_str());
    return kExitRuntime;
  }

  // rows already done (resume), then the journal of this process's rows
  const fs::path journal = out / "results.partial.csv";
  std::vector<std::vector<std::string>> rows;
  if (g_batch.resume) {
    std::vector<std::string> old_header;
    std::string err;
    if (readResults(journal, old_header, rows, err) && old_header != header) {
      std::fprintf(stderr, "asvsim: error: %s: its columns differ from this campaign's: not the same campaign\n", journal.c_str());
      return kExitBadInput;
    }
  }
  std::map<std::uint64_t, bool> done_runs;
  for (const auto& r : rows) done_runs[std::stoull(r[0])] = true;
  {
    // rewrite the journal with the complete rows only (drops a torn last line)
    std::string text = csvLine(header) + "\n";
    for (const auto& r : rows) text += csvLine(r) + "\n";
    writeFileAtomically(journal.string(), text);
  }
  std::FILE* journal_file = std::fopen(journal.c_str(), "ab");
  if (!journal_file) {
    std::fprintf(stderr, "asvsim: error: %s: cannot open\n", journal.c_str());
    return kExitRuntime;
  }

  std::vector<RunSpec> todo;
  std::size_t total = 0;
  for (RunSpec& r : shardRuns(spec)) {
    ++total;
    if (!done_runs.count(r.index)) todo.push_back(std::move(r));
  }

  std::signal(SIGINT, onSignal);
  std::signal(SIGTERM, onSignal);

  const std::size_t status_col = 2 + shape.sweep_keys.size();  // after run, seed and the swept keys
  std::mutex mutex;
  std::atomic<std::size_t> next{0};
  std::size_t finished = total - todo.size(), failed = 0;
  std::vector<std::vector<Vec2>> tracks;
  const auto start = std::chrono::steady_clock::now();
  auto last_print = start - std::chrono::seconds(1);

  auto worker = [&] {
    while (!g_stop.load()) {
      const std::size_t k = next.fetch_add(1);
      if (k >= todo.size()) return;
      std::vector<Vec2> track;
      const auto row = runCampaignRun(spec, shape, todo[k], &g_stop, &track);
      if (!row) return;  // interrupted: the run is not finished, so it has no row
      std::lock_guard<std::mutex> lock(mutex);
      const std::string line = csvLine(*row) + "\n";
      // one whole line per write, flushed: a kill loses no finished run
      std::fwrite(line.data(), 1, line.size(), journal_file);
      std::fflush(journal_file);
      rows.push_back(*row);
      if ((*row)[status_col] != "ok") ++failed;
      if (tracks.size() < 2000) tracks.push_back(std::move(track));
      ++finished;
      const auto now = std::chrono::steady_clock::now();
      if (!g_batch.quiet && now - last_print > std::chrono::milliseconds(200)) {
        last_print = now;
        progress(finished, total, std::chrono::duration<double>(now - start).count(), failed);
      }
    }
  };
  std::vector<std::thread> pool;
  for (unsigned i = 0; i < std::min<std::size_t>(jobs, std::max<std::size_t>(todo.size(), 1)); ++i) pool.emplace_back(worker);
  for (auto& t : pool) t.join();
  std::fclose(journal_file);
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  if (!g_batch.quiet) {
    progress(finished, total, wall, failed);
    std::fprintf(stderr, "\n");
  }

  try {
    writeResults(out, header, rows);
    // the tracks of the runs over the map (the base scenario's world)
    if (!tracks.empty()) {
      ScenarioRun base_run(base);
      TrackPlotInput plot;
      plot.model = &base_run.model();
      plot.state = &base_run.state();
      plot.tracks = tracks;
      writeTrackPlot((out / "tracks.png").string(), plot);
    }
  } catch (const std::exception& e) {
    std::fprintf(stderr, "asvsim: error: %s\n", e.what());
    return kExitRuntime;
  }
  if (g_stop.load()) {
    std::fprintf(stderr, "asvsim: interrupted: %zu of %zu runs finished and kept in %s; --resume continues\n", finished,
                 total, out.c_str());
    return kExitInterrupted;
  }
  if (!g_batch.quiet) {
    std::fprintf(stderr, "asvsim: %zu runs (%zu failed) in %.1f s with %u jobs, results in %s\n", todo.size(), failed, wall,
                 jobs, out.c_str());
  }
  return 0;
}

CLI::App* addMergeCommand(CLI::App& app) {
  CLI::App* m = app.add_subcommand("merge", "Join the results of campaign shards (asvsim batch --shard i/N)");
  m->add_option("dirs", g_merge.dirs, "Shard output directories")->required()->expected(1, -1);
  m->add_option("--out,-o", g_merge.out, "Output directory for the merged results")->required();
  return m;
}

int runMergeCommand() {
  std::vector<std::string> header;
  std::map<std::uint64_t, std::vector<std::string>> by_run;
  for (const std::string& d : g_merge.dirs) {
    std::vector<std::string> h;
    std::vector<std::vector<std::string>> rows;
    std::string err;
    // a shard that finished has results.csv; one that was cut short has only its journal
    fs::path file = fs::path(d) / "results.csv";
    if (!fs::exists(file)) file = fs::path(d) / "results.partial.csv";
    if (!readResults(file, h, rows, err)) {
      std::fprintf(stderr, "asvsim: error: %s\n", err.empty() ? (file.string() + ": cannot read").c_str() : err.c_str());
      return kExitBadInput;
    }
    if (header.empty()) header = h;
    if (h != header) {
      std::fprintf(stderr, "asvsim: error: %s: its columns differ from %s/results.csv: not the same campaign\n", file.c_str(),
                   g_merge.dirs.front().c_str());
      return kExitBadInput;
    }
    for (auto& r : rows) {
      const std::uint64_t run = std::stoull(r[0]);
      auto it = by_run.find(run);
      if (it != by_run.end() && it->second != r) {
        std::fprintf(stderr, "asvsim: error: run %llu appears twice with different results (%s)\n",
                     static_cast<unsigned long long>(run), file.c_str());
        return kExitBadInput;
      }
      by_run[run] = std::move(r);
    }
  }
  std::vector<std::vector<std::string>> rows;
  for (auto& [run, r] : by_run) rows.push_back(std::move(r));
  try {
    fs::create_directories(g_merge.out);
    writeResults(g_merge.out, header, rows);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "asvsim: error: %s\n", e.what());
    return kExitRuntime;
  }
  std::fprintf(stderr, "asvsim: merged %zu runs from %zu directories into %s\n", rows.size(), g_merge.dirs.size(),
               g_merge.out.c_str());
  return 0;
}

}  // namespace asvsim::cli

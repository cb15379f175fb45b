// asvsim: the command-line front end. A thin client of the core and io
// libraries: it parses arguments, loads the scenario, runs it and writes results.
//
// Exit codes: 0 success, 1 run-time failure (e.g. an output cannot be written),
// 2 bad input (command line or scenario).

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>

#include "asvsim/io/recorder.hpp"
#include "asvsim/io/sensor_recorder.hpp"
#include "asvsim/io/track_plot.hpp"
#include "asvsim/scenario/scenario.hpp"
#include "asvsim/sim/runner.hpp"
#include "asvsim/version.hpp"
#include "batch.hpp"
#include "serve.hpp"

namespace {

constexpr int kExitRuntime = 1;
constexpr int kExitBadInput = 2;

struct RunArgs {
  std::string scenario;
  std::string out = "out";
  std::vector<std::string> overrides;
  std::vector<std::string> record;  ///< laser, sonar
  bool quiet = false;
};

std::string timeseriesName(std::size_t vessel, const std::string& name) {
  if (vessel == 0) return "timeseries.csv";
  return "timeseries_" + std::to_string(vessel) + "_" + name + ".csv";
}

int runCommand(const RunArgs& args) {
  asvsim::Scenario scenario;
  try {
    scenario = asvsim::loadScenario(args.scenario, args.overrides);
  } catch (const asvsim::ScenarioError& e) {
    std::fprintf(stderr, "asvsim: error: %s\n", e.what());
    return kExitBadInput;
  }
  for (const std::string& r : args.record) {
    if (r == "laser") {
      scenario.outputs.record_laser = true;
    } else if (r == "sonar") {
      scenario.outputs.record_sonar = true;
    } else {
      std::fprintf(stderr, "asvsim: error: --record %s: expected laser or sonar\n", r.c_str());
      return kExitBadInput;
    }
  }

  namespace fs = std::filesystem;
  std::error_code ec;
  fs::create_directories(args.out, ec);
  if (ec) {
    std::fprintf(stderr, "asvsim: error: %s: cannot create output directory: %s\n", args.out.c_str(), ec.message().c_str());
    return kExitRuntime;
  }

  try {
    std::vector<std::unique_ptr<asvsim::CsvTimeseriesWriter>> writers;
    if (scenario.outputs.timeseries) {
      for (std::size_t i = 0; i < scenario.vessels.size(); ++i) {
        const std::string path = (fs::path(args.out) / timeseriesName(i, scenario.vessels[i].params.name)).string();
        writers.push_back(std::make_unique<asvsim::CsvTimeseriesWriter>(path));
      }
    }

    std::unique_ptr<asvsim::JsonLinesWriter> laser_out, sonar_out;
    if (scenario.outputs.record_laser) laser_out = std::make_unique<asvsim::JsonLinesWriter>((fs::path(args.out) / "laser.jsonl").string());
    if (scenario.outputs.record_sonar) sonar_out = std::make_unique<asvsim::JsonLinesWriter>((fs::path(args.out) / "sonar.jsonl").string());

    // the track for the plot: one point a second
    std::vector<std::vector<asvsim::Vec2>> tracks(scenario.vessels.size());

    // a progress line on stderr once the run has lasted a second, refreshed twice a second
    double last_track_t = 0.0;
    const auto start = std::chrono::steady_clock::now();
    auto last_print = start;
    bool printed = false;
    asvsim::RunCallbacks callbacks;
    callbacks.on_sample = [&](std::size_t i, const asvsim::Sample& s) {
      if (!writers.empty()) writers[i]->write(s);
      if (tracks[i].empty() || s.t_s - last_track_t >= 1.0 - 1e-9 || i != 0) {
        if (i == 0) last_track_t = s.t_s;
        if (tracks[i].empty() || tracks[i].back().x != s.x_m || tracks[i].back().y != s.y_m) tracks[i].push_back({s.x_m, s.y_m});
      }
    };
    auto vesselName = [&](std::size_t i) { return scenario.vessels[i].params.name; };
    if (laser_out) {
      callbacks.on_laser = [&](std::size_t i, const asvsim::LaserScan& scan) {
        laser_out->writeLine(asvsim::laserScanJson(vesselName(i), scan));
      };
    }
    if (sonar_out) {
      callbacks.on_sonar_ping = [&](std::size_t i, double t_s, const asvsim::SonarPing& ping) {
        sonar_out->writeLine(asvsim::sonarPingJson(vesselName(i), t_s, ping));
      };
      callbacks.on_sonar_sweep = [&](std::size_t i, double t_s, const std::vector<std::uint8_t>& m) {
        if (scenario.vessels[i].sensors.sonar) sonar_out->writeLine(asvsim::sonarSweepJson(vesselName(i), t_s, *scenario.vessels[i].sensors.sonar, m));
      };
    }
    if (!args.quiet) {
      callbacks.on_progress = [&](double t_s, double duration_s) {
        const auto now = std::chrono::steady_clock::now();
        const double wall = std::chrono::duration<double>(now - start).count();
        if (wall < 1.0 || std::chrono::duration<double>(now - last_print).count() < 0.5) return;
        last_print = now;
        printed = true;
        const double pct = duration_s > 0 ? 100.0 * t_s / duration_s : 100.0;
        const double eta = t_s > 0 ? wall * (duration_s - t_s) / t_s : 0.0;
        std::fprintf(stderr, "\rasvsim: %5.1f%%  t=%.0f/%.0f s  %.0fx real time  eta %.1f s   ", pct, t_s, duration_s,
                     t_s / wall, eta);
        std::fflush(stderr);
      };
    }

    if (scenario.outputs.track_plot) {
      callbacks.on_finish = [&](const asvsim::ScenarioRun& run) {
        asvsim::TrackPlotInput plot;
        plot.model = &run.model();
        plot.state = &run.state();
        plot.tracks = tracks;
        for (const asvsim::VesselConfig& v : scenario.vessels) {
          std::vector<asvsim::Vec2> goals;
          for (const asvsim::MoveTo& m : v.control.mission) {
            const asvsim::PointNed p = asvsim::resolveWaypoint(m.wp2, &run.model().georef);
            goals.push_back({p.x_m, p.y_m});
          }
          plot.waypoints.push_back(std::move(goals));
        }
        asvsim::writeTrackPlot((fs::path(args.out) / "track.png").string(), plot);
      };
    }

    const asvsim::RunSummary summary = asvsim::runScenario(scenario, callbacks);
    for (auto& w : writers) w->flush();
    if (laser_out) laser_out->flush();
    if (sonar_out) sonar_out->flush();
    if (printed) std::fprintf(stderr, "\n");
    if (scenario.outputs.summary) {
      asvsim::writeFileAtomically((fs::path(args.out) / "summary.json").string(), asvsim::summaryToJson(summary));
    }
    if (!args.quiet) {
      std::fprintf(stderr, "asvsim: %s: %.0f s simulated in %.3f s (%.0fx real time), results in %s\n",
                   scenario.name.c_str(), summary.duration_s, summary.wall_s, summary.realtime_factor, args.out.c_str());
    }
  } catch (const std::exception& e) {
    std::fprintf(stderr, "asvsim: error: %s\n", e.what());
    return kExitRuntime;
  }
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"asvsim: a simulator for small autonomous surface vehicles"};
  app.set_version_flag("--version", std::string("asvsim ") + asvsim::versionString());
  app.require_subcommand(1);

  RunArgs run_args;
  CLI::App* run = app.add_subcommand("run", "Run a scenario headless, as fast as the CPU allows");
  run->add_option("scenario", run_args.scenario, "Scenario file (YAML)")->required();
  run->add_option("--out,-o", run_args.out, "Output directory (created if missing)")->capture_default_str();
  run->add_option("--set", run_args.overrides, "Override a scenario key: key.path=value (repeatable)")
      ->type_name("KEY=VALUE")
      ->allow_extra_args(false);
  run->add_option("--record", run_args.record, "Record range sensors: laser, sonar (comma-separated or repeated)")
      ->delimiter(',')
      ->type_name("laser,sonar");
  run->add_flag("--quiet,-q", run_args.quiet, "No progress or closing line on stderr");

  CLI::App* serve = asvsim::cli::addServeCommand(app);
  CLI::App* batch = asvsim::cli::addBatchCommand(app);
  CLI::App* merge = asvsim::cli::addMergeCommand(app);

  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    const int rc = app.exit(e);
    return rc == 0 ? 0 : kExitBadInput;
  }
  if (run->parsed()) return runCommand(run_args);
  if (serve->parsed()) return asvsim::cli::runServeCommand(argc, argv);
  if (batch->parsed()) return asvsim::cli::runBatchCommand();
  if (merge->parsed()) return asvsim::cli::runMergeCommand();
  return kExitBadInput;
}

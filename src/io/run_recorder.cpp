#include "asvsim/io/run_recorder.hpp"

#include <filesystem>

#include "asvsim/io/track_plot.hpp"
#include "asvsim/navigation/mission.hpp"
#include "asvsim/sim/runner.hpp"

namespace asvsim {
namespace {

std::string inDir(const std::string& dir, const std::string& name) {
  return (std::filesystem::path(dir) / name).string();
}

}  // namespace

std::string timeseriesFileName(std::size_t vessel, const std::string& vessel_name) {
  if (vessel == 0) return "timeseries.csv";
  return "timeseries_" + std::to_string(vessel) + "_" + vessel_name + ".csv";
}

RunRecorder::RunRecorder(const Scenario& scenario, const std::string& dir)
    : scenario_(scenario), dir_(dir), tracks_(scenario.vessels.size()) {
  if (scenario.outputs.timeseries) {
    std::vector<VesselParams> vessels;
    for (const VesselConfig& v : scenario.vessels) vessels.push_back(v.params);
    const unsigned groups = sampleGroupsOf(vessels);
    for (std::size_t i = 0; i < scenario.vessels.size(); ++i) {
      csv_.push_back(std::make_unique<CsvTimeseriesWriter>(
          inDir(dir, timeseriesFileName(i, scenario.vessels[i].params.name)), MappedAppendFile::kDefaultChunkBytes, groups));
    }
  }
  if (scenario.outputs.record_laser) laser_ = std::make_unique<JsonLinesWriter>(inDir(dir, "laser.jsonl"));
  if (scenario.outputs.record_sonar) sonar_ = std::make_unique<JsonLinesWriter>(inDir(dir, "sonar.jsonl"));
}

void RunRecorder::onOutputs(const ScenarioRun& /*run*/, const StepOutputs& out) {
  for (std::size_t i = 0; i < out.samples.size(); ++i) {
    const Sample& s = out.samples[i];
    if (!csv_.empty()) csv_[i]->write(s);
    // the plot's track: one point a second of the first vessel's clock, every period for the others
    std::vector<Vec2>& track = tracks_[i];
    if (track.empty() || s.t_s - last_track_t_ >= 1.0 - 1e-9 || i != 0) {
      if (i == 0) last_track_t_ = s.t_s;
      if (track.empty() || track.back().x != s.x_m || track.back().y != s.y_m) track.push_back({s.x_m, s.y_m});
    }
  }
  const auto name = [&](std::size_t v) -> const std::string& { return scenario_.vessels[v].params.name; };
  // vessel by vessel, each in the order its sensors took the readings (pings, then the sweeps they completed)
  for (std::size_t v = 0; v < scenario_.vessels.size(); ++v) {
    if (laser_) {
      for (const LaserScanRecord& r : out.sensors.laser_scans)
        if (r.vessel == v) laser_->writeLine(laserScanJson(name(v), r.scan));
    }
    if (sonar_) {
      for (const SonarPingRecord& r : out.sensors.sonar_pings)
        if (r.vessel == v) sonar_->writeLine(sonarPingJson(name(v), nsToSeconds(r.t_ns), r.ping));
      const auto& sp = scenario_.vessels[v].sensors.sonar;
      for (const SonarSweepRecord& r : out.sensors.sonar_sweeps)
        if (r.vessel == v && sp) sonar_->writeLine(sonarSweepJson(name(v), nsToSeconds(r.t_ns), *sp, r.matrix));
    }
  }
}

void RunRecorder::onFinish(const ScenarioRun& run) {
  for (auto& w : csv_) w->flush();
  if (laser_) laser_->flush();
  if (sonar_) sonar_->flush();
  if (!scenario_.outputs.track_plot) return;
  TrackPlotInput plot;
  plot.model = &run.model();
  plot.state = &run.state();
  plot.tracks = tracks_;
  for (const VesselConfig& v : scenario_.vessels) {
    std::vector<Vec2> goals;
    for (const MoveTo& m : v.control.mission) {
      const PointNed p = resolveWaypoint(m.wp2, &run.model().georef);
      goals.push_back({p.x_m, p.y_m});
    }
    plot.waypoints.push_back(std::move(goals));
  }
  writeTrackPlot(inDir(dir_, "track.png"), plot);
}

}  // namespace asvsim

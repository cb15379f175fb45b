#pragma once
/// \file
/// The headless run's recorder (`asvsim run --out DIR`): an OutputObserver
/// that writes each vessel's time series (timeseries.csv, then
/// timeseries_<i>_<name>.csv), the laser and sonar recordings (laser.jsonl,
/// sonar.jsonl) when the run keeps them, and at the end the track plot
/// (track.png). It reads only the period's StepOutputs and, at the end, the
/// finished run.

#include <memory>
#include <string>
#include <vector>

#include "asvsim/io/recorder.hpp"
#include "asvsim/io/sensor_recorder.hpp"
#include "asvsim/scenario/scenario.hpp"
#include "asvsim/sim/outputs.hpp"
#include "asvsim/world/geometry.hpp"

namespace asvsim {

/// The file name of a vessel's time series in the output directory.
std::string timeseriesFileName(std::size_t vessel, const std::string& vessel_name);

class RunRecorder : public OutputObserver {
 public:
  /// Opens the files the scenario's `outputs` ask for in `dir` (which must
  /// exist); throws std::runtime_error naming a file that cannot be opened.
  RunRecorder(const Scenario& scenario, const std::string& dir);

  void onOutputs(const ScenarioRun& run, const StepOutputs& outputs) override;
  /// Writes the track plot (when asked for) and flushes every file.
  void onFinish(const ScenarioRun& run) override;

 private:
  const Scenario& scenario_;
  std::string dir_;
  std::vector<std::unique_ptr<CsvTimeseriesWriter>> csv_;
  std::unique_ptr<JsonLinesWriter> laser_, sonar_;
  std::vector<std::vector<Vec2>> tracks_;  ///< per vessel, one point a second
  double last_track_t_ = 0.0;
};

}  // namespace asvsim

#pragma once
// The run directory (docs/protocol.md, Run directory): a private directory
// for the sockets, endpoints.json once listening, one timeseries CSV per
// vessel (kept beside the new one on a reset), the access token (mode 0600)
// and summary.json at the end.

#include <memory>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "asvsim/io/recorder.hpp"
#include "asvsim/sim/sample.hpp"

namespace asvsim::service {

class RunDirectory {
 public:
  /// `requested` empty: a fresh private directory under $XDG_RUNTIME_DIR or
  /// /tmp; else that directory, created 0700 or checked to be private.
  /// Throws ServiceError naming what is wrong.
  explicit RunDirectory(const std::string& requested);

  const std::string& path() const { return path_; }
  /// Setup failed: the files this object wrote go (the access token), and the
  /// directory too if this object created it and nothing else is in it (a
  /// refused listener leaves no run directory, and a given one as it was).
  void discard();
  std::string file(const std::string& name) const;

  /// One timeseries CSV per vessel (timeseries.csv, timeseries_V_NAME.csv), each starting with `first`.
  /// `sample_groups`: the SampleGroup bits of the columns (sampleGroupsOf the run's vessels).
  void openTimeseries(const std::vector<std::string>& vessel_names, const std::vector<Sample>& first,
                      unsigned sample_groups = kCoreFields);
  bool recording() const { return !csv_.empty(); }
  /// One row per vessel.
  void writeRows(const std::vector<Sample>& samples);
  /// After reset number `reset`: the files so far become timeseries.reset-N.csv and new ones start with `first`.
  void rotateForReset(std::uint64_t reset, const std::vector<Sample>& first);
  void flush();

  /// Writes `text` into a file only you can read: created mode 0600 under a
  /// temporary name, then renamed over `name` (a reader sees all or nothing).
  void writePrivateFile(const std::string& name, const std::string& text);

  /// Writes a JSON document atomically.
  void writeJson(const std::string& name, const nlohmann::json& j) const;

 private:
  std::string csvName(std::size_t vessel) const;

  std::string path_;
  bool created_ = false;  ///< made by this object (mkdtemp or mkdir), not found
  std::vector<std::string> vessel_names_;
  std::vector<std::unique_ptr<CsvTimeseriesWriter>> csv_;
  unsigned sample_groups_ = kCoreFields;
  std::vector<std::string> private_files_;  ///< written by writePrivateFile (removed by discard)
};

}  // namespace asvsim::service

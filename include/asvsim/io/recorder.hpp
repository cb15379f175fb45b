#pragma once
/// \file
/// Writers for a run's results: the time series as CSV (one row per control
/// period) and the summary as JSON. Each row is handed to the OS whole as soon
/// as it is written, so a killed or crashed run leaves every row before the
/// last complete, and at most the last one cut short.

#include <cstdio>
#include <string>
#include <vector>

#include "asvsim/sim/runner.hpp"

namespace asvsim {

/// Streams Samples to a CSV file with a header line. Numbers are written with
/// the shortest representation that reads back exactly (std::to_chars).
class CsvTimeseriesWriter {
 public:
  /// Opens (truncates) `path`; throws std::runtime_error naming the path on failure.
  explicit CsvTimeseriesWriter(const std::string& path);
  ~CsvTimeseriesWriter();
  CsvTimeseriesWriter(const CsvTimeseriesWriter&) = delete;
  CsvTimeseriesWriter& operator=(const CsvTimeseriesWriter&) = delete;

  void write(const Sample& s);
  /// Flushes buffered rows to the file; throws on a write error.
  void flush();

 private:
  std::string path_;
  std::FILE* file_ = nullptr;
  std::string buffer_;
};

/// The summary as a JSON document (pretty-printed).
std::string summaryToJson(const RunSummary& summary);

/// Writes text to a file atomically (a temporary file renamed over the target).
void writeFileAtomically(const std::string& path, const std::string& text);

}  // namespace asvsim

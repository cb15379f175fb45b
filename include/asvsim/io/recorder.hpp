#pragma once
/// \file
/// Writers for a run's results: the time series as CSV (one row per control
/// period) and the summary as JSON. The time series is a MappedAppendFile:
/// each row is in the file as soon as write() returns, without a system call
/// per row, so a killed or crashed run loses no complete row. A file left by
/// a killed run ends in zero bytes after its last row (and perhaps one row
/// cut short): readers keep its completeLines().

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "asvsim/core/format.hpp"
#include "asvsim/io/mapped_file.hpp"
#include "asvsim/sim/runner.hpp"

namespace asvsim {

/// Streams Samples to a CSV file with a header line. Numbers are written with
/// formatNumber() (the shortest text that reads back exactly).
class CsvTimeseriesWriter {
 public:
  /// Creates (truncates) `path` and writes the header; throws std::runtime_error
  /// naming the path on failure. `chunk_bytes`: how much the file grows at a time;
  /// `groups`: the SampleGroup bits whose columns it writes (sampleGroupsOf).
  explicit CsvTimeseriesWriter(const std::string& path, std::size_t chunk_bytes = MappedAppendFile::kDefaultChunkBytes,
                               unsigned groups = kCoreFields);
  /// Closes the file at its exact length (no padding).
  ~CsvTimeseriesWriter() = default;
  CsvTimeseriesWriter(const CsvTimeseriesWriter&) = delete;
  CsvTimeseriesWriter& operator=(const CsvTimeseriesWriter&) = delete;

  /// One row; in the file (as far as a kill of this process goes) when it
  /// returns. Throws std::runtime_error naming the path (disk full, mapping failed).
  void write(const Sample& s);
  /// Cuts the file to the rows so far, so that a plain reader sees exactly
  /// them while the run goes on (rows are never held back in a buffer; this
  /// only removes the zero padding). Throws on an error.
  void flush();
  /// flush() and close; throws on an error (the destructor swallows them).
  void close();

 private:
  /// A column's last value and its text: many columns hold still for long
  /// stretches of a run (rpm, wind, waves), their text is copied, not made again.
  struct Cell {
    std::uint64_t bits = 0;
    std::uint8_t length = 0;  ///< 0: nothing yet
    char text[kMaxNumberChars];
  };

  MappedAppendFile file_;
  unsigned groups_;
  std::string row_;
  std::vector<Cell> last_;
};

/// The summary as a JSON document (pretty-printed).
std::string summaryToJson(const RunSummary& summary);

/// Writes text to a file atomically (a temporary file renamed over the target).
void writeFileAtomically(const std::string& path, const std::string& text);

}  // namespace asvsim

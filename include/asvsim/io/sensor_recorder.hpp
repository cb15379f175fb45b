#pragma once
/// \file
/// Recordings of the range sensors as JSON Lines (one JSON object per line,
/// docs/sensors.md gives the fields): laser.jsonl holds every scan, sonar.jsonl
/// every ping and every completed sweep. Each line is handed to the OS whole
/// as soon as it is written, so a killed run loses at most the line being written.

#include <cstdio>
#include <string>
#include <vector>

#include "asvsim/sensors/laser.hpp"
#include "asvsim/sensors/sonar.hpp"

namespace asvsim {

class JsonLinesWriter {
 public:
  explicit JsonLinesWriter(const std::string& path);  ///< throws std::runtime_error naming the path
  ~JsonLinesWriter();
  JsonLinesWriter(const JsonLinesWriter&) = delete;
  JsonLinesWriter& operator=(const JsonLinesWriter&) = delete;

  /// One line: the text must be one JSON object without a newline.
  void writeLine(const std::string& json_object);
  void flush();

 private:
  std::string path_;
  std::FILE* file_ = nullptr;
  std::string buffer_;
};

/// {"t_s":..,"vessel":"..","ranges_mm":[1081 integers],"hits":[1081 codes: 0 none, 1 coast, 2 boat, 3 sea]}
std::string laserScanJson(const std::string& vessel, const LaserScan& scan);
/// {"kind":"ping","t_s":..,"vessel":"..","line":..,"bearing_deg":..,"range_m":..,"bins":[...]}
std::string sonarPingJson(const std::string& vessel, double t_s, const SonarPing& ping);
/// {"kind":"sweep","t_s":..,"vessel":"..","scanlines":..,"bins":..,"matrix":[[...],...]}
std::string sonarSweepJson(const std::string& vessel, double t_s, const SonarParams& p, const std::vector<std::uint8_t>& matrix);

}  // namespace asvsim

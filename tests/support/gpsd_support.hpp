#pragma once
// A real gpsd for the NMEA tests, without GoogleTest (tests/gui uses it too):
// gpsd on private ports, no root and no devices, reading the service's NMEA
// stream from UDP, and gpsd's ISO 8601 times back to Unix seconds.

#include <cstdint>
#include <cstdio>
#include <ctime>
#include <string>
#include <vector>

#include "support/process_support.hpp"

namespace asvsim::testing {

/// gpsd and gpspipe are installed (tools/install-deps.sh).
inline bool haveGpsd() { return haveProgram("gpsd") && haveProgram("gpspipe"); }

/// `timeout T gpsd -N -n -b -S PORT udp://127.0.0.1:NMEA_PORT`: gpsd in the
/// foreground, polling at once, read-only, serving on `gpsd_port`; `timeout`
/// bounds it even if the test dies, and passes a SIGTERM on to it. Give it
/// kGpsdBindMs to bind its UDP source before sending.
inline std::vector<std::string> gpsdCommand(std::uint16_t gpsd_port, std::uint16_t nmea_udp_port, int timeout_s) {
  return {"timeout", std::to_string(timeout_s), "gpsd", "-N", "-n", "-b", "-S", std::to_string(gpsd_port),
          "udp://127.0.0.1:" + std::to_string(nmea_udp_port)};
}
constexpr int kGpsdBindMs = 500;

/// "2023-11-14T22:13:21.500Z" in Unix seconds.
inline double isoToUnix(const std::string& iso) {
  std::tm tm{};
  double frac = 0.0;
  int sec = 0;
  std::sscanf(iso.c_str(), "%d-%d-%dT%d:%d:%d", &tm.tm_year, &tm.tm_mon, &tm.tm_mday, &tm.tm_hour, &tm.tm_min, &sec);
  const std::size_t dot = iso.find('.');
  if (dot != std::string::npos) frac = std::stod("0" + iso.substr(dot, iso.find('Z') - dot));
  tm.tm_year -= 1900;
  tm.tm_mon -= 1;
  tm.tm_sec = sec;
  return static_cast<double>(timegm(&tm)) + frac;
}

}  // namespace asvsim::testing

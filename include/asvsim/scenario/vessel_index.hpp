#pragma once
// The check of a vessel index given outside the scenario, one message for
// every option that takes one.

#include <cstddef>
#include <string>

namespace asvsim {

/// Checks a vessel index given outside the scenario (--can-vessel,
/// --nmea-vessel, --ardupilot-vessel, --nav-vessel, asvsim-nav --vessel, a
/// commanding adapter's vessel) against a scenario of `vessel_count` vessels:
/// empty when it has that vessel, else "vessel I is not in the scenario (it
/// has N)", for the caller to put after the option's name.
inline std::string vesselIndexError(std::size_t vessel, std::size_t vessel_count) {
  if (vessel < vessel_count) return "";
  return "vessel " + std::to_string(vessel) + " is not in the scenario (it has " + std::to_string(vessel_count) + ")";
}

}  // namespace asvsim

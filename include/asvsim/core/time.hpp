#pragma once
/// \file
/// Simulated time: integer nanoseconds, so that schedules of different rates
/// line up exactly and a run is reproducible bit for bit.

#include <cmath>
#include <cstdint>

namespace asvsim {

/// Simulated time since the start of the run [ns].
using SimTimeNs = std::int64_t;

inline constexpr SimTimeNs kNsPerSecond = 1'000'000'000;

inline constexpr double nsToSeconds(SimTimeNs t) { return static_cast<double>(t) * 1e-9; }

/// Seconds to nanoseconds, rounded to the nearest nanosecond.
inline SimTimeNs secondsToNs(double s) { return static_cast<SimTimeNs>(std::llround(s * 1e9)); }

}  // namespace asvsim

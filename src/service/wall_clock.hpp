#pragma once
// The monotonic wall clock the service paces and rate-limits with.

#include <time.h>

#include <cerrno>
#include <cstdint>

namespace asvsim::service {

inline std::int64_t monotonicNs() {
  timespec ts{};
  clock_gettime(CLOCK_MONOTONIC, &ts);
  return static_cast<std::int64_t>(ts.tv_sec) * 1'000'000'000 + ts.tv_nsec;
}

inline double monotonicSeconds() { return static_cast<double>(monotonicNs()) * 1e-9; }

/// Sleeps to an absolute CLOCK_MONOTONIC time (interrupted sleeps resume).
inline void sleepUntilNs(std::int64_t t_ns) {
  timespec ts{};
  ts.tv_sec = static_cast<time_t>(t_ns / 1'000'000'000);
  ts.tv_nsec = static_cast<long>(t_ns % 1'000'000'000);
  while (clock_nanosleep(CLOCK_MONOTONIC, TIMER_ABSTIME, &ts, nullptr) == EINTR) {
  }
}

}  // namespace asvsim::service

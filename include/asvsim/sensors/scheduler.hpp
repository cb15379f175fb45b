#pragma once
/// \file
/// A small multi-rate scheduler in simulated integer nanoseconds (docs/architecture.md: everything runs at its own rate in simulated time, so results do
/// not depend on thread timing). Each task has a period and a next due time;
/// runDue(now, f) calls f(task) for every task due at or before now, in the
/// order the tasks were added, and moves it on by whole periods (a task that
/// fell behind runs once and skips the missed slots, as a sensor would).

#include <cstddef>
#include <stdexcept>
#include <string>
#include <vector>

#include "asvsim/core/time.hpp"

namespace asvsim {

class RateScheduler {
 public:
  struct Task {
    std::string name;
    SimTimeNs period_ns = 0;
    SimTimeNs next_ns = 0;  ///< next due time, written by runDue / setPeriod
  };

  /// Adds a task first due at first_ns; returns its index.
  std::size_t add(std::string name, SimTimeNs period_ns, SimTimeNs first_ns = 0) {
    if (period_ns <= 0) throw std::invalid_argument("RateScheduler: task \"" + name + "\" needs a period > 0 ns");
    tasks_.push_back({std::move(name), period_ns, first_ns});
    return tasks_.size() - 1;
  }
  /// Changes a period (e.g. the sonar's ping time when its range changes); the
  /// next due time becomes last due + new period.
  void setPeriod(std::size_t task, SimTimeNs period_ns) {
    if (period_ns <= 0) throw std::invalid_argument("RateScheduler: period must be > 0 ns");
    Task& t = tasks_.at(task);
    t.next_ns += period_ns - t.period_ns;
    t.period_ns = period_ns;
  }
  template <class F>
  void runDue(SimTimeNs now_ns, F&& f) {
    for (std::size_t i = 0; i < tasks_.size(); ++i) {
      Task& t = tasks_[i];
      if (t.next_ns > now_ns) continue;
      f(i);
      const SimTimeNs late = now_ns - t.next_ns;
      t.next_ns += (late / t.period_ns + 1) * t.period_ns;
    }
  }
  /// Earliest next due time over all tasks (for an event-driven loop).
  SimTimeNs nextDue() const {
    SimTimeNs n = INT64_MAX;
    for (const Task& t : tasks_) n = t.next_ns < n ? t.next_ns : n;
    return n;
  }
  const std::vector<Task>& tasks() const { return tasks_; }

 private:
  std::vector<Task> tasks_;
};

}  // namespace asvsim

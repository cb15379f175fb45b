#pragma once
// The clocks that decide when a control period is stepped (docs/protocol.md,
// Clocks): realtime by a pacer thread (absolute deadlines, eventfd hand-over
// to the event loop) or a precise QTimer, fast (free-running in 1 ms slices
// between socket servicing), lockstep (no pacer: the controlling client
// steps). Realtime may run SCHED_FIFO with its memory locked; a refusal is
// reported, not fatal.

#include <sched.h>

#include <atomic>
#include <cstdint>
#include <functional>
#include <memory>
#include <string>
#include <thread>

#include <QObject>
#include <QSocketNotifier>
#include <QTimer>

#include "asvsim/core/time.hpp"
#include "asvsim/service/service.hpp"

namespace asvsim::service {

struct PacerConfig {
  ClockMode clock = ClockMode::kRealtime;
  Pacer pacer = Pacer::kThread;
  int rt_priority = 0;
  std::int64_t spin_ns = 200'000;
  double speed = 1.0;
  SimTimeNs control_period_ns = 0;
  bool quiet = false;
};

class ClockDriver {
 public:
  /// `tick` steps one control period (in the event loop's thread);
  /// `stopping` tells when the run is over. Timing goes to `timing`.
  ClockDriver(PacerConfig config, QObject* context, TimingReport& timing, std::function<void()> tick,
              std::function<bool()> stopping);
  ~ClockDriver() { stop(); }
  ClockDriver(const ClockDriver&) = delete;
  ClockDriver& operator=(const ClockDriver&) = delete;

  /// Starts ticking; throws ServiceError when the pacer cannot be set up.
  void start();
  /// Joins the pacer thread, stops the timers and puts the scheduling back.
  void stop();

 private:
  void onRealtimeTick(std::uint64_t k);
  void scheduleQtTimerTick();
  std::int64_t deadlineNs(std::uint64_t k) const;  ///< wall deadline of realtime tick k
  void applyRealtimeScheduling();
  void restoreScheduling();
  void onFastTimer();

  PacerConfig cfg_;
  QObject* context_;
  TimingReport& timing_;
  std::function<void()> tick_;
  std::function<bool()> stopping_;

  std::int64_t t0_ns_ = 0;
  double wall_period_ns_ = 50e6;
  std::int64_t last_tick_ns_ = 0;
  std::uint64_t qt_k_ = 0;
  QTimer qt_timer_;
  QTimer fast_timer_;
  std::thread pacer_;
  std::atomic<bool> pacer_stop_{false};
  /// the pacer thread's one door into the event loop: an eventfd it adds one
  /// to per tick, read by a notifier on the loop's thread (a kernel object,
  /// no allocation per tick, and a hand-over ThreadSanitizer understands,
  /// which a queued Qt call across threads is not: docs/reliability.md)
  int tick_fd_ = -1;
  std::unique_ptr<QSocketNotifier> tick_notifier_;
  std::uint64_t next_tick_ = 1;
  bool sched_changed_ = false;
  int saved_policy_ = SCHED_OTHER;
  sched_param saved_param_{};
};

}  // namespace asvsim::service

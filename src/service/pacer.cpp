// The realtime, fast and lockstep clocks of the service.

#include "pacer.hpp"

#include <pthread.h>
#include <sys/eventfd.h>
#include <sys/mman.h>
#include <sys/prctl.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstring>

#include "wall_clock.hpp"

namespace asvsim::service {
namespace {

/// the pacer thread posts a tick this long before its deadline; the event
/// loop thread waits out the rest (waitUntilNs)
constexpr std::int64_t kWakeLeadNs = 1'000'000;
constexpr std::int64_t kQtTimerLeadNs = 2'000'000;

/// Sleeps to spin_ns before t_ns, then spins on the clock: the kernel's
/// wake-up latency (tens to hundreds of microseconds) is paid before the
/// deadline instead of after it.
void waitUntilNs(std::int64_t t_ns, std::int64_t spin_ns) {
  if (spin_ns > 0) sleepUntilNs(t_ns - spin_ns);
  else sleepUntilNs(t_ns);
  while (monotonicNs() < t_ns) {
  }
}

/// Realtime setup of the calling thread: 1 ns timer slack (the default 50 us
/// delays every timed wake-up) and, when priority > 0, SCHED_FIFO at that
/// priority. Returns an empty string on success, else why it was refused.
std::string makeThreadRealtime(int priority) {
  prctl(PR_SET_TIMERSLACK, 1UL, 0UL, 0UL, 0UL);
  if (priority <= 0) return {};
  sched_param p{};
  p.sched_priority = priority;
  const int err = pthread_setschedparam(pthread_self(), SCHED_FIFO, &p);
  if (err != 0) return std::string("SCHED_FIFO refused: ") + std::strerror(err);
  return {};
}

}  // namespace

ClockDriver::ClockDriver(PacerConfig config, QObject* context, TimingReport& timing, std::function<void()> tick,
                         std::function<bool()> stopping)
    : cfg_(config), context_(context), timing_(timing), tick_(std::move(tick)), stopping_(std::move(stopping)) {}

std::int64_t ClockDriver::deadlineNs(std::uint64_t k) const {
  return t0_ns_ + static_cast<std::int64_t>(std::llround(static_cast<double>(k) * wall_period_ns_));
}

void ClockDriver::onRealtimeTick(std::uint64_t k) {
  if (stopping_()) return;
  // the tick is delivered kWakeLeadNs early; the last stretch is waited here,
  // in the thread that steps, so no thread hop sits between deadline and step
  const std::int64_t deadline = deadlineNs(k);
  waitUntilNs(deadline, cfg_.spin_ns);
  const std::int64_t now = monotonicNs();
  const double lateness_ms = static_cast<double>(now - deadline) * 1e-6;
  timing_.lateness_ms.add(lateness_ms);
  if (lateness_ms > timing_.late_threshold_ms) ++timing_.late_ticks;
  if (last_tick_ns_ > 0) timing_.period_ms.add(static_cast<double>(now - last_tick_ns_) * 1e-6);
  last_tick_ns_ = now;
  tick_();
}

void ClockDriver::scheduleQtTimerTick() {
  if (stopping_()) return;
  ++qt_k_;
  // the precise timer (1 ms resolution, wakes when the event loop is idle)
  // brings the loop to kQtTimerLeadNs before the deadline
  const std::int64_t early_ns = deadlineNs(qt_k_) - monotonicNs() - kQtTimerLeadNs;
  qt_timer_.start(static_cast<int>(std::max<std::int64_t>(0, early_ns / 1'000'000)));
}

void ClockDriver::onFastTimer() {
  // run free for about a millisecond, then let the event loop service the sockets
  const std::int64_t until = monotonicNs() + 1'000'000;
  while (!stopping_() && monotonicNs() < until) {
    const std::int64_t now = monotonicNs();
    if (last_tick_ns_ > 0) timing_.period_ms.add(static_cast<double>(now - last_tick_ns_) * 1e-6);
    last_tick_ns_ = now;
    tick_();
  }
}

void ClockDriver::applyRealtimeScheduling() {
  timing_.rt_priority_requested = cfg_.rt_priority;
  pthread_getschedparam(pthread_self(), &saved_policy_, &saved_param_);
  std::string note = makeThreadRealtime(cfg_.rt_priority);
  if (cfg_.rt_priority > 0 && note.empty()) {
    sched_changed_ = true;
    timing_.rt_priority_applied = cfg_.rt_priority;
    // the pages in use now stay in memory: no page fault inside a tick
    if (mlockall(MCL_CURRENT) == 0) timing_.memory_locked = true;
    else note = std::string("mlockall refused: ") + std::strerror(errno);
  }
  timing_.scheduling_note = note;
  if (!note.empty() && !cfg_.quiet)
    std::fprintf(stderr, "asvsim: serve: --rt-priority %d: %s (needs root or CAP_SYS_NICE; running without)\n",
                 cfg_.rt_priority, note.c_str());
}

void ClockDriver::restoreScheduling() {
  if (!sched_changed_) return;
  pthread_setschedparam(pthread_self(), saved_policy_, &saved_param_);
  if (timing_.memory_locked) munlockall();
  sched_changed_ = false;
}

void ClockDriver::start() {
  t0_ns_ = monotonicNs();
  wall_period_ns_ = static_cast<double>(cfg_.control_period_ns) / cfg_.speed;
  switch (cfg_.clock) {
    case ClockMode::kRealtime: {
      applyRealtimeScheduling();
      if (cfg_.pacer == Pacer::kThread) {
        tick_fd_ = ::eventfd(0, EFD_NONBLOCK | EFD_CLOEXEC);
        if (tick_fd_ < 0) throw ServiceError(std::string("eventfd for the realtime pacer: ") + std::strerror(errno));
        tick_notifier_ = std::make_unique<QSocketNotifier>(tick_fd_, QSocketNotifier::Read);
        QObject::connect(tick_notifier_.get(), &QSocketNotifier::activated, context_, [this] {
          // the ticks that came since the last read, in order (a loop that fell behind catches up)
          std::uint64_t n = 0;
          if (::read(tick_fd_, &n, sizeof n) != static_cast<ssize_t>(sizeof n)) return;
          for (std::uint64_t i = 0; i < n; ++i) onRealtimeTick(next_tick_++);
        });
        pacer_ = std::thread([this] {
          makeThreadRealtime(cfg_.rt_priority);  // its outcome is the event loop thread's, reported once
          const std::uint64_t one = 1;
          for (std::uint64_t k = 1; !pacer_stop_.load(); ++k) {
            sleepUntilNs(deadlineNs(k) - kWakeLeadNs);
            if (pacer_stop_.load()) break;
            if (::write(tick_fd_, &one, sizeof one) != static_cast<ssize_t>(sizeof one)) break;
          }
        });
      } else {
        qt_timer_.setSingleShot(true);
        qt_timer_.setTimerType(Qt::PreciseTimer);
        QObject::connect(&qt_timer_, &QTimer::timeout, context_, [this] {
          onRealtimeTick(qt_k_);
          scheduleQtTimerTick();
        });
        scheduleQtTimerTick();
      }
      break;
    }
    case ClockMode::kFast:
      fast_timer_.setInterval(0);
      QObject::connect(&fast_timer_, &QTimer::timeout, context_, [this] { onFastTimer(); });
      fast_timer_.start();
      break;
    case ClockMode::kLockstep:
      break;  // steps come from the controlling client's messages
  }
}

void ClockDriver::stop() {
  pacer_stop_ = true;
  if (pacer_.joinable()) pacer_.join();
  tick_notifier_.reset();
  if (tick_fd_ >= 0) ::close(tick_fd_);
  tick_fd_ = -1;
  restoreScheduling();
  qt_timer_.stop();
  fast_timer_.stop();
}

}  // namespace asvsim::service

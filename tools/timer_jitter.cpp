// The machine's own timer floor, without asvsim: sleeps to absolute 50 ms
// deadlines like `asvsim serve --clock realtime` and reports how late each
// wake-up was (docs/performance-service.md). Not part of the build:
//
//   g++ -O2 -o /tmp/timer_jitter tools/timer_jitter.cpp
//   /tmp/timer_jitter TICKS [--spin-us US] [--rt-priority P]
#include <pthread.h>
#include <sched.h>
#include <sys/mman.h>
#include <sys/prctl.h>
#include <time.h>

#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <vector>

namespace {

std::int64_t nowNs() {
  timespec t{};
  clock_gettime(CLOCK_MONOTONIC, &t);
  return static_cast<std::int64_t>(t.tv_sec) * 1'000'000'000 + t.tv_nsec;
}

void sleepUntilNs(std::int64_t ns) {
  timespec ts{static_cast<time_t>(ns / 1'000'000'000), static_cast<long>(ns % 1'000'000'000)};
  while (clock_nanosleep(CLOCK_MONOTONIC, TIMER_ABSTIME, &ts, nullptr) != 0) {
  }
}

}  // namespace

int main(int argc, char** argv) {
  if (argc < 2) {
    std::fprintf(stderr, "usage: %s TICKS [--spin-us US] [--rt-priority P]\n", argv[0]);
    return 2;
  }
  const int ticks = std::atoi(argv[1]);
  std::int64_t spin_ns = 0;
  int priority = 0;
  for (int i = 2; i + 1 < argc; i += 2) {
    if (std::strcmp(argv[i], "--spin-us") == 0) spin_ns = std::atoll(argv[i + 1]) * 1000;
    if (std::strcmp(argv[i], "--rt-priority") == 0) priority = std::atoi(argv[i + 1]);
  }
  prctl(PR_SET_TIMERSLACK, 1UL, 0UL, 0UL, 0UL);
  if (priority > 0) {
    sched_param p{};
    p.sched_priority = priority;
    if (pthread_setschedparam(pthread_self(), SCHED_FIFO, &p) != 0) std::perror("SCHED_FIFO");
    mlockall(MCL_CURRENT);
  }
  const std::int64_t t0 = nowNs();
  std::vector<double> late_ms;
  late_ms.reserve(static_cast<std::size_t>(ticks));
  for (int k = 1; k <= ticks; ++k) {
    const std::int64_t deadline = t0 + k * 50'000'000LL;
    sleepUntilNs(deadline - spin_ns);
    while (nowNs() < deadline) {
    }
    late_ms.push_back(static_cast<double>(nowNs() - deadline) * 1e-6);
  }
  double mean = 0.0, max = 0.0;
  int over_2ms = 0;
  for (const double l : late_ms) {
    mean += l;
    max = l > max ? l : max;
    over_2ms += l > 2.0;
  }
  mean /= ticks;
  double var = 0.0;
  for (const double l : late_ms) var += (l - mean) * (l - mean);
  std::printf("%d ticks of 50 ms: lateness mean %.4f ms, sd %.4f ms, max %.3f ms, later than 2 ms: %d\n", ticks, mean,
              std::sqrt(var / ticks), max, over_2ms);
  return 0;
}

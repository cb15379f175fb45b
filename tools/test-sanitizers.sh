#!/usr/bin/env bash
# Builds and runs the tests under the sanitizers:
#   asan: AddressSanitizer + UndefinedBehaviorSanitizer over the tests that
#         exercise parsers, sockets and threads (the domains in asan_domains
#         below) and the programs they start, so the whole core runs sanitized
#         inside asvsim; the physics-only and GUI tests are left to asan-full
#   asan-full: AddressSanitizer + UBSan, the whole suite
#   tsan: ThreadSanitizer, the threaded tests (batch thread pool, service, GUI worker)
#   asan-service: AddressSanitizer + UBSan, only the service and reliability tests
#         (labels service, reliability: the sockets, the protocol, the soak) and
#         the programs they start; a fraction of the full asan build
# Usage: tools/test-sanitizers.sh [asan|asan-full|tsan|asan-service|all] [ctest args...]   (default all)
# Each preset builds in build/<preset>; the first report fails the test.
# The ROS 2 adapter (its 42 generated type sources, Fast DDS) is built only for
# asan-full: no test of the other stages' labels uses it (tests/ros2 is label ros2).
set -euo pipefail
cd "$(dirname "$0")/.."
which="${1:-all}"
shift || true
jobs="${JOBS:-$(nproc)}"

# the test domains (tests/<domain>/) that read outside input or run threads and sockets
asan_domains=(service reliability batch cli io scenario world nmea can ardupilot imagery)

# test_targets <domain...>: the test programs of those folders: one per folder,
# <domain>_tests (tests/CMakeLists.txt); the GUI's QTest programs are one per file
test_targets() {
  local d f
  for d in "$@"; do
    if [ "$d" = gui ]; then
      for f in tests/gui/*_test.cpp; do
        [ -e "$f" ] && basename "${f%.cpp}"
      done
    else
      compgen -G "tests/$d/*_test.cpp" >/dev/null && echo "${d}_tests"
    fi
  done
  return 0
}

run_asan_full() {
  local t0=$SECONDS
  cmake --preset asan -DASVSIM_BUILD_ROS2=ON >/dev/null
  cmake --build --preset asan -j "$jobs"
  ctest --preset asan -j "$jobs" "$@"
  echo "test-sanitizers: asan-full build + tests took $((SECONDS - t0)) s"
}

run_asan() {
  local t0=$SECONDS
  cmake --preset asan -DASVSIM_BUILD_ROS2=OFF >/dev/null
  local targets
  mapfile -t targets < <(test_targets "${asan_domains[@]}")
  cmake --build build/asan -j "$jobs" --target asvsim asvsim-serve asvsim-nav "${targets[@]}"
  local labels
  labels="$(IFS='|'; echo "${asan_domains[*]}")"
  ctest --preset asan -j "$jobs" -L "^($labels)\$" "$@"
  echo "test-sanitizers: asan build + tests took $((SECONDS - t0)) s"
}

run_asan_service() {
  local t0=$SECONDS
  cmake --preset asan -DASVSIM_BUILD_ROS2=OFF >/dev/null
  local targets
  mapfile -t targets < <(test_targets service reliability)
  cmake --build build/asan -j "$jobs" --target asvsim asvsim-serve asvsim-nav "${targets[@]}"
  ctest --preset asan -j "$jobs" -L "service|reliability" "$@"
  echo "test-sanitizers: asan-service build + tests took $((SECONDS - t0)) s"
}

run_tsan() {
  local t0=$SECONDS
  cmake --preset tsan >/dev/null
  # only the threaded tests' programs (and the CLI they start)
  local targets
  mapfile -t targets < <(test_targets batch service gui)
  cmake --build build/tsan -j "$jobs" --target asvsim asvsim-serve "${targets[@]}"
  # ThreadSanitizer needs a fixed address-space layout (kernels >= 6.6 randomise more than it allows)
  local setarch=()
  if command -v setarch >/dev/null && setarch "$(uname -m)" -R true 2>/dev/null; then setarch=(setarch "$(uname -m)" -R); fi
  "${setarch[@]}" ctest --preset tsan -j "$jobs" "$@"
  echo "test-sanitizers: tsan build + tests took $((SECONDS - t0)) s"
}

case "$which" in
  asan) run_asan "$@" ;;
  asan-full) run_asan_full "$@" ;;
  tsan) run_tsan "$@" ;;
  asan-service) run_asan_service "$@" ;;
  all) run_asan "$@"; run_tsan "$@" ;;
  *) echo "usage: tools/test-sanitizers.sh [asan|asan-full|tsan|asan-service|all] [ctest args...]" >&2; exit 2 ;;
esac

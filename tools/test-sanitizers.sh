#!/usr/bin/env bash
# Builds and runs the tests under the sanitizers:
#   asan: AddressSanitizer + UndefinedBehaviorSanitizer, the whole suite
#   tsan: ThreadSanitizer, the threaded tests (batch thread pool, service, GUI worker)
#   asan-service: AddressSanitizer + UBSan, only the service and reliability tests
#         (labels service, reliability: the sockets, the protocol, the soak) and
#         the programs they start; a fraction of the full asan build
# Usage: tools/test-sanitizers.sh [asan|tsan|asan-service|all] [ctest args...]   (default all)
# Each preset builds in build/<preset>; the first report fails the test.
set -euo pipefail
cd "$(dirname "$0")/.."
which="${1:-all}"
shift || true
jobs="${JOBS:-$(nproc)}"

run_asan() {
  local t0=$SECONDS
  cmake --preset asan >/dev/null
  cmake --build --preset asan -j "$jobs"
  ctest --preset asan -j "$jobs" "$@"
  echo "test-sanitizers: asan build + tests took $((SECONDS - t0)) s"
}

run_asan_service() {
  local t0=$SECONDS
  cmake --preset asan >/dev/null
  local targets=(asvsim asvsim-nav)
  for f in tests/service/*_test.cpp tests/reliability/*_test.cpp; do
    [ -e "$f" ] && targets+=("$(basename "${f%.cpp}")")
  done
  cmake --build build/asan -j "$jobs" --target "${targets[@]}"
  ctest --preset asan -j "$jobs" -L "service|reliability" "$@"
  echo "test-sanitizers: asan-service build + tests took $((SECONDS - t0)) s"
}

run_tsan() {
  local t0=$SECONDS
  cmake --preset tsan >/dev/null
  # only the threaded tests' programs (and the CLI they start)
  local targets=(asvsim)
  for f in tests/batch/*_test.cpp tests/service/*_test.cpp tests/gui/*_test.cpp; do
    [ -e "$f" ] && targets+=("$(basename "${f%.cpp}")")
  done
  cmake --build build/tsan -j "$jobs" --target "${targets[@]}"
  # ThreadSanitizer needs a fixed address-space layout (kernels >= 6.6 randomise more than it allows)
  local setarch=()
  if command -v setarch >/dev/null && setarch "$(uname -m)" -R true 2>/dev/null; then setarch=(setarch "$(uname -m)" -R); fi
  "${setarch[@]}" ctest --preset tsan -j "$jobs" "$@"
  echo "test-sanitizers: tsan build + tests took $((SECONDS - t0)) s"
}

case "$which" in
  asan) run_asan "$@" ;;
  tsan) run_tsan "$@" ;;
  asan-service) run_asan_service "$@" ;;
  all) run_asan "$@"; run_tsan "$@" ;;
  *) echo "usage: tools/test-sanitizers.sh [asan|tsan|asan-service|all] [ctest args...]" >&2; exit 2 ;;
esac

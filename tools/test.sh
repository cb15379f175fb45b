#!/usr/bin/env bash
# Quick start 2: installs what is missing, builds asvsim with warnings as errors
# (the ci preset) and runs every test with ctest.
set -euo pipefail
cd "$(dirname "$0")/.."
tools/install-deps.sh
cmake --preset ci >/dev/null
cmake --build --preset ci -j "$(nproc)"
ctest --preset ci -j "$(nproc)" "$@"

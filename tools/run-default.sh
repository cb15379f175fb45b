#!/usr/bin/env bash
# Quick start 1: installs what is missing, builds asvsim (release) and runs the
# default scenario (scenarios/default.yaml) headless. Results go to out/default/.
set -euo pipefail
cd "$(dirname "$0")/.."
tools/install-deps.sh
cmake --preset release >/dev/null
cmake --build --preset release -j "$(nproc)"
build/release/apps/asvsim run scenarios/default.yaml --out out/default "$@"
echo "time series: out/default/timeseries.csv   summary: out/default/summary.json"

#!/usr/bin/env bash
# Quick start 1: installs what is missing, builds the command-line program
# (release; only `asvsim` and the core and io libraries it needs, not the
# service, the GUI, the tests or the benchmarks) and runs the default scenario
# (scenarios/default.yaml) headless. Results go to out/default/.
# `cmake --build --preset release` builds the rest (asvsim serve, asvsim-gui).
set -euo pipefail
cd "$(dirname "$0")/.."
t0=$SECONDS
stage() { echo "run-default: [$((SECONDS - t0)) s] $*"; }
stage "installing the Debian packages that are missing (tools/install-deps.sh)"
tools/install-deps.sh
stage "configuring the release build (build/release)"
cmake --preset release >/dev/null
stage "building asvsim (the first build takes a few minutes)"
cmake --build --preset release --target asvsim -j "$(nproc)"
stage "running scenarios/default.yaml"
build/release/apps/asvsim run scenarios/default.yaml --out out/default "$@"
stage "done"
echo "time series: out/default/timeseries.csv   summary: out/default/summary.json   track: out/default/track.png"

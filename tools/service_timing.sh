#!/bin/sh
# Service timing measurements for docs/performance-service.md (run by hand,
# not part of the test suite: the pacing run takes two minutes of wall time).
#
#   tools/service_timing.sh [BUILD_DIR] [pacer] [more serve options, e.g. --rt-priority 50]
#
# 1. realtime pacing: 120 s at the 50 ms control period with two clients
#    connected (the Python square controller and a state observer);
# 2. lockstep throughput: the Python client drives 600 s of simulated time
#    over a Unix-domain socket as fast as both sides go.
set -eu
BUILD=${1:-build/ci}
PACER=${2:-thread}
shift 2 2>/dev/null || shift $#
ASVSIM=$BUILD/apps/asvsim
SRC=$(cd "$(dirname "$0")/.." && pwd)
CLIENT=$SRC/examples/python/asvsim_client.py
WORK=$(mktemp -d)
trap 'rm -rf "$WORK"' EXIT

observer() {  # a second client: subscribes to state, counts messages until the server closes
  python3 - "$1" <<'PY'
import json, socket, sys
s = socket.socket(socket.AF_UNIX); s.connect(sys.argv[1])
s.sendall(b'{"type":"hello","version":1,"client":"observer","role":"observer"}\n{"type":"subscribe","topics":["state"]}\n')
n = 0; buf = b""
while True:
    c = s.recv(65536)
    if not c: break
    n += c.count(b'"type":"state"')
print("# observer received %d states" % n, file=sys.stderr)
PY
}

echo "== realtime pacing, 120 s, pacer $PACER $*" >&2
"$ASVSIM" serve "$SRC/scenarios/validation/4.1-autopilot.yaml" --clock realtime --duration 120 \
  --pacer "$PACER" --run-dir "$WORK/rt" --quiet "$@" &
SERVER=$!
python3 "$CLIENT" --run-dir "$WORK/rt" --leg-s 30 > "$WORK/rt-track.csv" &
CTL=$!
sleep 0.5
observer "$WORK/rt/asvsim.sock" &
OBS=$!
wait $SERVER
wait $CTL || true
wait $OBS || true
python3 -c "
import json,sys; j=json.load(open('$WORK/rt/summary.json')); t=j['timing']
p=t['period_ms']; l=t['lateness_ms']; s=t['step_ms']
print('realtime: %d periods, period mean %.4f ms, sd %.4f ms, min %.3f ms, max %.3f ms; lateness mean %.4f ms, max %.3f ms; late ticks (> %.0f ms) %d; step mean %.3f ms, max %.3f ms; clients max %d; %s priority %d' % (
  p['count'], p['mean'], p['sd'], p['min'], p['max'], l['mean'], l['max'], t['late_threshold_ms'], t['late_ticks'], s['mean'], s['max'], j['clients']['max_concurrent'], t['scheduling']['policy'], t['scheduling']['priority']))"

echo "== lockstep throughput, 600 s simulated, Python client over UDS" >&2
"$ASVSIM" serve "$SRC/scenarios/validation/4.1-autopilot.yaml" --clock lockstep --duration 600 \
  --run-dir "$WORK/ls" --quiet &
SERVER=$!
python3 "$CLIENT" --run-dir "$WORK/ls" --leg-s 150 > "$WORK/ls-track.csv"
wait $SERVER
python3 -c "
import json; j=json.load(open('$WORK/ls/summary.json')); t=j['timing']
print('lockstep: %d control periods in %.3f s wall = %.0f periods/s; server step+publish mean %.4f ms' % (
  j['control_periods'], t['wall_s'], t['periods_per_wall_s'], t['step_ms']['mean']))"

#!/usr/bin/env python3
"""Soak test of `asvsim serve` (docs/reliability.md, *Soak*).

Serves a navigation scenario for a number of simulated minutes, paced at
--speed times real time, while
  - clients connect and disconnect continually (--connections in total, at
    most --concurrent at once): well-behaved readers that check their `state`
    stream, garbage senders, oversize lines, half-closed and vanishing
    sockets, world-edit floods;
  - asvsim-nav drives the vessel and is killed (SIGKILL) and restarted every
    simulated minute;
and checks at the end: the service ran to its duration and exited 0, every
well-behaved client's state stream was complete and in order (each control
period once, no gaps, also for one observer connected from start to end),
every misbehaving client got the error it deserved, each restarted
navigation claimed the vessel again, and the service's peak RSS stayed below
--max-rss-mb. Loopback only: a Unix socket in a private run directory.
Python 3 standard library only. Exit code 0 when every check passed.

Example (the figures in docs/reliability.md):
  tools/soak.py --asvsim build/ci/apps/asvsim --nav build/ci/apps/asvsim-nav \\
      --sim-minutes 30 --connections 1000 --speed 20
"""

import argparse
import asyncio
import json
import os
import random
import shutil
import signal
import socket
import subprocess
import sys
import tempfile
import time

PERIOD_S = 0.05  # control period of the soak scenario


def rss_kb(pid, field):
    try:
        with open(f"/proc/{pid}/status") as f:
            for line in f:
                if line.startswith(field + ":"):
                    return int(line.split()[1])
    except OSError:
        pass
    return None


class Soak:
    def __init__(self, a):
        self.a = a
        self.rng = random.Random(a.seed)
        self.failures = []  # the first 50
        self.failure_count = 0
        self.counts = {}
        self.peak_rss_kb = 0
        self.rss_samples = []  # (wall s, rss kB)
        self.sim_t = 0.0
        self.nav_restarts = 0
        self.nav_claims = 0
        self.done = False
        self.ended = False  # the observer saw the run's end
        self.end_tick = round(a.sim_minutes * 60 / PERIOD_S)  # the control period of the last state

    def fail(self, what):
        self.failure_count += 1
        if len(self.failures) < 50:
            self.failures.append(what)

    def fail_unless_ended(self, what):
        """A client that connected as the run ended may get no answer at all: not a failure."""
        if self.ended:
            self.count("cut_by_the_end")
        else:
            self.fail(what)

    def count(self, key, n=1):
        self.counts[key] = self.counts.get(key, 0) + n

    # ---- the processes -----------------------------------------------------------

    def start_server(self):
        self.tmp = tempfile.mkdtemp(prefix="asvsim-soak-")
        os.chmod(self.tmp, 0o700)
        self.run_dir = os.path.join(self.tmp, "run")
        duration = self.a.sim_minutes * 60
        max_wall = duration / self.a.speed * 3 + 60
        cmd = [self.a.asvsim, "serve", self.a.scenario, "--clock", "realtime", "--speed", str(self.a.speed),
               "--duration", str(duration), "--max-wall", str(max_wall), "--run-dir", self.run_dir,
               "--max-clients", str(self.a.concurrent + 8), "--set", f"duration_s={duration}"]
        self.serve_log = open(os.path.join(self.tmp, "serve.log"), "w")
        self.serve = subprocess.Popen(cmd, stderr=self.serve_log, stdout=subprocess.DEVNULL)
        ep_file = os.path.join(self.run_dir, "endpoints.json")
        until = time.monotonic() + 30
        while not os.path.exists(ep_file):
            if self.serve.poll() is not None or time.monotonic() > until:
                raise SystemExit("soak: asvsim serve did not start (see %s)" % self.serve_log.name)
            time.sleep(0.02)
        time.sleep(0.05)
        with open(ep_file) as f:
            ep = json.load(f)["endpoints"][0]
        assert ep.startswith("unix:")
        self.endpoint = ep
        self.sock = ep[5:]

    def start_nav(self):
        self.nav_log = open(os.path.join(self.tmp, "nav.log"), "a")
        self.nav = subprocess.Popen([self.a.nav, "--connect", self.endpoint, "--scenario", self.a.scenario, "--quiet"],
                                    stderr=self.nav_log, stdout=subprocess.DEVNULL)

    async def nav_killer(self):
        """Kills asvsim-nav (SIGKILL) and starts a new one every simulated minute."""
        self.start_nav()
        minute = 1
        while not self.done:
            await asyncio.sleep(0.05)
            if self.sim_t >= minute * 60 and minute < self.a.sim_minutes:
                self.nav.kill()
                self.nav.wait()
                self.start_nav()
                self.nav_restarts += 1
                minute += 1

    async def rss_sampler(self):
        t0 = time.monotonic()
        while not self.done:
            rss = rss_kb(self.serve.pid, "VmRSS")
            hwm = rss_kb(self.serve.pid, "VmHWM")
            if rss is not None:
                self.rss_samples.append((time.monotonic() - t0, rss))
            if hwm is not None:
                self.peak_rss_kb = max(self.peak_rss_kb, hwm)
            await asyncio.sleep(0.2)

    # ---- clients --------------------------------------------------------------------

    async def connect(self):
        """A blocking connect in a worker thread, then the socket to asyncio: a non-blocking connect to a Unix
        socket whose listen backlog is full fails with EAGAIN, which asyncio's loop can take for a connected
        socket (a busy server accepts late; a blocking connect waits for room as a plain client would)."""
        def blocking():
            s = socket.socket(socket.AF_UNIX, socket.SOCK_STREAM)
            s.settimeout(10.0)
            try:
                s.connect(self.sock)
            except BaseException:
                s.close()
                raise
            s.setblocking(False)
            return s
        sock = await asyncio.get_running_loop().run_in_executor(None, blocking)
        return await asyncio.open_unix_connection(sock=sock, limit=1 << 22)

    async def hello(self, w, name, role="observer"):
        w.write((json.dumps({"type": "hello", "version": 1, "client": name, "role": role}) + "\n").encode())
        await w.drain()

    async def read_until(self, r, pred, timeout):
        """Reads messages until pred(msg) is true; returns the message or None (EOF, timeout)."""
        end = time.monotonic() + timeout
        while True:
            left = end - time.monotonic()
            if left <= 0:
                return None
            try:
                line = await asyncio.wait_for(r.readline(), left)
            except asyncio.TimeoutError:
                return None
            if not line:
                return None
            m = json.loads(line)
            if pred(m):
                return m

    def check_states(self, name, ticks, to_end=False):
        """ticks: the control-period numbers of vessel 0's states, in arrival order."""
        if not ticks:
            self.fail(f"{name}: no state at all")
            return
        for prev, cur in zip(ticks, ticks[1:]):
            if cur != prev + 1:
                self.fail(f"{name}: state stream broken after t={prev * PERIOD_S:.2f} s: next t={cur * PERIOD_S:.2f} s")
                return
        if to_end and ticks[-1] != self.end_tick:
            self.fail(f"{name}: the last state is at t={ticks[-1] * PERIOD_S:.2f} s, not the end")
        self.count("states_checked", len(ticks))

    async def good_reader(self, i, wall_s, edits=False):
        """hello, subscribe state, read every state for wall_s after the first; optionally flood world edits
        (two with each state)."""
        r, w = await self.connect()
        name = f"good-{i}"
        await self.hello(w, name)
        w.write(b'{"type":"subscribe","topics":["state"]}\n')
        await w.drain()
        ticks = []
        end = time.monotonic() + 60.0  # until the first state, then wall_s more
        boats = []
        while time.monotonic() < end:
            try:
                line = await asyncio.wait_for(r.readline(), 2.0)
            except asyncio.TimeoutError:
                self.fail_unless_ended(f"{name}: nothing for 2 s")
                break
            if not line:
                # the service closes every connection when the run ends, after the last state
                if not (ticks and ticks[-1] == self.end_tick):
                    self.fail(f"{name}: the service closed the connection before the end of the run")
                break
            m = json.loads(line)
            t = m.get("type")
            if t == "state" and m["vessel"] == 0:
                if not ticks:
                    end = time.monotonic() + wall_s
                ticks.append(round(m["t_s"] / PERIOD_S))
                if edits:
                    w.write((self.edit_line(boats) + self.edit_line(boats)).encode())
            elif t == "ack" and m.get("in_reply_to") == "add_boat":
                boats.append(m["id"])
            elif t == "error" and m.get("in_reply_to") not in ("add_boat", "move_boat", "remove_boat"):
                self.fail(f"{name}: unexpected error {m}")
        w.close()
        if ticks or not self.ended:
            self.check_states(name, ticks)
        self.count("good_edits" if edits else "good")

    def edit_line(self, boats):
        """A random world edit: currents, wind, boats added, moved and removed."""
        k = self.rng.randrange(6)
        if k == 0:
            m = {"type": "set_current", "mode": "manual", "speed_kn": self.rng.uniform(0, 1), "toward_deg": self.rng.uniform(0, 360)}
        elif k == 1:
            m = {"type": "set_wind", "mode": "manual", "speed_kn": self.rng.uniform(0, 10), "from_deg": self.rng.uniform(0, 360)}
        elif k == 2 or not boats:
            m = {"type": "add_boat", "x_m": self.rng.uniform(-300, 300), "y_m": self.rng.uniform(-300, 300),
                 "heading_deg": self.rng.uniform(0, 360), "speed_mps": self.rng.uniform(0, 3)}
        elif k == 3:
            m = {"type": "move_boat", "id": self.rng.choice(boats), "x_m": self.rng.uniform(-300, 300)}
        else:
            m = {"type": "remove_boat", "id": boats.pop(self.rng.randrange(len(boats)))}
        self.count("edits_sent")
        return json.dumps(m) + "\n"

    async def garbage(self, i):
        r, w = await self.connect()
        lines = [b"this is not json", b"\xff\xfe\x00{{{", b'{"type":"warp"}', b"[1,2,3]", b'{"type":"actuators","nl_rpm":"x"}',
                 bytes(self.rng.randrange(256) for _ in range(self.rng.randrange(1, 200))).replace(b"\n", b" ")]
        n = self.rng.randrange(1, 6)
        for _ in range(n):
            w.write(self.rng.choice(lines) + b"\n")
        w.write(b'{"type":"hello","version":1,"client":"garbage"}\n{"type":"ping","id":"end"}\n')
        await w.drain()
        errors = 0
        while True:
            m = await self.read_until(r, lambda m: m.get("type") in ("error", "pong"), 10.0)
            if m is None:
                self.fail_unless_ended(f"garbage-{i}: no pong after the garbage")
                break
            if m["type"] == "pong":
                break
            errors += 1
        if errors == 0 and not self.ended:
            self.fail(f"garbage-{i}: no error for {n} bad lines")
        self.count("garbage_errors", errors)
        w.close()
        self.count("garbage")

    async def oversize(self, i):
        r, w = await self.connect()
        w.write(b"x" * (70 * 1024))
        try:
            await w.drain()
        except (ConnectionError, BrokenPipeError):
            pass
        e = await self.read_until(r, lambda m: m.get("type") == "error", 10.0)
        if e is None or not e.get("fatal"):
            self.fail_unless_ended(f"oversize-{i}: no fatal error for a 70 KiB line")
        else:
            try:
                rest = await asyncio.wait_for(r.read(), 10.0)
                if rest:
                    self.fail(f"oversize-{i}: bytes after the fatal error")
            except asyncio.TimeoutError:
                self.fail(f"oversize-{i}: the connection stayed open after the fatal error")
        w.close()
        self.count("oversize")

    async def half_closed(self, i):
        r, w = await self.connect()
        await self.hello(w, f"half-{i}")
        w.write(b'{"type":"subscribe","topics":["state"]}\n')
        w.write_eof()
        await self.read_until(r, lambda m: m.get("type") == "state", 5.0)
        await asyncio.sleep(self.rng.uniform(0.0, 1.0))
        w.close()
        self.count("half_closed")

    async def vanish(self, i):
        r, w = await self.connect()
        w.write(b'{"type":"hello","version":1,"cli')
        await w.drain()
        w.transport.abort()
        self.count("vanished")

    async def observer(self):
        """Connected from the start to the end: every state from t=0 (or when it joined) to the end, and the events."""
        r, w = await self.connect()
        await self.hello(w, "soak-observer")
        w.write(b'{"type":"subscribe","topics":["state","events"]}\n')
        await w.drain()
        ticks = []
        while True:
            line = await r.readline()
            if not line:
                break
            m = json.loads(line)
            t = m.get("type")
            if t == "state" and m["vessel"] == 0:
                ticks.append(round(m["t_s"] / PERIOD_S))
                self.sim_t = m["t_s"]
            elif t == "events":
                if m["kind"] == "stopped":
                    self.ended = True
                if m["kind"] == "controller_claimed" and m.get("client") == "asvsim-nav":
                    self.nav_claims += 1
                self.count("events_" + m["kind"])
        self.ended = True
        self.check_states("observer", ticks, to_end=True)

    async def clients(self):
        kinds = (["good"] * 40 + ["edits"] * 10 + ["garbage"] * 15 + ["oversize"] * 10 + ["half"] * 15 + ["vanish"] * 10)
        sem = asyncio.Semaphore(self.a.concurrent)
        wall = self.a.sim_minutes * 60 / self.a.speed
        # spread the connections over the run, leaving its last 5 %
        gap = wall * 0.95 / self.a.connections

        async def one(i, kind):
            async with sem:
                try:
                    if kind == "good":
                        await self.good_reader(i, self.rng.uniform(0.2, 3.0))
                    elif kind == "edits":
                        await self.good_reader(i, self.rng.uniform(0.2, 2.0), edits=True)
                    elif kind == "garbage":
                        await self.garbage(i)
                    elif kind == "oversize":
                        await self.oversize(i)
                    elif kind == "half":
                        await self.half_closed(i)
                    else:
                        await self.vanish(i)
                    self.count("connections")
                except (ConnectionError, OSError) as e:
                    # the service resets the connections still open when the run ends (unread bytes: RST)
                    await asyncio.sleep(0.2)
                    if self.ended:
                        self.count("cut_by_the_end")
                        self.count("connections")
                    else:
                        self.fail(f"{kind}-{i}: {e!r}")

        tasks = []
        for i in range(self.a.connections):
            tasks.append(asyncio.ensure_future(one(i, self.rng.choice(kinds))))
            await asyncio.sleep(gap)
        await asyncio.gather(*tasks)

    async def main(self):
        obs = asyncio.ensure_future(self.observer())
        await asyncio.sleep(0.1)
        side = [asyncio.ensure_future(self.nav_killer()), asyncio.ensure_future(self.rss_sampler())]
        await self.clients()
        await obs
        self.done = True
        await asyncio.gather(*side)

    def run(self):
        t0 = time.monotonic()
        self.start_server()
        try:
            asyncio.run(self.main())
        finally:
            for p in (getattr(self, "nav", None),):
                if p and p.poll() is None:
                    p.kill()
                    p.wait()
        rc = self.serve.wait(timeout=60)
        wall = time.monotonic() - t0
        with open(os.path.join(self.run_dir, "summary.json")) as f:
            summary = json.load(f)
        if rc != 0:
            self.fail(f"asvsim serve exited with {rc}")
        if summary["reason"] != "duration":
            self.fail(f"the service stopped for {summary['reason']}, not its duration")
        expected = round(self.a.sim_minutes * 60 / PERIOD_S)
        if summary["control_periods"] != expected:
            self.fail(f"{summary['control_periods']} control periods, expected {expected}")
        if self.counts.get("connections", 0) != self.a.connections:
            self.fail(f"{self.counts.get('connections', 0)} of {self.a.connections} connections completed")
        if self.nav_restarts != self.a.sim_minutes - 1:
            self.fail(f"asvsim-nav restarted {self.nav_restarts} times, expected {self.a.sim_minutes - 1}")
        if self.nav_claims < self.nav_restarts + 1:
            self.fail(f"asvsim-nav claimed the vessel {self.nav_claims} times for {self.nav_restarts + 1} starts")
        peak_mb = self.peak_rss_kb / 1024
        if peak_mb > self.a.max_rss_mb:
            self.fail(f"peak RSS {peak_mb:.1f} MB above the bound {self.a.max_rss_mb} MB")
        # growth: the RSS over the last tenth against the second tenth of the run
        n = len(self.rss_samples)
        early = max((s[1] for s in self.rss_samples[n // 10: n // 5]), default=0) / 1024
        late = max((s[1] for s in self.rss_samples[n * 9 // 10:]), default=0) / 1024
        report = {
            "sim_minutes": self.a.sim_minutes, "speed": self.a.speed, "wall_s": round(wall, 1),
            "connections": self.a.connections, "counts": self.counts,
            "nav_restarts": self.nav_restarts, "nav_claims": self.nav_claims,
            "peak_rss_mb": round(peak_mb, 1), "rss_mb_second_tenth": round(early, 1), "rss_mb_last_tenth": round(late, 1),
            "max_rss_mb": self.a.max_rss_mb,
            "server": {k: summary["clients"][k] for k in summary["clients"]},
            "control_periods": summary["control_periods"], "late_ticks": summary["timing"]["late_ticks"],
            "failures": self.failure_count, "first_failures": self.failures,
        }
        print(json.dumps(report, indent=1))
        ok = not self.failures
        if ok:
            shutil.rmtree(self.tmp, ignore_errors=True)
        else:
            print(f"soak: FAILED, logs in {self.tmp}", file=sys.stderr)
        return 0 if ok else 1


def main():
    here = os.path.dirname(os.path.abspath(__file__))
    p = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    p.add_argument("--asvsim", required=True, help="the asvsim executable")
    p.add_argument("--nav", required=True, help="the asvsim-nav executable")
    p.add_argument("--scenario", default=os.path.join(here, "..", "scenarios", "validation", "4.3-waypoint.yaml"))
    p.add_argument("--sim-minutes", type=int, default=30)
    p.add_argument("--connections", type=int, default=1000)
    p.add_argument("--concurrent", type=int, default=24, help="client connections open at once (at most)")
    p.add_argument("--speed", type=float, default=20.0, help="simulated seconds per wall second")
    p.add_argument("--max-rss-mb", type=float, default=200.0, help="bound on the service's peak RSS")
    p.add_argument("--seed", type=int, default=1)
    a = p.parse_args()
    signal.signal(signal.SIGTERM, lambda *_: sys.exit(1))
    return Soak(a).run()


if __name__ == "__main__":
    sys.exit(main())

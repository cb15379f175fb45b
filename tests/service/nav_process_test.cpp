// Integration with real processes and sockets: `asvsim serve` and the
// navigation as its own program (asvsim-nav), as in the thesis's virtual
// configuration. Every process a test starts ends by itself (durations,
// --max-wall) and is killed on teardown.

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "asvsim/sim/runner.hpp"
#include "service_test_support.hpp"

namespace asvsim::testing {
namespace {

const std::string kWaypointScenario = std::string(ASVSIM_SOURCE_DIR) + "/scenarios/validation/4.3-waypoint.yaml";
constexpr double kWpX = 271.892, kWpY = 126.785;  // 300 m at 25 deg

std::vector<std::string> serveArgs(const fs::path& run_dir, const std::string& clock, double speed) {
  std::vector<std::string> a = {ASVSIM_CLI, "serve", kWaypointScenario, "--nav", "--nav-program", ASVSIM_NAV,
                                "--clock", clock, "--run-dir", run_dir.string(), "--max-wall", "60"};
  if (clock == "realtime") {
    a.push_back("--speed");
    a.push_back(std::to_string(speed));
  }
  return a;
}

// what an observer sees of the run
struct Track {
  double min_distance_m = 1e9;
  double course_s = 0.0, course_c = 0.0;  ///< circular sum over the straight stretch
  int course_samples = 0;
  double final_nl = -1.0, final_nr = -1.0, final_t = 0.0;
  void add(const json& s) {
    const double d = std::hypot(s["x_m"].get<double>() - kWpX, s["y_m"].get<double>() - kWpY);
    min_distance_m = std::min(min_distance_m, d);
    const double t = s["t_s"];
    if (t >= 40.0 && d > 30.0 && s["sog_mps"].get<double>() > 0.5) {
      course_s += std::sin(degToRad(s["course_deg"].get<double>()));
      course_c += std::cos(degToRad(s["course_deg"].get<double>()));
      ++course_samples;
    }
    final_nl = s["nl_rpm"];
    final_nr = s["nr_rpm"];
    final_t = t;
  }
  double courseDeg() const { return wrap360(radToDeg(std::atan2(course_s, course_c))); }
};

// the in-process reference: the same scenario run by runScenario
struct Reference {
  RunSummary summary;
  Track track;
};
Reference inProcess() {
  Reference r;
  FunctionObserver cb([&r](const ScenarioRun&, const StepOutputs& out) {
    for (const Sample& s : out.samples) {
      r.track.add({{"x_m", s.x_m}, {"y_m", s.y_m}, {"t_s", s.t_s}, {"sog_mps", s.sog_mps}, {"course_deg", s.course_deg},
                   {"nl_rpm", s.nl_rpm}, {"nr_rpm", s.nr_rpm}});
    }
  });
  r.summary = runScenario(loadScenario(kWaypointScenario), {&cb});
  return r;
}

TEST(NavProcess, ServeWithAsvsimNavReachesTheWaypointAsTheInProcessRun) {
  const Reference ref = inProcess();
  TempDir tmp("navrt");
  const fs::path run = tmp.path / "run";
  Process serve(serveArgs(run, "realtime", 25.0), tmp.path / "serve.log");
  ASSERT_TRUE(waitForFile(run / "endpoints.json", 20.0));
  LineClient obs("unix:" + (run / "asvsim.sock").string());
  ASSERT_TRUE(obs.connected());
  obs.hello("observer", "observer");
  obs.send({{"type", "subscribe"}, {"topics", {"state"}}});
  Track track;
  while (auto m = obs.read(10.0)) {
    if ((*m)["type"] == "state") track.add(*m);
  }
  EXPECT_TRUE(serve.waitExit(10.0));
  EXPECT_EQ(serve.exitCode(), 0) << slurp(tmp.path / "serve.log");
  EXPECT_NEAR(track.final_t, 260.0, 1e-6);
  // the thesis chapter 4.3 figures, as the in-process run gives them
  EXPECT_GT(track.course_samples, 1000);
  EXPECT_NEAR(track.courseDeg(), 25.0, 1.0);
  EXPECT_NEAR(track.courseDeg(), ref.track.courseDeg(), 0.5);
  EXPECT_LT(track.min_distance_m, 3.0);
  EXPECT_LT(ref.track.min_distance_m, 3.0);
  EXPECT_EQ(track.final_nl, 0.0);
  EXPECT_EQ(track.final_nr, 0.0);
}

TEST(NavProcess, LockstepServeWithAsvsimNavIsBitIdenticalToTheInProcessRun) {
  const Reference ref = inProcess();
  TempDir tmp("navls");
  const fs::path run = tmp.path / "run";
  Process serve(serveArgs(run, "lockstep", 0.0), tmp.path / "serve.log");
  ASSERT_TRUE(serve.waitExit(60.0));
  EXPECT_EQ(serve.exitCode(), 0) << slurp(tmp.path / "serve.log");
  const json summary = json::parse(slurp(run / "summary.json"));
  EXPECT_EQ(summary["reason"], "duration");
  EXPECT_EQ(summary["control_periods"], ref.summary.control_periods);
  char hash[32];
  std::snprintf(hash, sizeof hash, "%016llx", static_cast<unsigned long long>(ref.summary.state_hash));
  EXPECT_EQ(summary["state_hash"], hash);
  EXPECT_EQ(summary["vessels"][0]["final"]["x_m"].get<double>(), ref.summary.vessels[0].final.x_m);
  EXPECT_EQ(summary["vessels"][0]["final"]["y_m"].get<double>(), ref.summary.vessels[0].final.y_m);
}

TEST(NavProcess, KilledNavigationLetsTheVesselDriftARestartedOneTakesOver) {
  TempDir tmp("navkill");
  const fs::path run = tmp.path / "run";
  Process serve(serveArgs(run, "realtime", 20.0), tmp.path / "serve.log");
  ASSERT_TRUE(waitForFile(run / "endpoints.json", 20.0));
  const json endpoints = json::parse(slurp(run / "endpoints.json"));
  ASSERT_TRUE(endpoints.contains("child_pid"));
  const pid_t nav_pid = endpoints["child_pid"];
  LineClient obs("unix:" + (run / "asvsim.sock").string());
  ASSERT_TRUE(obs.connected());
  obs.hello("observer", "observer");
  obs.send({{"type", "subscribe"}, {"topics", {"state", "events"}}});

  // under way toward the waypoint, then the navigation dies
  double sog_at_kill = 0.0, t_kill = 0.0;
  while (auto m = obs.read(10.0)) {
    if ((*m)["type"] == "state" && (*m)["t_s"].get<double>() >= 60.0) {
      sog_at_kill = (*m)["sog_mps"];
      t_kill = (*m)["t_s"];
      break;
    }
  }
  ASSERT_GT(sog_at_kill, 1.0);
  ASSERT_EQ(::kill(nav_pid, SIGKILL), 0);
  auto lost = obs.readType("events", 5.0);
  while (lost && (*lost)["kind"] != "controller_lost") lost = obs.readType("events", 5.0);
  ASSERT_TRUE(lost);
  EXPECT_EQ((*lost)["client"], "asvsim-nav");

  // drifting: motors at 0, the speed falls
  double sog_drift = 1e9, t_drift = 0.0;
  while (auto m = obs.read(5.0)) {
    if ((*m)["type"] != "state") continue;
    EXPECT_EQ((*m)["nl_rpm"].get<double>(), 0.0);
    EXPECT_EQ((*m)["nr_rpm"].get<double>(), 0.0);
    sog_drift = (*m)["sog_mps"];
    t_drift = (*m)["t_s"];
    if (t_drift >= t_kill + 5.0) break;
  }
  EXPECT_LT(sog_drift, 0.8 * sog_at_kill);

  // a new asvsim-nav connects, claims the vessel and finishes the mission
  Process nav({ASVSIM_NAV, "--connect", "unix:" + (run / "asvsim.sock").string(), "--scenario", kWaypointScenario},
              tmp.path / "nav2.log");
  bool claimed = false;
  Track track;
  while (auto m = obs.read(10.0)) {
    if ((*m)["type"] == "events" && (*m)["kind"] == "controller_claimed" && (*m)["client"] == "asvsim-nav") claimed = true;
    if ((*m)["type"] == "state") track.add(*m);
  }
  EXPECT_TRUE(claimed);
  EXPECT_TRUE(serve.waitExit(10.0));
  EXPECT_EQ(serve.exitCode(), 0) << slurp(tmp.path / "serve.log");
  EXPECT_TRUE(nav.waitExit(5.0));  // it ends when the server closes the connection
  EXPECT_LT(track.min_distance_m, 3.0) << slurp(tmp.path / "nav2.log");
  EXPECT_EQ(track.final_nl, 0.0);
  EXPECT_EQ(track.final_nr, 0.0);
}

TEST(NavProcess, NavInternalTakesMoveToInProcessAndALaserEndpointNeedsALaser) {
  TempDir tmp("navint");
  const fs::path run = tmp.path / "run";
  // 4.5 drives its vessel directly; --nav=internal gives it the reference navigation
  Process serve({ASVSIM_CLI, "serve", std::string(ASVSIM_SOURCE_DIR) + "/scenarios/validation/4.5-sensors.yaml",
                 "--nav=internal", "--clock", "lockstep", "--run-dir", run.string(), "--max-wall", "30", "--quiet"},
                tmp.path / "serve.log");
  ASSERT_TRUE(waitForFile(run / "endpoints.json", 20.0));
  LineClient c("unix:" + (run / "asvsim.sock").string());
  c.hello("gui", "controller");
  c.send({{"type", "move_to"}, {"wp2", {{"x_m", -40}, {"y_m", 0}}}, {"cruise_speed_mps", 1.0}, {"min_speed_mps", 0.5}});
  auto ack = c.readType("ack");
  ASSERT_TRUE(ack);
  EXPECT_NE((*ack)["detail"].get<std::string>().find("in-process"), std::string::npos);
  c.send({{"type", "subscribe"}, {"topics", {"state"}}});
  ASSERT_TRUE(c.readType("state"));
  c.send({{"type", "step"}, {"count", 100}});  // 5 s: the navigation turns the vessel south and starts the motors
  std::optional<json> last;
  for (int k = 0; k < 100; ++k) last = c.readType("state");
  ASSERT_TRUE(last);
  EXPECT_GT((*last)["nl_rpm"].get<double>(), 100.0);

  Process bad({ASVSIM_CLI, "serve", kWaypointScenario, "--laser-listen", "unix:" + (tmp.path / "l.sock").string(),
               "--run-dir", (tmp.path / "run2").string(), "--max-wall", "10", "--quiet"},
              tmp.path / "bad.log");
  ASSERT_TRUE(bad.waitExit(20.0));
  EXPECT_EQ(bad.exitCode(), 2);
  EXPECT_NE(slurp(tmp.path / "bad.log").find("carries a laser"), std::string::npos);
}

}  // namespace
}  // namespace asvsim::testing

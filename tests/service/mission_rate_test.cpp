// Two protocol additions for attached displays, against a served scenario in a
// child process over plain sockets (docs/protocol.md):
// - topic `mission`: each vessel's mission as its navigation holds it, on
//   subscribe and whenever it changes (move_to accepted, a leg started or
//   reached, NEW_WP replacing, a navigation client coming or going);
// - subscribe `max_hz` / `rate_clock`: a per-subscription rate limit on the
//   topics sent at the simulation's rate, the newest message of each kept.
// Lockstep runs are stepped in chunks with a ping barrier, so every count
// below is exact; no assertion depends on how fast the machine is.

#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <limits>
#include <map>

#include "asvsim/io/protocol/codec.hpp"
#include "service_test_support.hpp"

namespace asvsim::testing {
namespace {

using service::ClockMode;
using service::ServiceOptions;
namespace proto = asvsim::protocol;

ServiceOptions rateOptions(ClockMode clock, double duration_s) {
  ServiceOptions o;
  o.clock = clock;
  o.duration_s = duration_s;
  return o;
}

/// Steps a lockstep server `count` periods and waits until it has handled them (ping barrier).
void stepAndWait(LineClient& controller, int count) {
  controller.send({{"type", "step"}, {"count", count}});
  controller.send({{"type", "ping"}, {"id", "barrier"}});
  ASSERT_TRUE(controller.readType("pong", 20.0).has_value());
}

/// Every message that has arrived (a short wait for the ones in flight).
std::vector<std::string> drainLines(LineClient& c, double wait_s = 0.05) {
  std::vector<std::string> out;
  while (auto l = c.readLine(wait_s)) out.push_back(*l);
  return out;
}

/// The 4.3 navigation scenario with its waypoint 10 m north, so lockstep reaches it in a few hundred periods.
Scenario nearWaypointScenario() {
  Scenario sc = shipped("scenarios/validation/4.3-waypoint.yaml");
  sc.vessels.at(0).control.mission.at(0).wp2 = PointNed{10.0, 0.0};
  sc.outputs.timeseries = false;
  return sc;
}

json moveTo(const std::string& flag, double x_m, double y_m) {
  return {{"type", "move_to"}, {"vessel", 0}, {"flag", flag}, {"wp2", {{"x_m", x_m}, {"y_m", y_m}}}, {"tolerance_m", 2.0}};
}

// ---- mission ------------------------------------------------------------------

TEST(MissionTopic, SentOnSubscribeAndOnEveryChangeOfTheInProcessMission) {
  TempDir tmp("mission");
  ServedScenario server(nearWaypointScenario(), rateOptions(ClockMode::kLockstep, 200.0), tmp.path / "run");
  LineClient gui(server.endpoint("unix:"));
  LineClient ctl(server.endpoint("unix:"));
  ASSERT_TRUE(gui.connected() && ctl.connected());
  const json w = gui.hello("gui", "observer");
  ASSERT_NE(std::find(w["topics"].begin(), w["topics"].end(), "mission"), w["topics"].end());
  ctl.hello("stepper", "controller");

  // on subscribe: the scenario's mission, its one waypoint waiting (no update has run yet)
  gui.send({{"type", "subscribe"}, {"topics", {"mission"}}});
  ASSERT_TRUE(gui.readType("ack").has_value());
  auto first = gui.readType("mission");
  ASSERT_TRUE(first.has_value());
  const auto m0 = proto::decodeMission(first->dump());
  ASSERT_TRUE(m0.has_value());
  EXPECT_EQ(m0->vessel, 0u);
  EXPECT_EQ(m0->source, "navigation");
  EXPECT_FALSE(m0->active.has_value());
  ASSERT_EQ(m0->legs.size(), 1u);
  EXPECT_EQ(m0->legs[0].index, 0u);
  EXPECT_EQ(m0->legs[0].status, MissionLeg::Status::kPending);
  EXPECT_EQ(m0->legs[0].wp2.x_m, 10.0);
  EXPECT_EQ(m0->legs[0].params.tolerance_m, 3.0);
  EXPECT_EQ(m0->legs[0].params.cruise_speed_mps, 1.5);
  EXPECT_EQ((*first)["legs"][0]["mode"], "waypoint");
  EXPECT_TRUE((*first)["active"].is_null());

  // the first update starts the leg: a new mission with it active
  stepAndWait(ctl, 1);
  auto started = gui.readType("mission");
  ASSERT_TRUE(started.has_value());
  EXPECT_EQ((*started)["active"], 0);
  EXPECT_EQ((*started)["legs"][0]["status"], "active");
  EXPECT_EQ((*started)["t_s"].get<double>(), 0.05);
  // nothing changes while the leg runs: no more mission messages
  stepAndWait(ctl, 5);
  for (const std::string& l : drainLines(gui)) EXPECT_NE(json::parse(l)["type"], "mission") << l;

  // move_to ADD_WP accepted: the ack, then the mission with the new leg waiting behind the running one
  gui.send(moveTo("add_wp", 10.0, 10.0));
  auto ack = gui.readType("ack");
  ASSERT_TRUE(ack.has_value());
  EXPECT_EQ((*ack)["in_reply_to"], "move_to");
  auto added = gui.readType("mission");
  ASSERT_TRUE(added.has_value());
  ASSERT_EQ((*added)["legs"].size(), 2u);
  EXPECT_EQ((*added)["active"], 0);
  EXPECT_EQ((*added)["legs"][1]["index"], 1);
  EXPECT_EQ((*added)["legs"][1]["status"], "pending");
  EXPECT_EQ((*added)["legs"][1]["wp2"]["y_m"].get<double>(), 10.0);
  EXPECT_EQ((*added)["legs"][1]["tolerance_m"].get<double>(), 2.0);

  // step until the first waypoint is reached: the mission advances to leg 1 in one message
  std::optional<json> advanced;
  for (int chunk = 0; chunk < 200 && !advanced; ++chunk) {
    stepAndWait(ctl, 10);
    for (const std::string& l : drainLines(gui, 0.01)) {
      const json j = json::parse(l);
      if (j["type"] == "mission") advanced = j;
    }
  }
  ASSERT_TRUE(advanced.has_value()) << "waypoint 0 never reached";
  EXPECT_EQ((*advanced)["active"], 1);
  ASSERT_EQ((*advanced)["legs"].size(), 2u);
  EXPECT_EQ((*advanced)["legs"][0]["status"], "reached");
  EXPECT_EQ((*advanced)["legs"][1]["status"], "active");
  const double t_reached = (*advanced)["legs"][0]["t_reached_s"].get<double>();
  EXPECT_GT(t_reached, 1.0);
  EXPECT_LE(t_reached, (*advanced)["t_s"].get<double>());
  // where the vessel was then: inside the waypoint's radius
  ctl.send({{"type", "subscribe"}, {"topics", {"state"}}});
  auto st = ctl.readType("state");
  ASSERT_TRUE(st.has_value());
  EXPECT_LT(std::hypot((*st)["x_m"].get<double>() - 10.0, (*st)["y_m"].get<double>()), 5.0);

  // NEW_WP replaces everything: the reached leg and the running one are gone, the new one waits
  gui.send(moveTo("new_wp", -10.0, 10.0));
  ASSERT_TRUE(gui.readType("ack").has_value());
  auto replaced = gui.readType("mission");
  ASSERT_TRUE(replaced.has_value());
  ASSERT_EQ((*replaced)["legs"].size(), 1u);
  EXPECT_EQ((*replaced)["legs"][0]["index"], 2);
  EXPECT_EQ((*replaced)["legs"][0]["status"], "pending");
  EXPECT_TRUE((*replaced)["active"].is_null());
  stepAndWait(ctl, 1);
  auto running = gui.readType("mission");
  ASSERT_TRUE(running.has_value());
  EXPECT_EQ((*running)["active"], 2);

  // a navigation program subscribes to move_to: the moves go to it, whose mission the server does not know
  LineClient nav(server.endpoint("unix:"));
  nav.hello("a-navigation", "controller");
  nav.send({{"type", "subscribe"}, {"topics", {"move_to"}}});
  auto external = gui.readType("mission");
  ASSERT_TRUE(external.has_value());
  EXPECT_EQ((*external)["source"], "external");
  EXPECT_TRUE((*external)["legs"].empty());
  // it goes: the in-process navigation's mission is the vessel's again
  nav.close();
  auto back = gui.readType("mission");
  ASSERT_TRUE(back.has_value());
  EXPECT_EQ((*back)["source"], "navigation");
  EXPECT_EQ((*back)["active"], 2);
}

TEST(MissionTopic, ANavigationProgramReportsItsMissionAndTheServerPassesItOn) {
  // the thesis's virtual configuration: asvsim-nav drives the vessel in lockstep, with a mission of two
  // waypoints from its own file; a display sees the mission it holds
  TempDir tmp("mission_nav");
  ServiceOptions o = rateOptions(ClockMode::kLockstep, 60.0);
  o.nav = service::NavMode::kExternal;
  ServedScenario server(nearWaypointScenario(), o, tmp.path / "run");
  LineClient gui(server.endpoint("unix:"));
  gui.hello("gui", "observer");
  gui.send({{"type", "subscribe"}, {"topics", {"mission", "events"}}});
  ASSERT_TRUE(gui.readType("ack").has_value());
  // a report from a client that is not a navigation program is refused
  LineClient other(server.endpoint("unix:"));
  other.hello("not-a-nav", "observer");
  other.send(json::parse(proto::encodeMission(proto::MissionReport{})));
  auto err = other.readType("error");
  ASSERT_TRUE(err.has_value());
  EXPECT_EQ((*err)["in_reply_to"], "mission");
  EXPECT_EQ((*err)["field"], "type");
  {
    std::ofstream f(tmp.path / "moves.jsonl");
    f << R"({"type":"move_to","wp2":{"x_m":10,"y_m":0}})" << "\n"
      << R"({"type":"move_to","wp2":{"x_m":10,"y_m":10},"tolerance_m":2})" << "\n";
  }
  Process nav({ASVSIM_NAV, "--connect", server.endpoint("unix:"), "--scenario",
               std::string(ASVSIM_SOURCE_DIR) + "/scenarios/validation/4.3-waypoint.yaml", "--mission",
               (tmp.path / "moves.jsonl").string(), "--quiet"},
              tmp.path / "nav.log");
  std::optional<json> first_reported, advanced;
  bool external_seen = false;
  while (auto m = gui.read(10.0)) {
    if ((*m)["type"] == "events" && (*m)["kind"] == "stopped") break;
    if ((*m)["type"] != "mission") continue;
    if ((*m)["source"] == "external") external_seen = true;
    if ((*m)["source"] != "client") continue;
    if (!first_reported) first_reported = m;
    if ((*m)["active"] == 1 && (*m)["legs"][0]["status"] == "reached") {
      advanced = m;
      break;
    }
  }
  EXPECT_TRUE(external_seen) << "asvsim-nav subscribed to move_to before it reported";
  ASSERT_TRUE(first_reported.has_value()) << slurp(tmp.path / "nav.log");
  EXPECT_EQ((*first_reported)["client"], "asvsim-nav");
  ASSERT_EQ((*first_reported)["legs"].size(), 2u);
  EXPECT_EQ((*first_reported)["legs"][0]["wp2"]["x_m"].get<double>(), 10.0);
  EXPECT_EQ((*first_reported)["legs"][1]["tolerance_m"].get<double>(), 2.0);
  ASSERT_TRUE(advanced.has_value()) << "the first waypoint was never reported reached";
  EXPECT_EQ((*advanced)["legs"][1]["status"], "active");
  EXPECT_GT((*advanced)["legs"][0]["t_reached_s"].get<double>(), 1.0);
}

TEST(MissionTopic, AVesselWithoutNavigationHasSourceNone) {
  TempDir tmp("mission_none");
  ServedScenario server(stillWaterScenario(10.0), rateOptions(ClockMode::kLockstep, 10.0), tmp.path / "run");
  LineClient c(server.endpoint("unix:"));
  c.hello("gui", "observer");
  c.send({{"type", "subscribe"}, {"topics", {"mission"}}});
  auto m = c.readType("mission");
  ASSERT_TRUE(m.has_value());
  EXPECT_EQ((*m)["source"], "none");
  EXPECT_TRUE((*m)["legs"].empty());
  EXPECT_TRUE((*m)["active"].is_null());
}

TEST(MissionCodec, TheFullestReportFitsOneLineAndRoundTrips) {
  // more legs than a report carries, each with every field at its longest
  NavigationParams np;
  NavigationController nav(np, AutopilotParams{});
  MoveTo m;
  m.mode = MoveToMode::kFollowLine;
  m.wp1 = PointNed{-1234567.8901234567, -7654321.123456789};
  m.wp2 = PointNed{-9876543.2109876543, -1234567.8901234567};
  MoveToParams p;
  p.cruise_speed_mps = 1.2345678901234567;
  p.min_speed_mps = 0.12345678901234567;
  p.max_yaw_rate_radps = 0.12345678901234567;
  p.tolerance_m = 1234.5678901234567;
  p.arrival_heading_rad = 1.2345678901234567;
  p.arrival_heading_tolerance_rad = 0.12345678901234567;
  m.params = p;
  for (int i = 0; i < 1000; ++i) nav.send(m);
  const proto::MissionReport r = proto::missionReport(3, 12345.678901234567, nav);
  EXPECT_EQ(r.legs.size(), proto::kMissionMaxAhead);
  EXPECT_EQ(r.pending_omitted, 1000 - proto::kMissionMaxAhead);
  const std::string line = proto::encodeMission(r);
  EXPECT_LE(line.size(), proto::kMaxLineBytes) << "the longest report must fit one line";
  const auto back = proto::decodeMission(line);
  ASSERT_TRUE(back.has_value());
  ASSERT_EQ(back->legs.size(), r.legs.size());
  EXPECT_EQ(back->legs[5].wp1.x_m, -1234567.8901234567);
  EXPECT_EQ(back->legs[5].wp2.y_m, -1234567.8901234567);
  EXPECT_EQ(back->legs[5].params.tolerance_m, p.tolerance_m);
  EXPECT_EQ(back->legs[5].mode, MoveToMode::kFollowLine);
  EXPECT_EQ(back->pending_omitted, r.pending_omitted);

  // the longest a report can be: every leg reached, follow-line, with an arrival heading, every number at its
  // longest text (17 digits and a three-digit exponent)
  proto::MissionReport worst;
  worst.vessel = std::numeric_limits<std::size_t>::max();
  worst.t_s = -1.2345678901234567e-300;
  worst.active = std::numeric_limits<std::size_t>::max();
  worst.source = std::string(proto::kMaxNameBytes, 's');
  worst.client = std::string(proto::kMaxNameBytes, 'c');
  worst.reached_omitted = worst.pending_omitted = std::numeric_limits<std::size_t>::max();
  const double longest = -1.2345678901234567e-300;
  MissionLeg l;
  l.index = std::numeric_limits<std::size_t>::max();
  l.mode = MoveToMode::kFollowLine;
  l.status = MissionLeg::Status::kReached;
  l.wp1 = l.wp2 = PointNed{longest, longest};
  l.params.cruise_speed_mps = l.params.min_speed_mps = l.params.tolerance_m = longest;
  l.params.speed_reference = SpeedReference::kGround;
  l.params.max_yaw_rate_radps = l.params.arrival_heading_tolerance_rad = longest;
  l.params.arrival_heading_rad = -1e-300;  // wrapped to [0, 360): 360 - 5.7e-299, 17 digits
  l.t_reached_s = longest;
  worst.legs.assign(proto::kMissionMaxReached + proto::kMissionMaxAhead, l);
  const std::string longest_line = proto::encodeMission(worst);
  EXPECT_LE(longest_line.size(), proto::kMaxLineBytes);
  // and a navigation program may send it
  auto d = proto::decodeClientMessage(longest_line);
  ASSERT_TRUE(std::holds_alternative<proto::ClientMessage>(d)) << std::get<proto::DecodeError>(d).message;
  EXPECT_EQ(std::get<proto::MissionMsg>(std::get<proto::ClientMessage>(d)).report.legs.size(), worst.legs.size());
  worst.legs.push_back(l);
  auto too_many = proto::decodeClientMessage(proto::encodeMission(worst));
  ASSERT_TRUE(std::holds_alternative<proto::DecodeError>(too_many));
}

// ---- rate limits ------------------------------------------------------------------

TEST(SubscribeRate, MaxHzAndRateClockAreChecked) {
  auto error = [](const std::string& line) {
    auto d = proto::decodeClientMessage(line);
    EXPECT_TRUE(std::holds_alternative<proto::DecodeError>(d)) << line;
    return std::holds_alternative<proto::DecodeError>(d) ? std::get<proto::DecodeError>(d).field : std::string();
  };
  EXPECT_EQ(error(R"({"type":"subscribe","topics":["state"],"max_hz":0})"), "max_hz");
  EXPECT_EQ(error(R"({"type":"subscribe","topics":["state"],"max_hz":-5})"), "max_hz");
  EXPECT_EQ(error(R"({"type":"subscribe","topics":["state"],"max_hz":"30"})"), "max_hz");
  EXPECT_EQ(error(R"({"type":"subscribe","topics":["state"],"max_hz":30,"rate_clock":"cpu"})"), "rate_clock");
  auto ok = proto::decodeClientMessage(R"({"type":"subscribe","topics":["state"],"max_hz":30,"rate_clock":"sim"})");
  ASSERT_TRUE(std::holds_alternative<proto::ClientMessage>(ok));
  const auto s = std::get<proto::Subscribe>(std::get<proto::ClientMessage>(ok));
  EXPECT_EQ(*s.max_hz, 30.0);
  EXPECT_EQ(s.rate_clock, proto::RateClock::kSim);
  // without max_hz: no limit, as before
  auto plain = proto::decodeClientMessage(R"({"type":"subscribe","topics":["state"]})");
  EXPECT_FALSE(std::get<proto::Subscribe>(std::get<proto::ClientMessage>(plain)).max_hz.has_value());
}

TEST(SubscribeRate, SimClockLimitInLockstepGetsTheNewestStateEveryIntervalAndTheLastAtTheEnd) {
  TempDir tmp("rate_sim");
  // 10.1 s: 202 periods; the run stops by itself after the last
  ServedScenario server(stillWaterScenario(10.1), rateOptions(ClockMode::kLockstep, 10.1), tmp.path / "run");
  LineClient limited(server.endpoint("unix:"));
  LineClient all(server.endpoint("unix:"));
  LineClient ctl(server.endpoint("unix:"));
  limited.hello("limited", "observer");
  all.hello("all", "observer");
  ctl.hello("stepper", "controller");
  // a bad max_hz is an error and subscribes nothing
  limited.send({{"type", "subscribe"}, {"topics", {"state"}}, {"max_hz", 0}});
  auto err = limited.readType("error");
  ASSERT_TRUE(err.has_value());
  EXPECT_EQ((*err)["field"], "max_hz");
  limited.send({{"type", "subscribe"}, {"topics", {"state", "events"}}, {"max_hz", 4}, {"rate_clock", "sim"}});
  all.send({{"type", "subscribe"}, {"topics", {"state"}}});
  ASSERT_TRUE(limited.readType("ack").has_value());
  ASSERT_TRUE(all.readType("ack").has_value());

  std::map<long long, std::string> all_states;  // by t in ms
  std::vector<std::pair<double, std::string>> limited_states;
  bool stopped = false;
  const auto collect = [&] {
    for (const std::string& l : drainLines(all, 0.01)) {
      const json j = json::parse(l);
      if (j["type"] == "state") all_states[std::llround(j["t_s"].get<double>() * 1000)] = l;
    }
    for (const std::string& l : drainLines(limited, 0.01)) {
      const json j = json::parse(l);
      if (j["type"] == "state") {
        EXPECT_FALSE(stopped) << "a state after stopped";
        limited_states.emplace_back(j["t_s"].get<double>(), l);
      }
      if (j["type"] == "events" && j["kind"] == "stopped") stopped = true;
    }
  };
  for (int k = 0; k < 20; ++k) {
    stepAndWait(ctl, 10);
    collect();
  }
  ctl.send({{"type", "step"}, {"count", 2}});  // the last two: the run stops at 10.1 s
  ASSERT_TRUE(server.waitExit(20.0));
  for (int i = 0; i < 50 && !(limited.eof() && all.eof()); ++i) collect();

  // the unlimited client got every state: t = 0 (on subscribe) to 10.1 s
  EXPECT_EQ(all_states.size(), 203u);
  EXPECT_EQ(all_states.begin()->first, 0);
  EXPECT_EQ(all_states.rbegin()->first, 10100);
  // the limited one: t = 0, then one every 0.25 simulated seconds (the newest state at each), then the last
  ASSERT_EQ(limited_states.size(), 42u);
  for (std::size_t i = 0; i + 1 < limited_states.size(); ++i) {
    EXPECT_NEAR(limited_states[i].first, 0.25 * static_cast<double>(i), 1e-9);
    // the same state the unlimited client got at that time, byte for byte
    EXPECT_EQ(limited_states[i].second, all_states[std::llround(limited_states[i].first * 1000)]);
  }
  EXPECT_NEAR(limited_states.back().first, 10.1, 1e-9);  // held back at 10.1 (0.1 s after 10.0), sent at the stop
  EXPECT_EQ(limited_states.back().second, all_states[10100]);
  EXPECT_TRUE(stopped);
  // held back and replaced by a newer one: 3 in each of the 40 intervals, and 10.05 s by 10.1 s
  EXPECT_EQ(server.summary()["clients"]["rate_limited"].get<int>(), 40 * 3 + 1);
}

TEST(SubscribeRate, WallClockLimitSendsTheHeldStateWhenTheSimulationPauses) {
  // a display attached to a lockstep run whose controller stops stepping still gets the newest state
  TempDir tmp("rate_wall");
  ServedScenario server(stillWaterScenario(60.0), rateOptions(ClockMode::kLockstep, 60.0), tmp.path / "run");
  LineClient display(server.endpoint("unix:"));
  LineClient ctl(server.endpoint("unix:"));
  display.hello("display", "observer");
  ctl.hello("stepper", "controller");
  display.send({{"type", "subscribe"}, {"topics", {"state"}}, {"max_hz", 0.5}, {"rate_clock", "wall"}});
  auto first = display.readType("state");
  ASSERT_TRUE(first.has_value());
  EXPECT_EQ((*first)["t_s"].get<double>(), 0.0);
  stepAndWait(ctl, 5);  // t = 0.25 s, then nothing moves
  // within 2 s of wall time after the first state the newest one arrives; nothing after it
  std::vector<double> t;
  for (auto m = display.readType("state", 10.0); m; m = display.readType("state", 3.0)) t.push_back((*m)["t_s"].get<double>());
  ASSERT_FALSE(t.empty());
  EXPECT_LE(t.size(), 2u);  // one, or two when the steps came more than 2 s after the subscribe
  EXPECT_NEAR(t.back(), 0.25, 1e-9);
}

TEST(SubscribeRate, FastClockLimitedClientGetsTheIntervalUnlimitedGetsEveryState) {
  TempDir tmp("rate_fast");
  ServiceOptions o = rateOptions(ClockMode::kFast, 3600.0);
  ServedScenario server(stillWaterScenario(3600.0), o, tmp.path / "run");
  LineClient limited(server.endpoint("unix:"));
  LineClient wall(server.endpoint("unix:"));
  LineClient all(server.endpoint("unix:"));
  limited.hello("limited", "observer");
  wall.hello("wall", "observer");
  all.hello("all", "observer");
  limited.send({{"type", "subscribe"}, {"topics", {"state"}}, {"max_hz", 2}, {"rate_clock", "sim"}});
  wall.send({{"type", "subscribe"}, {"topics", {"state"}}, {"max_hz", 20}});  // wall clock: the default
  all.send({{"type", "subscribe"}, {"topics", {"state"}}});
  const auto wall_t0 = std::chrono::steady_clock::now();

  // unlimited: 100 states in a row, not one period missing (100 lines are far below the skip threshold)
  std::vector<double> t_all;
  while (t_all.size() < 100) {
    auto m = all.readType("state", 20.0);
    ASSERT_TRUE(m.has_value());
    t_all.push_back((*m)["t_s"].get<double>());
  }
  for (std::size_t i = 1; i < t_all.size(); ++i) EXPECT_NEAR(t_all[i] - t_all[i - 1], 0.05, 1e-9) << i;

  // limited in simulated time: after the first, exactly one state every 0.5 simulated seconds, the newest
  std::vector<double> t_lim;
  while (t_lim.size() < 12) {
    auto m = limited.readType("state", 20.0);
    ASSERT_TRUE(m.has_value());
    t_lim.push_back((*m)["t_s"].get<double>());
  }
  for (std::size_t i = 1; i < t_lim.size(); ++i) EXPECT_NEAR(t_lim[i] - t_lim[i - 1], 0.5, 1e-9) << i;

  // limited in wall time: never more than 20 a second of the wall time it was read over
  int n_wall = 0;
  double last_t = -1.0;
  while (n_wall < 10) {
    auto m = wall.readType("state", 20.0);
    ASSERT_TRUE(m.has_value());
    const double t = (*m)["t_s"].get<double>();
    EXPECT_GT(t, last_t);
    last_t = t;
    ++n_wall;
  }
  const double window_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_t0).count();
  EXPECT_LE(n_wall - 1, 20.0 * window_s + 1e-9) << "states closer than 1/max_hz of wall time";
}

}  // namespace
}  // namespace asvsim::testing

// The service's sensor topics, world edits with value ids, move_to and the
// seed laser protocol endpoint, as clients see them over real sockets
// (docs/protocol.md sections 4, 5 and 10).

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "asvsim/io/protocol/codec.hpp"
#include "asvsim/io/protocol/laser_codec.hpp"
#include "asvsim/sim/runner.hpp"
#include "service_test_support.hpp"

namespace asvsim::testing {
namespace {

using service::ClockMode;
using service::ServiceOptions;
namespace lp = laser_protocol;

ServiceOptions lockstepOptions() {
  ServiceOptions o;
  o.clock = ClockMode::kLockstep;
  return o;
}

// a client of the seed laser protocol written from docs/protocol.md section 10: raw bytes over the socket
class LaserProtocolClient {
 public:
  explicit LaserProtocolClient(const std::string& unix_path) {
    fd_ = ::socket(AF_UNIX, SOCK_STREAM | SOCK_CLOEXEC, 0);
    sockaddr_un a{};
    a.sun_family = AF_UNIX;
    std::snprintf(a.sun_path, sizeof a.sun_path, "%s", unix_path.c_str());
    ok_ = ::connect(fd_, reinterpret_cast<sockaddr*>(&a), sizeof a) == 0;
  }
  ~LaserProtocolClient() { ::close(fd_); }
  bool ok() const { return ok_; }
  void request(std::uint32_t code) {
    const unsigned char b[4] = {static_cast<unsigned char>(code), static_cast<unsigned char>(code >> 8),
                                static_cast<unsigned char>(code >> 16), static_cast<unsigned char>(code >> 24)};
    ASSERT_EQ(::send(fd_, b, 4, MSG_NOSIGNAL), 4);
  }
  /// Exactly n bytes (empty on timeout or end of stream).
  std::string read(std::size_t n, double timeout_s = 5.0) {
    std::string out;
    const auto until = std::chrono::steady_clock::now() + std::chrono::duration<double>(timeout_s);
    while (out.size() < n) {
      const auto left = std::chrono::duration_cast<std::chrono::milliseconds>(until - std::chrono::steady_clock::now());
      pollfd p{fd_, POLLIN, 0};
      if (left.count() <= 0 || ::poll(&p, 1, static_cast<int>(left.count())) <= 0) return "";
      char buf[8192];
      const ssize_t got = ::recv(fd_, buf, std::min(sizeof buf, n - out.size()), 0);
      if (got <= 0) return "";
      out.append(buf, static_cast<std::size_t>(got));
    }
    return out;
  }
  bool closedByPeer(double timeout_s = 2.0) {
    pollfd p{fd_, POLLIN, 0};
    if (::poll(&p, 1, static_cast<int>(timeout_s * 1000)) <= 0) return false;
    char c;
    return ::recv(fd_, &c, 1, 0) == 0;
  }

 private:
  int fd_ = -1;
  bool ok_ = false;
};

std::uint32_t u32(const std::string& b, std::size_t off) { return lp::readU32(b.data() + off); }
float f32(const std::string& b, std::size_t off) { return lp::readF32(b.data() + off); }

TEST(LaserEndpoint, HandshakeThenRangesEqualTheInProcessLaserAtTheSameTime) {
  const Scenario sc = shipped("scenarios/validation/4.5-sensors.yaml");
  TempDir tmp("laser");
  ServedScenario server(sc, lockstepOptions(), tmp.path / "run");
  const fs::path sock = tmp.path / "run" / "laser.sock";
  ASSERT_TRUE(fs::exists(sock));
  EXPECT_EQ(json::parse(slurp(tmp.path / "run" / "endpoints.json"))["laser_endpoints"][0], "unix:" + sock.string());

  // step 10 control periods (0.5 s) from a controller on the native socket
  LineClient ctl(server.endpoint("unix:"));
  ctl.hello("stepper", "controller");
  ctl.send({{"type", "subscribe"}, {"topics", {"state"}}});
  ASSERT_TRUE(ctl.readType("state"));
  ctl.send({{"type", "step"}, {"count", 10}});
  for (int k = 0; k < 10; ++k) ASSERT_TRUE(ctl.readType("state"));
  ctl.send({{"type", "ping"}, {"id", "barrier"}});
  ASSERT_TRUE(ctl.readType("pong"));

  LaserProtocolClient oa(sock.string());
  ASSERT_TRUE(oa.ok());
  oa.request(1);  // init
  const std::string ready = oa.read(4);
  ASSERT_EQ(ready, std::string("RDY\0", 4));
  oa.request(2);  // parameters
  const std::string params = oa.read(44);
  ASSERT_EQ(params.size(), 44u);
  EXPECT_EQ(params.substr(0, 4), std::string("PRM\0", 4));
  EXPECT_EQ(static_cast<std::int32_t>(u32(params, 4)), 1081);   // num_laser_data
  EXPECT_FLOAT_EQ(f32(params, 8), 0.25f);                       // angle_res
  EXPECT_EQ(static_cast<std::int32_t>(u32(params, 12)), 1080);  // countMax
  EXPECT_EQ(static_cast<std::int32_t>(u32(params, 16)), 0);     // countMin
  EXPECT_FLOAT_EQ(f32(params, 20), -135.0f);                    // laser_min_angle
  EXPECT_FLOAT_EQ(f32(params, 24), 135.0f);                     // laser_max_angle
  EXPECT_EQ(static_cast<std::int32_t>(u32(params, 28)), 540);   // count_zero
  EXPECT_FLOAT_EQ(f32(params, 32), 30.0f);                      // max_range (UTM-30LX)
  EXPECT_FLOAT_EQ(f32(params, 36), 0.001f);                     // range_res
  EXPECT_FLOAT_EQ(f32(params, 40), 40.0f);                      // scanning_frequency
  oa.request(3);  // data
  const std::string data = oa.read(16 + 4 * 1081);
  ASSERT_EQ(data.size(), 16 + 4 * 1081u);
  EXPECT_EQ(data.substr(0, 4), std::string("DAT\0", 4));
  ASSERT_EQ(u32(data, 4), 1081u);
  const std::int64_t t_ns = lp::readI64(data.data() + 8);

  // the same scenario in-process, stepped as far: the same latest scan, range for range
  ScenarioRun run(sc);
  for (int k = 0; k < 10; ++k) run.stepControlPeriod();
  const LaserScan& ref = run.state().sensors[0].laser;
  EXPECT_EQ(t_ns, ref.stamp_ns);
  EXPECT_GT(t_ns, 0);
  ASSERT_EQ(ref.ranges_mm.size(), 1081u);
  int differ = 0, hits = 0;
  for (std::size_t i = 0; i < 1081; ++i) {
    differ += u32(data, 16 + 4 * i) != ref.ranges_mm[i];
    hits += ref.ranges_mm[i] < 30000;
  }
  EXPECT_EQ(differ, 0);
  EXPECT_GT(hits, 100);  // boats and the coast are in view

  // a bad request code: error 1, then the server closes this connection (the others go on)
  oa.request(77);
  const std::string err = oa.read(8);
  ASSERT_EQ(err.size(), 8u);
  EXPECT_EQ(err.substr(0, 4), std::string("ERR\0", 4));
  EXPECT_EQ(u32(err, 4), 1u);
  EXPECT_TRUE(oa.closedByPeer());
  LaserProtocolClient early(sock.string());
  early.request(3);  // data before init
  const std::string e2 = early.read(8);
  ASSERT_EQ(e2.size(), 8u);
  EXPECT_EQ(u32(e2, 4), 2u);
}

TEST(SensorTopics, EveryLaserScanEveryPingAndEachGpsFix) {
  TempDir tmp("sensors");
  ServedScenario server(shipped("scenarios/validation/4.5-sensors.yaml"), lockstepOptions(), tmp.path / "run");
  LineClient c(server.endpoint("unix:"));
  c.hello("sensors", "controller");
  c.send({{"type", "subscribe"}, {"topics", {"state", "laser", "sonar_ping", "sonar_sweep", "gps"}}});
  ASSERT_TRUE(c.readType("state"));
  // a lockstep loop over 4 s: step, read what the period produced up to its state
  int laser = 0, pings = 0, sweeps = 0, gps = 0;
  double last_laser_t = -1.0;
  c.send({{"type", "step"}});
  for (int periods = 1;;) {
    auto m = c.read();
    ASSERT_TRUE(m) << "laser " << laser << " pings " << pings << " sweeps " << sweeps << " gps " << gps;
    const std::string type = (*m)["type"];
    if (type == "laser") {
      ++laser;
      EXPECT_EQ((*m)["ranges_mm"].size(), 1081u);
      EXPECT_EQ((*m)["hits"].size(), 1081u);
      EXPECT_GT((*m)["t_s"].get<double>(), last_laser_t);
      last_laser_t = (*m)["t_s"];
    } else if (type == "sonar_ping") {
      ++pings;
      EXPECT_EQ((*m)["bins"].size(), 100u);
    } else if (type == "sonar_sweep") {
      ++sweeps;
      EXPECT_EQ((*m)["matrix"].size(), 100u * 100u);
    } else if (type == "gps") {
      ++gps;
      EXPECT_NEAR((*m)["lat_deg"].get<double>(), 43.5508, 1e-3);
    } else if (type == "state") {
      if (periods == 80) break;
      ++periods;
      c.send({{"type", "step"}});
    }
  }
  // 40 Hz over 4 s: every scan, not the latest per control period (two per period)
  EXPECT_NEAR(laser, 160, 1);
  EXPECT_NEAR(gps, 4, 1);                  // 1 Hz
  // one ping per echo time (33.3 ms for 25 m), taken on the 10 ms physics steps: one per 40 ms
  const double ping_s = std::ceil(2 * 25.0 / 1500.0 / 0.01) * 0.01;
  EXPECT_NEAR(pings, 4.0 / ping_s, 1.0);
  EXPECT_EQ(sweeps, 1);  // 100 lines x 40 ms: the first sweep completes at 3.96 s
}

TEST(WorldObjects, BoatsAndShallowsAddedMovedRemovedByIdStaleIdsNamed) {
  TempDir tmp("boats");
  ServedScenario server(shipped("scenarios/validation/4.5-sensors.yaml"), lockstepOptions(), tmp.path / "run");
  LineClient c(server.endpoint("unix:"));
  c.hello("editor", "observer");
  c.send({{"type", "subscribe"}, {"topics", {"events"}}});
  ASSERT_TRUE(c.readType("ack"));
  c.send({{"type", "add_boat"}, {"x_m", -30}, {"y_m", 0}, {"heading_deg", 45}, {"speed_mps", 1.5}, {"length_m", 9}});
  auto ack = c.readType("ack");
  ASSERT_TRUE(ack);
  EXPECT_EQ((*ack)["in_reply_to"], "add_boat");
  const std::uint64_t id = (*ack)["id"];
  auto ev = c.readType("events");
  ASSERT_TRUE(ev);
  EXPECT_EQ((*ev)["kind"], "world_edit");
  c.send({{"type", "move_boat"}, {"id", id}, {"x_m", -40}});
  EXPECT_EQ((*c.readType("ack"))["id"], id);
  c.send({{"type", "set_boat_speed"}, {"id", id}, {"speed_mps", 0}});
  EXPECT_EQ((*c.readType("ack"))["in_reply_to"], "set_boat_speed");
  c.send({{"type", "move_boat"}, {"id", id}, {"y_m", 5000}});  // onto land
  auto land = c.readType("error");
  ASSERT_TRUE(land);
  EXPECT_EQ((*land)["field"], "x_m");
  EXPECT_NE((*land)["message"].get<std::string>().find("land"), std::string::npos);
  c.send({{"type", "remove_boat"}, {"id", id}});
  EXPECT_EQ((*c.readType("ack"))["in_reply_to"], "remove_boat");
  c.send({{"type", "remove_boat"}, {"id", id}});  // stale now
  auto stale = c.readType("error");
  ASSERT_TRUE(stale);
  EXPECT_EQ((*stale)["field"], "id");
  EXPECT_EQ((*stale)["in_reply_to"], "remove_boat");
  // a new boat in the freed slot gets a new generation: the old id stays stale
  c.send({{"type", "add_boat"}, {"x_m", -30}, {"y_m", 0}});
  const std::uint64_t id2 = (*c.readType("ack"))["id"];
  EXPECT_NE(id2, id);
  c.send({{"type", "set_boat_speed"}, {"id", id}, {"speed_mps", 1}});
  EXPECT_EQ((*c.readType("error"))["field"], "id");
  c.send({{"type", "add_boat"}, {"x_m", -30}, {"y_m", 0}, {"width_m", 0}});
  EXPECT_EQ((*c.readType("error"))["field"], "width_m");

  // a boat on a route: added like any boat; its speed is the route's
  const json route = {{"points", {{{"x_m", -30}, {"y_m", 0}}, {{"x_m", -60}, {"y_m", 0}, {"speed_mps", 2}}}}};
  c.send({{"type", "add_boat"}, {"route", route}});
  auto route_ack = c.readType("ack");
  ASSERT_TRUE(route_ack);
  const std::uint64_t rid = (*route_ack)["id"];
  c.send({{"type", "set_boat_speed"}, {"id", rid}, {"speed_mps", 1}});
  auto on_route = c.readType("error");
  ASSERT_TRUE(on_route);
  EXPECT_EQ((*on_route)["field"], "id");
  EXPECT_NE((*on_route)["message"].get<std::string>().find("route"), std::string::npos);
  const json stalled = {{"points", {{{"x_m", -30}, {"y_m", 0}}, {{"x_m", -60}, {"y_m", 0}, {"speed_mps", 0}}}}};
  c.send({{"type", "add_boat"}, {"route", stalled}});
  EXPECT_EQ((*c.readType("error"))["field"], "route.points.1.speed_mps");
  const json ashore = {{"points", {{{"x_m", -30}, {"y_m", 0}}, {{"x_m", -30}, {"y_m", 5000}, {"speed_mps", 1}}}}};
  c.send({{"type", "add_boat"}, {"route", ashore}});
  EXPECT_EQ((*c.readType("error"))["field"], "route.points.1.x_m");

  c.send({{"type", "add_shallow"}, {"x_m", -20}, {"y_m", -20}, {"length_m", 8}, {"width_m", 3}, {"depth_m", 0.3}});
  const std::uint64_t sid = (*c.readType("ack"))["id"];
  c.send({{"type", "move_shallow"}, {"id", sid}, {"x_m", -25}, {"axis_deg", 30}});
  EXPECT_EQ((*c.readType("ack"))["in_reply_to"], "move_shallow");
  c.send({{"type", "move_shallow"}, {"id", sid + 1}, {"x_m", -25}});
  EXPECT_EQ((*c.readType("error"))["field"], "id");
  c.send({{"type", "remove_shallow"}, {"id", sid}});
  EXPECT_EQ((*c.readType("ack"))["in_reply_to"], "remove_shallow");
}

TEST(MoveTo, GoesToTheInProcessNavigationAndIsCheckedLikeTheScenario) {
  TempDir tmp("moveto");
  ServedScenario server(shipped("scenarios/validation/4.3-waypoint.yaml"), lockstepOptions(), tmp.path / "run");
  LineClient c(server.endpoint("unix:"));
  c.hello("gui", "observer");
  c.send({{"type", "move_to"}, {"flag", "add_wp"}, {"wp2", {{"x_m", 100}, {"y_m", 300}}}, {"cruise_speed_mps", 1.2},
          {"min_speed_mps", 0.8}, {"tolerance_m", 4}});
  auto ack = c.readType("ack");
  ASSERT_TRUE(ack);
  EXPECT_EQ((*ack)["in_reply_to"], "move_to");
  EXPECT_NE((*ack)["detail"].get<std::string>().find("in-process"), std::string::npos);
  c.send({{"type", "move_to"}, {"wp2", {{"x_m", 1}, {"y_m", 1}}}, {"min_speed_mps", 2}});  // above cruise 1.5
  EXPECT_EQ((*c.readType("error"))["field"], "min_speed_mps");
  c.send({{"type", "move_to"}, {"vessel", 3}, {"wp2", {{"x_m", 1}, {"y_m", 1}}}});
  EXPECT_EQ((*c.readType("error"))["field"], "vessel");
  c.send({{"type", "move_to"}, {"wp2", {{"lat_deg", 43.5508}, {"lon_deg", 10.3100}}}});  // in Livorno, on land
  auto land = c.readType("error");
  ASSERT_TRUE(land);
  EXPECT_EQ((*land)["field"], "wp2");
}

// the `world` topic: the whole world on subscribe, after every edit, and each simulated second
TEST(WorldTopic, BoatsAndShallowsOnSubscribeAfterEditsAndEverySecond) {
  TempDir tmp("world");
  ServedScenario server(shipped("scenarios/validation/4.5-sensors.yaml"), lockstepOptions(), tmp.path / "run");
  LineClient c(server.endpoint("unix:"));
  const json w = c.hello("viewer", "controller");
  EXPECT_NE(std::find(w["topics"].begin(), w["topics"].end(), "world"), w["topics"].end());
  c.send({{"type", "subscribe"}, {"topics", {"world"}}});
  ASSERT_TRUE(c.readType("ack"));
  auto first = c.readType("world");
  ASSERT_TRUE(first);
  EXPECT_EQ((*first)["part"], 0);
  EXPECT_EQ((*first)["parts"], 1);
  EXPECT_EQ((*first)["boat_count"], 3);
  ASSERT_EQ((*first)["boats"].size(), 3u);
  ASSERT_EQ((*first)["shallows"].size(), 1u);
  // the scenario's boats and shallow, field by field
  const json& b2 = (*first)["boats"][2];
  EXPECT_EQ(b2["x_m"], 40.0);
  EXPECT_EQ(b2["y_m"], -25.0);
  EXPECT_EQ(b2["heading_deg"], 180.0);
  EXPECT_EQ(b2["speed_mps"], 1.0);
  EXPECT_EQ(b2["length_m"], 10.0);
  EXPECT_EQ(b2["width_m"], 3.0);
  EXPECT_EQ(b2["height_m"], 1.5);
  EXPECT_EQ(b2["draft_m"], 0.8);
  const json& sh = (*first)["shallows"][0];
  EXPECT_EQ(sh["y_m"], -10.0);
  EXPECT_EQ(sh["length_m"], 6.0);
  EXPECT_EQ(sh["depth_m"], 0.2);
  const std::uint64_t seq0 = (*first)["seq"];

  // an edit: the update follows the ack at once, with the new boat under the ack's id
  c.send({{"type", "add_boat"}, {"x_m", -30}, {"y_m", 0}, {"heading_deg", 45}, {"speed_mps", 0}, {"length_m", 9}});
  auto ack = c.readType("ack");
  ASSERT_TRUE(ack);
  const std::uint64_t id = (*ack)["id"];
  auto after_add = c.readType("world", 2.0);
  ASSERT_TRUE(after_add);
  EXPECT_GT((*after_add)["seq"].get<std::uint64_t>(), seq0);
  ASSERT_EQ((*after_add)["boats"].size(), 4u);
  const json& added = (*after_add)["boats"][3];
  EXPECT_EQ(added["id"], id);
  EXPECT_EQ(added["x_m"], -30.0);
  EXPECT_EQ(added["heading_deg"], 45.0);
  EXPECT_EQ(added["length_m"], 9.0);
  c.send({{"type", "move_boat"}, {"id", id}, {"x_m", -42.5}, {"y_m", 3.25}});
  ASSERT_TRUE(c.readType("ack"));
  auto after_move = c.readType("world", 2.0);
  ASSERT_TRUE(after_move);
  EXPECT_EQ((*after_move)["boats"][3]["x_m"], -42.5);
  EXPECT_EQ((*after_move)["boats"][3]["y_m"], 3.25);
  c.send({{"type", "add_shallow"}, {"x_m", -20}, {"y_m", -20}, {"axis_deg", 30}, {"length_m", 8}, {"width_m", 3}, {"depth_m", 0.3}});
  const std::uint64_t sid = (*c.readType("ack"))["id"];
  auto after_shallow = c.readType("world", 2.0);
  ASSERT_TRUE(after_shallow);
  ASSERT_EQ((*after_shallow)["shallows"].size(), 2u);
  EXPECT_EQ((*after_shallow)["shallows"][1]["id"], sid);
  EXPECT_NEAR((*after_shallow)["shallows"][1]["axis_deg"].get<double>(), 30.0, 1e-12);
  c.send({{"type", "remove_boat"}, {"id", id}});
  ASSERT_TRUE(c.readType("ack"));
  auto after_remove = c.readType("world", 2.0);
  ASSERT_TRUE(after_remove);
  EXPECT_EQ((*after_remove)["boats"].size(), 3u);

  // one simulated second of lockstep (20 control periods): one periodic update; the moving boat sailed 1 m south
  c.send({{"type", "step"}, {"count", 20}});
  auto periodic = c.readType("world", 5.0);
  ASSERT_TRUE(periodic);
  EXPECT_NEAR((*periodic)["t_s"].get<double>(), 1.0, 1e-9);
  EXPECT_NEAR((*periodic)["boats"][2]["x_m"].get<double>(), 39.0, 1e-9);
  EXPECT_NEAR((*periodic)["boats"][2]["y_m"].get<double>(), -25.0, 1e-9);
  // and none in between: the next comes with the next second
  c.send({{"type", "step"}, {"count", 19}});
  c.send({{"type", "ping"}, {"id", "barrier"}});
  for (auto m = c.read(); m; m = c.read()) {
    EXPECT_NE((*m)["type"], "world");
    if ((*m)["type"] == "pong") break;
  }
}

// the run's own events (here a fault's start and end) go to `events` subscribers with where and what
TEST(RunEvents, FaultsArePublishedWithWhereAndWhat) {
  TempDir tmp("runevents");
  const Scenario sc = parseScenario(R"(name: run-events
duration_s: 10
world: {map: none}
vessel:
  name: v
  initial: {x_m: 3, y_m: -2}
  control: {mode: direct, rudder_deg: 0, nL_rpm: 0, nR_rpm: 0}
faults:
  - {kind: rudder_jammed, t_s: 0.5, duration_s: 0.25, angle_deg: 10}
)", "<test>");
  ServedScenario server(sc, lockstepOptions(), tmp.path / "run");
  LineClient c(server.endpoint("unix:"));
  c.hello("watcher", "controller");
  c.send({{"type", "subscribe"}, {"topics", {"events", "state"}}});
  ASSERT_TRUE(c.readType("ack"));
  c.send({{"type", "step"}, {"count", 20}});
  auto start = c.readType("events");
  ASSERT_TRUE(start);
  // the state at the end of the same control period (0.5 -> 0.55 s): the event came before it
  auto state = c.readType("state");
  ASSERT_TRUE(state);
  EXPECT_NEAR((*state)["t_s"].get<double>(), 0.55, 1e-9);
  EXPECT_EQ((*start)["kind"], "fault_start");
  EXPECT_NEAR((*start)["t_s"].get<double>(), 0.5, 1e-9);
  EXPECT_EQ((*start)["vessel"], 0);
  EXPECT_EQ((*start)["other"], "rudder_jammed at 10 deg");
  // where the vessel was (the automatic current has moved it from its start at 3, -2)
  EXPECT_NEAR((*start)["x_m"].get<double>(), (*state)["x_m"].get<double>(), 0.05);
  EXPECT_NEAR((*start)["y_m"].get<double>(), (*state)["y_m"].get<double>(), 0.05);
  auto end = c.readType("events");
  ASSERT_TRUE(end);
  EXPECT_EQ((*end)["kind"], "fault_end");
  EXPECT_NEAR((*end)["t_s"].get<double>(), 0.75, 1e-9);
}

// a world larger than one line: the parts come in order, each under the line limit, and add up
TEST(WorldTopic, AWorldOfTwoThousandBoatsComesInPartsThatAddUp) {
  TempDir tmp("worldparts");
  std::string yaml = "name: many-boats\nduration_s: 10\nworld:\n  map: none\n  boats:\n";
  for (int i = 0; i < 2000; ++i)
    yaml += "    - {x_m: " + std::to_string(100 + 12 * (i % 50)) + ".125, y_m: " + std::to_string(-300 + 12 * (i / 50)) +
            ".5, heading_deg: " + std::to_string(i % 360) + ", speed_mps: 1.25}\n";
  yaml += "vessel: {name: v, control: {mode: direct, rudder_deg: 0, nL_rpm: 0, nR_rpm: 0}}\n";
  ServedScenario server(parseScenario(yaml, "<test>"), lockstepOptions(), tmp.path / "run");
  LineClient c(server.endpoint("unix:"));
  c.hello("viewer", "controller");
  c.send({{"type", "subscribe"}, {"topics", {"world"}}});
  ASSERT_TRUE(c.readType("ack"));
  c.send({{"type", "step"}, {"count", 20}});  // and the update of t = 1 s
  protocol::WorldAssembler assembler;
  std::vector<protocol::WorldReport> updates;
  std::size_t parts = 0, next = 0;
  while (updates.size() < 2) {
    auto line = c.readLine(5.0);
    ASSERT_TRUE(line);
    EXPECT_LE(line->size(), protocol::kMaxLineBytes);
    auto part = protocol::decodeWorldPart(*line);
    ASSERT_TRUE(part) << line->substr(0, 80);
    EXPECT_EQ(part->part, next);  // in order, none left out
    next = part->part + 1 == part->parts ? 0 : next + 1;
    ++parts;
    if (auto whole = assembler.feed(std::move(*part))) updates.push_back(std::move(*whole));
  }
  EXPECT_GT(parts, 2u * 2u);  // 2000 boats do not fit one line
  ASSERT_EQ(updates[0].boats.size(), 2000u);
  EXPECT_EQ(updates[0].t_s, 0.0);
  EXPECT_EQ(updates[0].boats[1999].now.x_m, 100 + 12 * 49 + 0.125);
  EXPECT_EQ(updates[0].boats[1999].now.y_m, -300 + 12 * 39 + 0.5);
  ASSERT_EQ(updates[1].boats.size(), 2000u);
  EXPECT_NEAR(updates[1].t_s, 1.0, 1e-9);
  EXPECT_GT(updates[1].seq, updates[0].seq);
  // one second at 1.25 m/s along its heading
  const BoatDef& b = updates[1].boats[90].now;
  EXPECT_NEAR(b.x_m - updates[0].boats[90].now.x_m, 1.25 * std::cos(b.heading_rad), 1e-9);
  EXPECT_NEAR(b.y_m - updates[0].boats[90].now.y_m, 1.25 * std::sin(b.heading_rad), 1e-9);
}

}  // namespace
}  // namespace asvsim::testing

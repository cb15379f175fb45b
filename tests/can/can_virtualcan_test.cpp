// The hybrid configuration over Qt's virtual CAN bus, two processes: this test
// plays the vessel's navigation on the bus (QCanBus, virtualcan plugin; the
// test owns the bus server, support/can_peer.hpp) and runs
// `asvsim serve --can virtualcan:tcp://127.0.0.1:PORT/can0` as a child.
// The navigation sends rudder/rpm frames and the vessel turns to starboard;
// the state frames, decoded with docs/asvsim.dbc, equal the simulated state
// of the same instant (timeseries.csv, by the t_ms signal); when the commands
// stop, the command timeout stops the motors; bad frames (another id, the
// command id with a wrong length or in the 29-bit format) are counted and
// logged.

#include <gtest/gtest.h>

#include <QCoreApplication>

#include <map>
#include <sstream>

#include "can/dbc.hpp"
#include "service/service_test_support.hpp"
#include "support/can_peer.hpp"

namespace asvsim::testing {
namespace {

const std::string kScenario = std::string(ASVSIM_SOURCE_DIR) + "/scenarios/validation/4.1-autopilot.yaml";

// `asvsim serve 4.1-autopilot.yaml --can virtualcan:URL --can-timeout 0.5 ...`, ending by itself
std::vector<std::string> serveOnBus(const VirtualCanPeer& bus, const fs::path& run, const char* duration_s,
                                    const std::vector<std::string>& more = {}) {
  std::vector<std::string> argv{ASVSIM_CLI, "serve", kScenario, "--can", "virtualcan:" + bus.url(), "--duration",
                                duration_s, "--max-wall", "40", "--can-timeout", "0.5", "--run-dir", run.string()};
  argv.insert(argv.end(), more.begin(), more.end());
  return argv;
}

// runs the bus's events until the served run ends by itself, calling `each` every period_s; kills it
// after timeout_s
void runUntilExit(Process& serve, double timeout_s, double period_s, const std::function<void()>& each = {}) {
  const auto until = std::chrono::steady_clock::now() + std::chrono::duration<double>(timeout_s);
  while (!serve.waitExit(0.0) && std::chrono::steady_clock::now() < until) {
    if (each) each();
    pumpEvents(period_s);
  }
  serve.kill();
}

// Each test: its own QCoreApplication (Qt's virtualcan plugin keeps its bus
// client per process, and ctest runs each test in a process of its own), the
// frames of docs/asvsim.dbc, and the bus with this test as the navigation.
class CanVirtualcan : public ::testing::Test {
 protected:
  void SetUp() override {
    if (!haveVirtualCan()) GTEST_SKIP() << "no virtualcan plugin";
    ASSERT_TRUE(cmd && att);
    bus = std::make_unique<VirtualCanPeer>();
    ASSERT_TRUE(bus->connected()) << bus->error();
  }

  int argc_ = 1;
  char name_[20] = "can_virtualcan_test";
  char* argv_[2] = {name_, nullptr};
  QCoreApplication app_{argc_, argv_};
  const std::vector<can::FrameLayout> dbc = readDbc(std::string(ASVSIM_SOURCE_DIR) + "/docs/asvsim.dbc");
  const can::FrameLayout* cmd = findFrame(dbc, 0x100);
  const can::FrameLayout* att = findFrame(dbc, 0x202);
  std::unique_ptr<VirtualCanPeer> bus;
};

TEST_F(CanVirtualcan, NavigationOnTheBusDrivesTheVesselAndReadsItsState) {
  // one state per simulated instant, assembled from the three frames
  CanStateRecords st{findFrame(dbc, 0x200), findFrame(dbc, 0x201), att};
  ASSERT_TRUE(st.position && st.motion);
  const std::vector<std::map<std::string, double>>& states = st.records;
  bus->onFrame([&](const QCanBusFrame& f) { st.add(f); });

  TempDir tmp("can");
  const fs::path run = tmp.path / "run";
  const fs::path log = tmp.path / "serve.log";
  Process serve(serveOnBus(*bus, run, "9"), log);

  // the navigation starts once the simulator is on the bus
  for (int i = 0; i < 1000 && states.empty(); ++i) pumpEvents(0.01);
  ASSERT_FALSE(states.empty()) << slurp(log);
  bus->send(0x123, can::Payload(8, 0));                      // someone else's id
  bus->send(cmd->id, can::Payload(5, 0));                    // the command id with a wrong length
  QCanBusFrame ext = canFrame(cmd->id, can::Payload(8, 0));  // the command id in the 29-bit format
  ext.setExtendedFrameFormat(true);
  bus->device().writeFrame(ext);
  const can::Payload go = can::encodeFrame(*cmd, {{"rudder_deg", 20.0}, {"nl_rpm", 600.0}, {"nr_rpm", 600.0}});
  const auto until = std::chrono::steady_clock::now() + std::chrono::seconds(4);
  int sent = 0;
  while (std::chrono::steady_clock::now() < until) {
    if (bus->send(cmd->id, go)) ++sent;
    pumpEvents(0.05);
  }
  const std::size_t states_when_stopped = states.size();
  // then silence: the command timeout must stop the motors; the run ends by itself (duration 9 s)
  runUntilExit(serve, 30.0, 0.01);
  bus->close();
  pumpEvents(0.05);
  ASSERT_EQ(serve.exitCode(), 0) << slurp(log);

  const auto rows = readTimeseriesByMs(run / "timeseries.csv");
  const json sum = json::parse(slurp(run / "summary.json"));
  ASSERT_TRUE(sum.contains("adapters")) << sum.dump();
  const json& ad = sum["adapters"][0];
  EXPECT_EQ(ad["kind"], "can");
  EXPECT_EQ(ad["drops"], 3) << ad.dump();
  // each drop is logged with the frame's id, length and why
  const std::string serve_log = slurp(log);
  EXPECT_NE(serve_log.find("frame id 0x123 with 8 bytes dropped: not the command id (1 so far)"), std::string::npos) << serve_log;
  EXPECT_NE(serve_log.find("frame id 0x100 with 5 bytes dropped: wrong length (2 so far)"), std::string::npos) << serve_log;
  EXPECT_NE(serve_log.find("frame id 0x100 with 8 bytes dropped: not the command id (3 so far)"), std::string::npos) << serve_log;
  EXPECT_GE(ad["rx"].get<int>(), sent - 5) << ad.dump();
  EXPECT_GE(ad["tx"].get<int>(), 3 * 150);

  // every decoded state equals the simulated state at its t_ms
  int compared = 0;
  for (const auto& s : states) {
    const auto it = rows.find(std::llround(s.at("t_ms")));
    if (it == rows.end()) continue;
    const auto& r = it->second;
    EXPECT_NEAR(s.at("lat_deg"), r.at("lat_deg"), 0.6e-7);
    EXPECT_NEAR(s.at("lon_deg"), r.at("lon_deg"), 0.6e-7);
    EXPECT_NEAR(s.at("heading_deg"), r.at("heading_deg"), 0.006);
    EXPECT_NEAR(s.at("surge_mps"), r.at("u_mps"), 0.0006);
    EXPECT_NEAR(s.at("yaw_rate_dps"), r.at("r_dps"), 0.006);
    EXPECT_NEAR(s.at("flow_mps"), r.at("uflow_mps"), 0.0006);
    EXPECT_NEAR(s.at("pitch_deg"), r.at("pitch_deg"), 0.006);
    EXPECT_NEAR(s.at("roll_deg"), r.at("roll_deg"), 0.006);
    ++compared;
  }
  EXPECT_GE(compared, 100);

  // the vessel obeyed the bus: rudder 20 deg, 600 rpm, turning to starboard (the scenario's autopilot held 0 deg)
  ASSERT_GT(states_when_stopped, 10u);
  const auto& at_stop = states[states_when_stopped - 1];
  const auto& r_stop = rows.at(std::llround(at_stop.at("t_ms")));
  EXPECT_NEAR(r_stop.at("rudder_deg"), 20.0, 1e-6);
  EXPECT_NEAR(r_stop.at("nl_rpm"), 600.0, 1.0);
  EXPECT_GT(at_stop.at("yaw_rate_dps"), 5.0);
  EXPECT_GT(at_stop.at("heading_deg"), 20.0);
  EXPECT_LT(at_stop.at("heading_deg"), 180.0);
  // ... and stopped when the commands did: motors and rudder 0 at the end, with the event
  const auto& last = rows.rbegin()->second;
  EXPECT_NEAR(last.at("nl_rpm"), 0.0, 1.0);
  EXPECT_NEAR(last.at("nr_rpm"), 0.0, 1.0);
  EXPECT_NEAR(last.at("rudder_deg"), 0.0, 1e-6);
  EXPECT_NE(slurp(log).find("command_timeout"), std::string::npos) << slurp(log);
}

// A `can_node_silent` scenario fault (docs/scenarios.md, Faults): from t = 2 s
// for 1.5 s the simulator's CAN node neither sends its state frames nor takes
// the navigation's commands (direction both). The navigation keeps sending;
// on the bus the state frames stop and come back, the vessel's command times
// out and resumes, and the event log has the fault's start and end around it.
TEST_F(CanVirtualcan, NodeSilentFaultStopsStateFramesAndCommands) {
  std::vector<long long> state_ms;  // t_ms of every attitude frame
  bus->onFrame([&](const QCanBusFrame& f) {
    if (f.frameId() != att->id) return;
    const QByteArray b = f.payload();
    state_ms.push_back(std::llround(can::decodeSignal(*att->find("t_ms"), can::Payload(b.begin(), b.end()))));
  });

  TempDir tmp("can_silent");
  const fs::path run = tmp.path / "run";
  const fs::path log = tmp.path / "serve.log";
  Process serve(serveOnBus(*bus, run, "6",
                           {"--set", "faults=[{kind: can_node_silent, t_s: 2, duration_s: 1.5, direction: both}]"}),
                log);
  for (int i = 0; i < 1000 && state_ms.empty(); ++i) pumpEvents(0.01);
  ASSERT_FALSE(state_ms.empty()) << slurp(log);
  // the navigation sends 600/600 rpm at 20 Hz until the run ends
  const can::Payload go = can::encodeFrame(*cmd, {{"rudder_deg", 0.0}, {"nl_rpm", 600.0}, {"nr_rpm", 600.0}});
  runUntilExit(serve, 100.0, 0.05, [&] { bus->send(cmd->id, go); });
  bus->close();
  ASSERT_EQ(serve.exitCode(), 0) << slurp(log);

  // no state frame while the node is silent (the fault starts with the period after t = 2.00 and ends with
  // the period after t = 3.50), and frames on both sides of the gap
  int before = 0, during = 0, after = 0;
  for (const long long t : state_ms) {
    if (t <= 2000) ++before;
    else if (t < 3550) ++during;
    else ++after;
  }
  EXPECT_GT(before, 10);
  EXPECT_EQ(during, 0);
  EXPECT_GT(after, 10);
  // the deaf node timed the commands out (motors 0) and took them again after the fault
  const auto rows = readTimeseriesByMs(run / "timeseries.csv");
  EXPECT_NEAR(rows.at(1800).at("nl_rpm"), 600.0, 1.0);
  EXPECT_NEAR(rows.at(3300).at("nl_rpm"), 0.0, 1.0);
  EXPECT_NEAR(rows.at(5000).at("nl_rpm"), 600.0, 1.0);
  // the event log, in order
  const json sum = json::parse(slurp(run / "summary.json"));
  std::vector<std::string> kinds;
  for (const json& e : sum["events"]) {
    const std::string k = e["kind"];
    if (k == "fault_start" || k == "fault_end") {
      EXPECT_EQ(e["detail"].get<std::string>().rfind("can_node_silent both", 0), 0u) << e.dump();
      EXPECT_EQ(e["vessel"], 0);
    }
    if (k == "fault_start" || k == "fault_end" || k == "command_timeout" || k == "command_resumed") kinds.push_back(k);
  }
  EXPECT_EQ(kinds, (std::vector<std::string>{"fault_start", "command_timeout", "fault_end", "command_resumed"}));
  EXPECT_NE(slurp(log).find("can_node_silent fault over: 90 state frames not sent"), std::string::npos) << slurp(log);
}

TEST(CanCli, BadBusAndLayoutAreBadFlags) {
  TempDir tmp("can_cli");
  const fs::path err = tmp.path / "err.txt";
  const auto runCli = [&](const std::string& args) { return serveExitCode(kScenario, tmp.path / "run", args, err); };
  EXPECT_EQ(runCli("--can nosuchplugin:can0"), 2);
  EXPECT_NE(slurp(err).find("no CAN plugin \"nosuchplugin\""), std::string::npos) << slurp(err);
  EXPECT_EQ(runCli("--can can0"), 2);
  EXPECT_NE(slurp(err).find("expected PLUGIN:INTERFACE"), std::string::npos) << slurp(err);
  const fs::path cfg = tmp.path / "can.yaml";
  std::ofstream(cfg) << "can:\n  frames:\n    command: {idd: 1}\n";
  EXPECT_EQ(runCli("--can virtualcan:can0 --can-config " + cfg.string()), 2);
  EXPECT_NE(slurp(err).find("can.frames.command.idd: unknown key"), std::string::npos) << slurp(err);
  std::ofstream(cfg) << "can:\n  state_hz: -1\n";
  EXPECT_EQ(runCli("--can virtualcan:can0 --can-config " + cfg.string()), 2);
  EXPECT_NE(slurp(err).find("state_hz must be >= 0"), std::string::npos) << slurp(err);
  // the vessel on the bus must exist, and each --can-vessel needs its --can
  EXPECT_EQ(runCli("--can virtualcan:can0 --can-vessel 3"), 2);
  EXPECT_NE(slurp(err).find("can virtualcan:can0: vessel 3 is not in the scenario (it has 1)"), std::string::npos)
      << slurp(err);
  EXPECT_EQ(runCli("--can virtualcan:can0 --can-vessel 0 --can-vessel 0"), 2);
  EXPECT_NE(slurp(err).find("--can-vessel: 2 given for 1 --can bus(es)"), std::string::npos) << slurp(err);
  // two buses on one vessel: refused like CAN and ArduPilot on one vessel
  EXPECT_EQ(runCli("--can virtualcan:can0 --can virtualcan:can1"), 2);
  EXPECT_NE(slurp(err).find("would both command vessel 0"), std::string::npos) << slurp(err);
}

}  // namespace
}  // namespace asvsim::testing

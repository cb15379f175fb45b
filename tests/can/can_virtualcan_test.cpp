// The hybrid configuration over Qt's virtual CAN bus, two processes: this test
// plays the vessel's navigation on the bus (QCanBus, virtualcan plugin) and
// runs `asvsim serve --can virtualcan:tcp://127.0.0.1:PORT/can0` as a child.
// The virtualcan plugin's bus is a TCP server that the first device opened on
// a machine starts; the test opens its device first, on a free private port,
// so it owns the server and it goes away with the test (no shared 35468).
// The navigation sends rudder/rpm frames and the vessel turns to starboard;
// the state frames, decoded with docs/asvsim.dbc, equal the simulated state
// of the same instant (timeseries.csv, by the t_ms signal); when the commands
// stop, the command timeout stops the motors; bad frames (another id, the
// command id with a wrong length or in the 29-bit format) are counted and
// logged.

#include <gtest/gtest.h>

#include <QCanBus>
#include <QCanBusDevice>
#include <QCanBusFrame>
#include <QCoreApplication>

#include <map>
#include <sstream>

#include "can/dbc.hpp"
#include "service/service_test_support.hpp"

namespace asvsim::testing {
namespace {

void pump(double seconds) {
  const auto until = std::chrono::steady_clock::now() + std::chrono::duration<double>(seconds);
  while (std::chrono::steady_clock::now() < until) {
    QCoreApplication::processEvents(QEventLoop::AllEvents, 5);
    std::this_thread::sleep_for(std::chrono::milliseconds(1));
  }
}

QCanBusFrame frame(std::uint32_t id, const can::Payload& p) {
  return QCanBusFrame(id, QByteArray(reinterpret_cast<const char*>(p.data()), static_cast<qsizetype>(p.size())));
}

TEST(CanVirtualcan, NavigationOnTheBusDrivesTheVesselAndReadsItsState) {
  int argc = 1;
  char name[] = "can_virtualcan_test";
  char* argv[] = {name, nullptr};
  QCoreApplication app(argc, argv);
  if (!QCanBus::instance()->plugins().contains("virtualcan")) GTEST_SKIP() << "no virtualcan plugin";

  const auto dbc = readDbc(std::string(ASVSIM_SOURCE_DIR) + "/docs/asvsim.dbc");
  const can::FrameLayout* cmd = findFrame(dbc, 0x100);
  const can::FrameLayout* pos = findFrame(dbc, 0x200);
  const can::FrameLayout* mot = findFrame(dbc, 0x201);
  const can::FrameLayout* att = findFrame(dbc, 0x202);
  ASSERT_TRUE(cmd && pos && mot && att);

  const std::string url = "tcp://127.0.0.1:" + std::to_string(freeLoopbackPort(SOCK_STREAM)) + "/can0";
  QString err;
  std::unique_ptr<QCanBusDevice> bus(QCanBus::instance()->createDevice("virtualcan", QString::fromStdString(url), &err));
  ASSERT_TRUE(bus) << err.toStdString();
  ASSERT_TRUE(bus->connectDevice());
  for (int i = 0; i < 400 && bus->state() != QCanBusDevice::ConnectedState; ++i) pump(0.005);
  ASSERT_EQ(bus->state(), QCanBusDevice::ConnectedState);

  // one state per simulated instant, assembled from the three frames
  std::map<std::uint32_t, can::Payload> latest;
  std::vector<std::map<std::string, double>> states;
  QObject::connect(bus.get(), &QCanBusDevice::framesReceived, [&] {
    for (const QCanBusFrame& f : bus->readAllFrames()) {
      const QByteArray b = f.payload();
      latest[f.frameId()] = can::Payload(b.begin(), b.end());
      if (f.frameId() != att->id || !latest.count(pos->id) || !latest.count(mot->id)) continue;
      std::map<std::string, double> s;
      for (const can::FrameLayout* fl : {pos, mot, att})
        for (const can::Signal& sig : fl->signal_defs) s[sig.name] = can::decodeSignal(sig, latest[fl->id]);
      states.push_back(s);
    }
  });

  TempDir tmp("can");
  const fs::path run = tmp.path / "run";
  const fs::path log = tmp.path / "serve.log";
  const std::string scen = std::string(ASVSIM_SOURCE_DIR) + "/scenarios/validation/4.1-autopilot.yaml";
  std::fflush(nullptr);
  const pid_t pid = ::fork();
  if (pid == 0) {
    if (FILE* f = std::freopen(log.c_str(), "w", stderr)) (void)f;
    ::execl(ASVSIM_CLI, ASVSIM_CLI, "serve", scen.c_str(), "--can", ("virtualcan:" + url).c_str(), "--duration", "9",
            "--max-wall", "40", "--can-timeout", "0.5", "--run-dir", run.c_str(), static_cast<char*>(nullptr));
    ::_exit(127);
  }

  // the navigation starts once the simulator is on the bus
  for (int i = 0; i < 1000 && states.empty(); ++i) pump(0.01);
  ASSERT_FALSE(states.empty()) << slurp(log);
  bus->writeFrame(frame(0x123, can::Payload(8, 0)));        // someone else's id
  bus->writeFrame(frame(cmd->id, can::Payload(5, 0)));      // the command id with a wrong length
  QCanBusFrame ext = frame(cmd->id, can::Payload(8, 0));    // the command id in the 29-bit format
  ext.setExtendedFrameFormat(true);
  bus->writeFrame(ext);
  const can::Payload go = can::encodeFrame(*cmd, {{"rudder_deg", 20.0}, {"nl_rpm", 600.0}, {"nr_rpm", 600.0}});
  const auto until = std::chrono::steady_clock::now() + std::chrono::seconds(4);
  int sent = 0;
  while (std::chrono::steady_clock::now() < until) {
    if (bus->writeFrame(frame(cmd->id, go))) ++sent;
    pump(0.05);
  }
  const std::size_t states_when_stopped = states.size();
  // then silence: the command timeout must stop the motors; the run ends by itself (duration 9 s)
  int status = 0;
  for (int i = 0; i < 3000 && ::waitpid(pid, &status, WNOHANG) != pid; ++i) pump(0.01);
  if (::waitpid(pid, &status, WNOHANG) == 0) {
    ::kill(pid, SIGKILL);
    ::waitpid(pid, &status, 0);
  }
  bus->disconnectDevice();
  pump(0.05);
  ASSERT_TRUE(WIFEXITED(status) && WEXITSTATUS(status) == 0) << slurp(log);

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

// (Each TEST here needs its own process — Qt's virtualcan plugin keeps its bus
// client per process — as ctest runs them: one process per test.)
// A `can_node_silent` scenario fault (docs/scenarios.md, Faults): from t = 2 s
// for 1.5 s the simulator's CAN node neither sends its state frames nor takes
// the navigation's commands (direction both). The navigation keeps sending;
// on the bus the state frames stop and come back, the vessel's command times
// out and resumes, and the event log has the fault's start and end around it.
TEST(CanVirtualcan, NodeSilentFaultStopsStateFramesAndCommands) {
  int argc = 1;
  char name[] = "can_virtualcan_test";
  char* argv[] = {name, nullptr};
  QCoreApplication app(argc, argv);
  if (!QCanBus::instance()->plugins().contains("virtualcan")) GTEST_SKIP() << "no virtualcan plugin";
  const auto dbc = readDbc(std::string(ASVSIM_SOURCE_DIR) + "/docs/asvsim.dbc");
  const can::FrameLayout* cmd = findFrame(dbc, 0x100);
  const can::FrameLayout* att = findFrame(dbc, 0x202);
  ASSERT_TRUE(cmd && att);
  const std::string url = "tcp://127.0.0.1:" + std::to_string(freeLoopbackPort(SOCK_STREAM)) + "/can0";
  QString err;
  std::unique_ptr<QCanBusDevice> bus(QCanBus::instance()->createDevice("virtualcan", QString::fromStdString(url), &err));
  ASSERT_TRUE(bus) << err.toStdString();
  ASSERT_TRUE(bus->connectDevice());
  for (int i = 0; i < 400 && bus->state() != QCanBusDevice::ConnectedState; ++i) pump(0.005);
  ASSERT_EQ(bus->state(), QCanBusDevice::ConnectedState);
  std::vector<long long> state_ms;  // t_ms of every attitude frame
  QObject::connect(bus.get(), &QCanBusDevice::framesReceived, [&] {
    for (const QCanBusFrame& f : bus->readAllFrames()) {
      if (f.frameId() != att->id) continue;
      const QByteArray b = f.payload();
      state_ms.push_back(std::llround(can::decodeSignal(*att->find("t_ms"), can::Payload(b.begin(), b.end()))));
    }
  });

  TempDir tmp("can_silent");
  const fs::path run = tmp.path / "run";
  const fs::path log = tmp.path / "serve.log";
  const std::string scen = std::string(ASVSIM_SOURCE_DIR) + "/scenarios/validation/4.1-autopilot.yaml";
  std::fflush(nullptr);
  const pid_t pid = ::fork();
  if (pid == 0) {
    if (FILE* f = std::freopen(log.c_str(), "w", stderr)) (void)f;
    ::execl(ASVSIM_CLI, ASVSIM_CLI, "serve", scen.c_str(), "--can", ("virtualcan:" + url).c_str(), "--duration", "6",
            "--max-wall", "40", "--can-timeout", "0.5", "--run-dir", run.c_str(), "--set",
            "faults=[{kind: can_node_silent, t_s: 2, duration_s: 1.5, direction: both}]", static_cast<char*>(nullptr));
    ::_exit(127);
  }
  for (int i = 0; i < 1000 && state_ms.empty(); ++i) pump(0.01);
  ASSERT_FALSE(state_ms.empty()) << slurp(log);
  // the navigation sends 600/600 rpm at 20 Hz until the run ends
  const can::Payload go = can::encodeFrame(*cmd, {{"rudder_deg", 0.0}, {"nl_rpm", 600.0}, {"nr_rpm", 600.0}});
  int status = 0;
  for (int i = 0; i < 2000 && ::waitpid(pid, &status, WNOHANG) != pid; ++i) {
    bus->writeFrame(frame(cmd->id, go));
    pump(0.05);
  }
  if (::waitpid(pid, &status, WNOHANG) == 0) {
    ::kill(pid, SIGKILL);
    ::waitpid(pid, &status, 0);
  }
  bus->disconnectDevice();
  ASSERT_TRUE(WIFEXITED(status) && WEXITSTATUS(status) == 0) << slurp(log);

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
  const std::string scen = std::string(ASVSIM_SOURCE_DIR) + "/scenarios/validation/4.1-autopilot.yaml";
  const fs::path err = tmp.path / "err.txt";
  const auto runCli = [&](const std::string& args) {
    const int st = std::system((std::string(ASVSIM_CLI) + " serve " + scen + " --clock fast --duration 1 --run-dir " +
                                (tmp.path / "run").string() + " " + args + " 2>" + err.string() + " >/dev/null")
                                   .c_str());
    return WIFEXITED(st) ? WEXITSTATUS(st) : -1;
  };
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
  EXPECT_NE(slurp(err).find("vessel 3 is not in the scenario (it has 1)"), std::string::npos) << slurp(err);
  EXPECT_EQ(runCli("--can virtualcan:can0 --can-vessel 0 --can-vessel 0"), 2);
  EXPECT_NE(slurp(err).find("--can-vessel: 2 given for 1 --can bus(es)"), std::string::npos) << slurp(err);
  // two buses on one vessel: refused like CAN and ArduPilot on one vessel
  EXPECT_EQ(runCli("--can virtualcan:can0 --can virtualcan:can1"), 2);
  EXPECT_NE(slurp(err).find("would both command vessel 0"), std::string::npos) << slurp(err);
}

}  // namespace
}  // namespace asvsim::testing

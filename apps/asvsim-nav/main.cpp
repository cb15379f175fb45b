// asvsim-nav: the reference navigation as its own process (the thesis's
// Manager/Navigation role, docs/architecture.md "Process view"). A thin client
// of the native protocol (docs/protocol.md): it connects to `asvsim serve`,
// says hello as a controller, subscribes to `state` and `move_to` (and
// `laser` when the scenario turns the avoidance on), runs the
// core NavigationController on every state of its vessel and answers with
// `actuators`. In lockstep those answers step the simulation.
//
// The vessel's parameters, the gains and the navigation parameters come from
// the same scenario file the server runs; the mission from that scenario, a
// JSON Lines file of move_to messages (--mission), and any move_to the
// server forwards. Exit codes: 0 the server closed the connection, 1 a
// run-time failure (cannot connect), 2 bad input.

#include <arpa/inet.h>
#include <netinet/in.h>
#include <netinet/tcp.h>
#include <poll.h>
#include <signal.h>
#include <sys/socket.h>
#include <sys/un.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <memory>
#include <optional>
#include <string>
#include <thread>
#include <vector>

#include <CLI/CLI.hpp>
#include <cerrno>
#include <cstring>

#include "asvsim/core/units.hpp"
#include "asvsim/io/protocol/access_token.hpp"
#include "asvsim/io/protocol/codec.hpp"
#include "asvsim/io/protocol/server_decode.hpp"
#include "asvsim/navigation/navigation_controller.hpp"
#include "asvsim/scenario/scenario.hpp"
#include "asvsim/scenario/vessel_index.hpp"
#include "asvsim/sensors/sensor_view.hpp"
#include "asvsim/sim/controller_factory.hpp"
#include "asvsim/sim/simulation.hpp"

namespace {

namespace proto = asvsim::protocol;

constexpr int kExitRuntime = 1;
constexpr int kExitBadInput = 2;

struct Args {
  std::string connect;
  std::string scenario;
  std::vector<std::string> overrides;
  std::size_t vessel = 0;
  std::string mission;
  bool no_mission = false;
  std::string source = "nav";
  int priority = 0;
  double connect_timeout_s = 10.0;
  std::string token_file;
  bool quiet = false;
};

// the access token: --token-file, else the one `asvsim serve --nav` put in the environment (then
// removed, so nothing this program starts inherits it); empty: none (enough on a Unix-domain socket)
std::optional<std::string> accessToken(const std::string& token_file) {
  if (!token_file.empty()) return proto::readTokenFile(token_file);
  const char* env = std::getenv(proto::kTokenEnvVar);
  if (!env || !*env) return std::nullopt;
  std::string token = env;
  ::unsetenv(proto::kTokenEnvVar);
  if (const std::string e = proto::tokenTextError(token); !e.empty())
    throw std::runtime_error(std::string("$") + proto::kTokenEnvVar + ": " + e);
  return token;
}

// a blocking line connection over a Unix-domain or TCP socket
class Connection {
 public:
  bool open(const std::string& endpoint, std::string& error) {
    if (endpoint.starts_with("unix:")) {
      const std::string path = endpoint.substr(5);
      sockaddr_un a{};
      if (path.size() >= sizeof a.sun_path) {
        error = "socket path too long";
        return false;
      }
      fd_ = ::socket(AF_UNIX, SOCK_STREAM | SOCK_CLOEXEC, 0);
      a.sun_family = AF_UNIX;
      std::snprintf(a.sun_path, sizeof a.sun_path, "%s", path.c_str());
      if (::connect(fd_, reinterpret_cast<sockaddr*>(&a), sizeof a) == 0) return true;
    } else if (endpoint.starts_with("tcp:")) {
      const std::string rest = endpoint.substr(4);
      const auto colon = rest.rfind(':');
      if (colon == std::string::npos) {
        error = "expected tcp:HOST:PORT";
        return false;
      }
      std::string host = rest.substr(0, colon);
      if (host == "localhost") host = "127.0.0.1";
      sockaddr_in a{};
      a.sin_family = AF_INET;
      a.sin_port = htons(static_cast<std::uint16_t>(std::stoi(rest.substr(colon + 1))));
      if (::inet_pton(AF_INET, host.c_str(), &a.sin_addr) != 1) {
        error = "expected an IPv4 address, found " + host;
        return false;
      }
      fd_ = ::socket(AF_INET, SOCK_STREAM | SOCK_CLOEXEC, 0);
      int one = 1;
      ::setsockopt(fd_, IPPROTO_TCP, TCP_NODELAY, &one, sizeof one);
      if (::connect(fd_, reinterpret_cast<sockaddr*>(&a), sizeof a) == 0) return true;
    } else {
      error = "expected unix:PATH or tcp:HOST:PORT";
      return false;
    }
    error = std::strerror(errno);
    ::close(fd_);
    fd_ = -1;
    return false;
  }
  ~Connection() {
    if (fd_ >= 0) ::close(fd_);
  }
  bool send(const std::string& bytes) {
    std::size_t off = 0;
    while (off < bytes.size()) {
      const ssize_t n = ::send(fd_, bytes.data() + off, bytes.size() - off, MSG_NOSIGNAL);
      if (n <= 0) return false;
      off += static_cast<std::size_t>(n);
    }
    return true;
  }
  /// The next line; nullopt at the end of the stream.
  std::optional<std::string> readLine() {
    for (;;) {
      const auto nl = buf_.find('\n', scan_);
      if (nl != std::string::npos) {
        std::string line = buf_.substr(0, nl);
        buf_.erase(0, nl + 1);
        scan_ = 0;
        return line;
      }
      scan_ = buf_.size();
      char chunk[65536];
      const ssize_t n = ::recv(fd_, chunk, sizeof chunk, 0);
      if (n < 0 && errno == EINTR) continue;
      if (n <= 0) return std::nullopt;
      buf_.append(chunk, static_cast<std::size_t>(n));
    }
  }

 private:
  int fd_ = -1;
  std::string buf_;
  std::size_t scan_ = 0;
};

// move_to messages from a JSON Lines file, decoded by the protocol's codec
std::vector<proto::MoveToMsg> readMissionFile(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw std::runtime_error(path + ": cannot open");
  std::vector<proto::MoveToMsg> out;
  std::string line;
  for (int n = 1; std::getline(in, line); ++n) {
    if (line.find_first_not_of(" \t\r") == std::string::npos || line[line.find_first_not_of(" \t")] == '#') continue;
    auto d = proto::decodeClientMessage(line);
    if (const auto* err = std::get_if<proto::DecodeError>(&d))
      throw std::runtime_error(path + ":" + std::to_string(n) + ": field " + err->field + ": " + err->message);
    const auto* mv = std::get_if<proto::MoveToMsg>(&std::get<proto::ClientMessage>(d));
    if (!mv) throw std::runtime_error(path + ":" + std::to_string(n) + ": expected a move_to message");
    out.push_back(*mv);
  }
  return out;
}

}  // namespace

int main(int argc, char** argv) {
  Args a;
  CLI::App app{"asvsim-nav: the reference navigation as a client of `asvsim serve` (docs/protocol.md)"};
  app.add_option("--connect", a.connect, "Server endpoint: unix:PATH or tcp:HOST:PORT")->required();
  app.add_option("--scenario", a.scenario, "The scenario the server runs (vessel, gains, navigation, mission)")
      ->required();
  app.add_option("--set", a.overrides, "Override a scenario key: key.path=value (repeatable)")->allow_extra_args(false);
  app.add_option("--vessel", a.vessel, "Vessel index to drive")->capture_default_str();
  app.add_option("--mission", a.mission, "JSON Lines file of move_to messages (instead of the scenario's mission)");
  app.add_flag("--no-mission", a.no_mission, "Start with an empty mission (wait for move_to)");
  app.add_option("--source", a.source, "Command source name in actuators")->capture_default_str();
  app.add_option("--priority", a.priority, "Arbitration priority")->capture_default_str();
  app.add_option("--connect-timeout", a.connect_timeout_s, "Seconds to keep trying to connect")->capture_default_str();
  app.add_option("--token-file", a.token_file,
                 "The server's access token, e.g. RUN_DIR/token (required on TCP; default: $ASVSIM_TOKEN, set by "
                 "asvsim serve --nav)");
  app.add_flag("--quiet,-q", a.quiet, "Only errors on stderr");
  CLI11_PARSE(app, argc, argv);

  asvsim::Scenario scenario;
  try {
    scenario = asvsim::loadScenario(a.scenario, a.overrides);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "asvsim-nav: error: %s\n", e.what());
    return kExitBadInput;
  }
  if (const std::string e = asvsim::vesselIndexError(a.vessel, scenario.vessels.size()); !e.empty()) {
    std::fprintf(stderr, "asvsim-nav: error: --vessel: %s\n", e.c_str());
    return kExitBadInput;
  }
  const asvsim::SimModel model = asvsim::makeModel(scenario);
  const asvsim::VesselParams& params = model.vessels[a.vessel];
  const asvsim::ControlConfig& cc = scenario.vessels[a.vessel].control;

  std::vector<asvsim::MoveTo> mission;
  std::unique_ptr<asvsim::NavigationController> nav;
  std::optional<std::string> token;
  try {
    token = accessToken(a.token_file);
    if (!a.mission.empty()) {
      for (const proto::MoveToMsg& m : readMissionFile(a.mission)) {
        auto r = proto::toMoveTo(m, cc.navigation.defaults);
        if (const auto* err = std::get_if<proto::DecodeError>(&r)) throw std::runtime_error(a.mission + ": " + err->message);
        mission.push_back(std::get<asvsim::MoveTo>(r));
      }
    } else if (!a.no_mission && cc.mode == asvsim::ControlConfig::Mode::kNavigation) {
      mission = cc.mission;
    }
    // the same construction as the in-process run (sim/controller_factory.hpp), so the commands are the same numbers
    nav = asvsim::makeNavigation(cc, model, mission);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "asvsim-nav: error: %s\n", e.what());
    return kExitBadInput;
  }

  Connection conn;
  std::string error;
  const auto until = std::chrono::steady_clock::now() + std::chrono::duration<double>(a.connect_timeout_s);
  while (!conn.open(a.connect, error)) {
    if (std::chrono::steady_clock::now() > until) {
      std::fprintf(stderr, "asvsim-nav: error: cannot connect to %s: %s\n", a.connect.c_str(), error.c_str());
      return kExitRuntime;
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  proto::Hello hello;
  hello.client = "asvsim-nav";
  hello.role = proto::Role::kController;
  hello.token = token;
  conn.send(proto::encodeClientMessage(hello));
  double dt_s = 0.05, t0_s = 0.0;
  bool report_mission = false;  // the server has the mission topic: it takes this navigation's reports
  for (;;) {
    auto line = conn.readLine();
    if (!line) {
      std::fprintf(stderr, "asvsim-nav: error: the server closed the connection before welcome\n");
      return kExitRuntime;
    }
    if (proto::messageType(*line) == "welcome") {
      const auto welcome = proto::decodeWelcome(*line);
      if (const auto* err = std::get_if<proto::DecodeError>(&welcome)) {
        std::fprintf(stderr, "asvsim-nav: error: %s\n", proto::describe(*err).c_str());
        return kExitRuntime;
      }
      const proto::Welcome& w = std::get<proto::Welcome>(welcome);
      dt_s = w.control_period_s;
      t0_s = w.t_s;
      report_mission = std::find(w.topics.begin(), w.topics.end(), "mission") != w.topics.end();
      break;
    }
    if (proto::messageType(*line) == "error") {
      // refused (a wrong or missing access token, an unsupported version): say why
      const auto err = proto::decodeError(*line);
      const auto* e = std::get_if<proto::ErrorMsg>(&err);
      std::fprintf(stderr, "asvsim-nav: error: %s refused the hello: %s%s\n", a.connect.c_str(),
                   e && !e->field.empty() ? (e->field + ": ").c_str() : "", e ? e->message.c_str() : line->c_str());
      if (!e || e->fatal) return kExitRuntime;
    }
  }
  // the avoidance needs the vessel's own laser (docs/navigation.md); without it the seed's two topics
  const bool avoidance = cc.navigation.avoidance.enabled;
  const asvsim::LaserParams* laser_params =
      model.sensors[a.vessel].laser ? &*model.sensors[a.vessel].laser : nullptr;
  proto::Subscribe subscribe;
  subscribe.topics = {"state", "move_to"};
  if (avoidance && laser_params) subscribe.topics.push_back("laser");
  std::optional<asvsim::LaserScan> latest_scan;
  conn.send(proto::encodeClientMessage(subscribe));
  // the mission it holds goes to the server whenever it changes, so displays can draw it (docs/protocol.md, mission)
  std::uint64_t reported_revision = 0;
  bool reported = false;
  const auto reportMission = [&](double t_s) {
    if (!report_mission || (reported && nav->missionRevision() == reported_revision)) return true;
    reported = true;
    reported_revision = nav->missionRevision();
    return conn.send(proto::encodeClientMessage(proto::MissionMsg{proto::missionReport(a.vessel, t_s, *nav)}));
  };
  reportMission(t0_s);
  if (!a.quiet)
    std::fprintf(stderr, "asvsim-nav: connected to %s, driving vessel %zu with %zu moveTo(s)\n", a.connect.c_str(),
                 a.vessel, mission.size());

  std::uint64_t commands = 0;
  while (auto line = conn.readLine()) {
    const std::string type = proto::messageType(*line);
    if (type == "state") {
      const auto view = proto::decodeStateView(*line);
      if (!view || view->vessel != a.vessel) continue;
      const asvsim::SensorView sensors{laser_params, latest_scan ? &*latest_scan : nullptr, nullptr};
      const asvsim::ControllerInput in{view->t_s, dt_s, &params, &view->state, avoidance ? &sensors : nullptr};
      t0_s = view->t_s;  // the latest state's time: a report after a moveTo carries it
      const asvsim::ActuatorCommand cmd = nav->update(in);
      // before the command: in lockstep the command steps, and the report is of this time
      if (!reportMission(view->t_s)) break;
      proto::Actuators act;
      act.vessel = a.vessel;
      act.rudder_rad = cmd.rudder_rad;
      act.nl_rpm = cmd.nL_rpm;
      act.nr_rpm = cmd.nR_rpm;
      act.source = a.source;
      act.priority = a.priority;
      if (!conn.send(proto::encodeClientMessage(act))) break;
      ++commands;
    } else if (type == "laser") {
      auto d = proto::decodeLaser(*line);
      if (auto* m = std::get_if<proto::LaserMsg>(&d); m && m->vessel == a.vessel) latest_scan = std::move(m->scan);
    } else if (type == "move_to") {
      auto d = proto::decodeClientMessage(*line);
      const auto* msg = std::get_if<proto::ClientMessage>(&d);
      const auto* mv = msg ? std::get_if<proto::MoveToMsg>(msg) : nullptr;
      if (!mv || mv->vessel != a.vessel) continue;
      auto r = proto::toMoveTo(*mv, cc.navigation.defaults);
      try {
        if (const auto* err = std::get_if<proto::DecodeError>(&r)) throw std::invalid_argument(err->message);
        nav->send(std::get<asvsim::MoveTo>(r));
        if (!a.quiet) std::fprintf(stderr, "asvsim-nav: moveTo received\n");
        reportMission(t0_s);
      } catch (const std::invalid_argument& e) {
        std::fprintf(stderr, "asvsim-nav: moveTo rejected: %s\n", e.what());
      }
    } else if (type == "error") {
      const auto err = proto::decodeError(*line);
      if (const auto* e = std::get_if<proto::ErrorMsg>(&err))
        std::fprintf(stderr, "asvsim-nav: server error: %s%s%s%s\n", e->in_reply_to.c_str(), e->in_reply_to.empty() ? "" : ": ",
                     e->field.empty() ? "" : (e->field + ": ").c_str(), e->message.c_str());
      else
        std::fprintf(stderr, "asvsim-nav: server error: %s\n", line->c_str());
    }
  }
  if (!a.quiet) std::fprintf(stderr, "asvsim-nav: the server closed the connection after %llu commands\n",
                             static_cast<unsigned long long>(commands));
  return 0;
}

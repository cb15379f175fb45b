// The service: Qt transport (QLocalServer / QTcpServer) over the pure codec in
// io/protocol, the clocks, controller arbitration and the run's timing report.
// Everything runs in the calling thread's event loop except the realtime
// pacer thread, which only sleeps to deadlines and posts ticks.

#include "asvsim/io/service/service.hpp"

#include <fcntl.h>
#include <pthread.h>
#include <sched.h>
#include <signal.h>
#include <spawn.h>
#include <sys/eventfd.h>
#include <sys/mman.h>
#include <sys/prctl.h>
#include <sys/wait.h>
#include <sys/stat.h>
#include <time.h>
#include <unistd.h>

#include <algorithm>
#include <array>
#include <atomic>
#include <cerrno>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <functional>
#include <limits>
#include <map>
#include <memory>
#include <set>
#include <string_view>
#include <thread>

#include <QCoreApplication>
#include <QEventLoop>
#include <QHostAddress>
#include <QLocalServer>
#include <QLocalSocket>
#include <QNetworkProxy>
#include <QSocketNotifier>
#include <QTcpServer>
#include <QTcpSocket>
#include <QTimer>
#include <nlohmann/json.hpp>

#include "asvsim/core/units.hpp"
#include "asvsim/io/protocol/codec.hpp"
#include "asvsim/io/protocol/laser_codec.hpp"
#include "asvsim/io/protocol/server_decode.hpp"
#include "asvsim/io/recorder.hpp"
#include "asvsim/scenario/vessel_index.hpp"
#include "asvsim/sim/controller_factory.hpp"
#include "asvsim/sim/runner.hpp"
#include "asvsim/version.hpp"

namespace asvsim::service {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;
using SteadyClock = std::chrono::steady_clock;
namespace proto = asvsim::protocol;

std::int64_t monotonicNs() {
  timespec ts{};
  clock_gettime(CLOCK_MONOTONIC, &ts);
  return static_cast<std::int64_t>(ts.tv_sec) * 1'000'000'000 + ts.tv_nsec;
}

void sleepUntilNs(std::int64_t t_ns) {
  timespec ts{};
  ts.tv_sec = static_cast<time_t>(t_ns / 1'000'000'000);
  ts.tv_nsec = static_cast<long>(t_ns % 1'000'000'000);
  while (clock_nanosleep(CLOCK_MONOTONIC, TIMER_ABSTIME, &ts, nullptr) == EINTR) {
  }
}

/// Sleeps to spin_ns before t_ns, then spins on the clock: the kernel's
/// wake-up latency (tens to hundreds of microseconds) is paid before the
/// deadline instead of after it.
void waitUntilNs(std::int64_t t_ns, std::int64_t spin_ns) {
  if (spin_ns > 0) sleepUntilNs(t_ns - spin_ns);
  else sleepUntilNs(t_ns);
  while (monotonicNs() < t_ns) {
  }
}

/// Realtime setup of the calling thread: 1 ns timer slack (the default 50 us
/// delays every timed wake-up) and, when priority > 0, SCHED_FIFO at that
/// priority. Returns an empty string on success, else why it was refused.
std::string makeThreadRealtime(int priority) {
  prctl(PR_SET_TIMERSLACK, 1UL, 0UL, 0UL, 0UL);
  if (priority <= 0) return {};
  sched_param p{};
  p.sched_priority = priority;
  const int err = pthread_setschedparam(pthread_self(), SCHED_FIFO, &p);
  if (err != 0) return std::string("SCHED_FIFO refused: ") + std::strerror(err);
  return {};
}

// ---- topics -----------------------------------------------------------------

// the topic registry: what a client can subscribe to now and what is planned
struct TopicInfo {
  const char* name;
  bool available;
};
constexpr TopicInfo kTopics[] = {
    {"state", true},  {"environment", true}, {"events", true},      {"status", true},  {"laser", true},
    {"sonar_ping", true}, {"sonar_sweep", true}, {"gps", true}, {"move_to", true},
    {"world", true}, {"mission", true},
};

/// Index of a rate-limited topic in proto::kRateLimitedTopics, or -1.
constexpr std::size_t kRateTopics = std::size(proto::kRateLimitedTopics);
int rateTopicIndex(const std::string& name) {
  for (std::size_t i = 0; i < kRateTopics; ++i)
    if (name == proto::kRateLimitedTopics[i]) return static_cast<int>(i);
  return -1;
}
constexpr int kRateState = 0, kRateLaser = 1, kRateSonarPing = 2, kRateGps = 3;
static_assert(std::string_view(proto::kRateLimitedTopics[kRateState]) == "state" &&
              std::string_view(proto::kRateLimitedTopics[kRateLaser]) == "laser" &&
              std::string_view(proto::kRateLimitedTopics[kRateSonarPing]) == "sonar_ping" &&
              std::string_view(proto::kRateLimitedTopics[kRateGps]) == "gps");

const TopicInfo* findTopic(const std::string& name) {
  for (const TopicInfo& t : kTopics)
    if (name == t.name) return &t;
  return nullptr;
}

// ---- SIGINT/SIGTERM through a self-pipe ------------------------------------

int g_signal_pipe[2] = {-1, -1};

extern "C" void onStopSignal(int) {
  const char c = 's';
  [[maybe_unused]] const ssize_t n = ::write(g_signal_pipe[1], &c, 1);
}

// ---- run directory ------------------------------------------------------------

std::string prepareRunDir(const std::string& requested) {
  if (requested.empty()) {
    const char* xdg = std::getenv("XDG_RUNTIME_DIR");
    std::string base = (xdg && *xdg && fs::is_directory(xdg)) ? xdg : "/tmp";
    std::string templ = base + "/asvsim-XXXXXX";
    if (!::mkdtemp(templ.data())) throw ServiceError("cannot create a run directory under " + base);
    return templ;  // mkdtemp creates it 0700
  }
  struct stat st {};
  if (::stat(requested.c_str(), &st) != 0) {
    std::error_code ec;
    fs::create_directories(fs::path(requested).parent_path().empty() ? fs::path(".") : fs::path(requested).parent_path(),
                           ec);
    if (::mkdir(requested.c_str(), 0700) != 0)
      throw ServiceError("--run-dir " + requested + ": cannot create the directory");
    return requested;
  }
  if (!S_ISDIR(st.st_mode)) throw ServiceError("--run-dir " + requested + ": exists and is not a directory");
  if (st.st_uid != ::geteuid() || (st.st_mode & 022) != 0)
    throw ServiceError("--run-dir " + requested +
                       ": must be owned by you and not writable by group or others (the sockets live there)");
  return requested;
}

// ---- clients --------------------------------------------------------------------

// the shortest of %g and %.17g that reads back as the same double
std::string shortNumber(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%g", v);
  if (std::strtod(buf, nullptr) != v) std::snprintf(buf, sizeof buf, "%.17g", v);
  return buf;
}

/// Bytes of laser requests handled at a time (64 requests, at most ~280 kB of replies).
constexpr qint64 kLaserReadPiece = 256;

/// How long a connection closed after a fatal error may take to read it [ms].
constexpr int kFatalCloseGraceMs = 2000;

// Qt stops reading from the socket when this much is buffered and unread
void limitReadBuffer(QIODevice* dev) {
  if (auto* l = qobject_cast<QLocalSocket*>(dev)) l->setReadBufferSize(static_cast<qint64>(kClientReadBufferBytes));
  else if (auto* t = qobject_cast<QTcpSocket*>(dev)) t->setReadBufferSize(static_cast<qint64>(kClientReadBufferBytes));
}

/// A subscription's rate limit on one topic (subscribe max_hz).
struct RateLimit {
  double interval_s = 0.0;  ///< 1 / max_hz, in the clock below [s]
  proto::RateClock clock = proto::RateClock::kWall;
};

/// Per client, topic and vessel: when the last message went out and the newest one held back.
struct HeldMessage {
  double last_sent_s = -std::numeric_limits<double>::infinity();  ///< in the limit's clock [s]
  bool pending = false;
  std::string line;
};

struct Client {
  std::uint64_t id = 0;
  QIODevice* dev = nullptr;          ///< QLocalSocket or QTcpSocket, deleted with deleteLater
  std::function<void()> disconnect;  ///< graceful close: pending bytes are written first
  std::function<void()> abort;       ///< immediate close
  std::string name;
  std::string endpoint;
  bool greeted = false;
  proto::Role role = proto::Role::kObserver;
  std::set<std::string> topics;
  /// rate limits of the rate-limited topics (proto::kRateLimitedTopics order); none: every message
  std::array<std::optional<RateLimit>, kRateTopics> limits;
  std::vector<std::array<HeldMessage, kRateTopics>> held;  ///< per vessel
  std::string inbuf;
  bool closing = false;  ///< no more reading (a fatal error was sent)
  bool gone = false;     ///< disconnected, waiting to be reaped
};

struct Driver {
  std::uint64_t client_id = 0;
  std::string client;
  std::string source;
  int priority = 0;
};

class Server : private AdapterHost {
 public:
  Server(const Scenario& scenario, const ServiceOptions& options)
      : scenario_(scenario), opt_(options), run_(withDuration(scenario, options)) {
    drivers_.resize(run_.state().vessels.size());
    gps_fixes_seen_.resize(run_.state().vessels.size());
    bool any_laser = false, any_sonar = false;
    for (std::size_t v = 0; v < run_.model().sensors.size(); ++v) {
      const SensorSuiteParams& sp = run_.model().sensors[v];
      if (sp.laser && !laser_vessel_) laser_vessel_ = v;
      any_laser = any_laser || sp.laser.has_value();
      any_sonar = any_sonar || sp.sonar.has_value();
      gps_fixes_seen_[v] = run_.state().sensors[v].gps_fixes;
    }
    // every reading is queued for the sensor topics and drained each tick, as runScenario's recorder does
    run_.setRecording(any_laser, any_sonar);
    if (const std::string e = vesselIndexError(options.nav_vessel, run_.state().vessels.size()); !e.empty())
      throw ServiceError("--nav-vessel: " + e);
    if (options.nav == NavMode::kExternal) {
      // the navigation program drives; until it connects the vessel waits with motors at 0
      run_.setCommandOverride(options.nav_vessel, ActuatorCommand{});
    } else if (options.nav == NavMode::kInternal &&
               !dynamic_cast<const NavigationController*>(run_.controller(options.nav_vessel))) {
      const ControlConfig& cc = scenario.vessels[options.nav_vessel].control;
      run_.setController(options.nav_vessel, makeNavigation(cc, run_.model()));
    }
    const double period_s = nsToSeconds(run_.model().control_period_ns);
    env_every_ = std::max<std::uint64_t>(1, static_cast<std::uint64_t>(std::llround(1.0 / period_s)));
    mission_sent_.resize(run_.state().vessels.size());
    mission_reported_.resize(run_.state().vessels.size());
    held_timer_.setSingleShot(true);
    held_timer_.setTimerType(Qt::PreciseTimer);
    QObject::connect(&held_timer_, &QTimer::timeout, &context_, [this] { flushHeld(false); });
    initial_run_ = std::make_unique<ScenarioRun>(run_);
  }

  ServiceReport run();

 private:
  static Scenario withDuration(Scenario s, const ServiceOptions& o) {
    if (o.duration_s) s.duration_s = *o.duration_s;
    return s;
  }

  void listenAll();
  void adoptLaser(QIODevice* dev, std::function<void()> disconnect);
  void adopt(QIODevice* dev, std::function<void()> disconnect, std::function<void()> abort, std::string endpoint);
  void markGone(std::uint64_t id);
  void reap();
  void onReadable(Client& c);
  void handleLine(Client& c, std::string_view line);
  void handle(Client& c, const proto::Hello& m);
  void handle(Client& c, const proto::Actuators& m);
  void handle(Client& c, const proto::Subscribe& m);
  void handle(Client& c, const proto::Unsubscribe& m);
  void handle(Client& c, const proto::SetCurrent& m);
  void handle(Client& c, const proto::SetWind& m);
  void handle(Client& c, const proto::SetWaves& m);
  void handle(Client& c, const proto::Step& m);
  void handle(Client& c, const proto::Ping& m);
  void handle(Client& c, const proto::MoveToMsg& m);
  void handle(Client& c, const proto::AddBoat& m);
  void handle(Client& c, const proto::MoveBoat& m);
  void handle(Client& c, const proto::RemoveBoat& m);
  void handle(Client& c, const proto::SetBoatSpeed& m);
  void handle(Client& c, const proto::AddShallow& m);
  void handle(Client& c, const proto::MoveShallow& m);
  void handle(Client& c, const proto::RemoveShallow& m);
  void handle(Client& c, const proto::InjectFault& m);
  void handle(Client& c, const proto::MissionMsg& m);
  void publishSimEvents();
  void worldObjectEdited(Client& c, const char* type, std::uint64_t id);
  void publishSensors();
  void startChild();
  void stopChild();
  void worldEditDone(Client& c, const std::optional<WorldEditError>& err, const char* type);

  bool send(Client& c, const std::string& line, bool droppable = false);
  /// A message of a rate-limited topic: sent at once without a limit or when the
  /// limit's interval has passed since the last one (or `force`); else held back,
  /// replacing an older held one, and sent when the interval has passed (wall
  /// clock, by held_timer_) or when the run stops.
  bool sendLimited(Client& c, int topic, std::size_t vessel, double t_sim_s, const std::string& line, bool force = false);
  void flushHeld(bool all);
  void scheduleHeldFlush(double due_wall_s);
  /// Publishes a vessel's `mission` where it changed (a moveTo received, a leg started
  /// or ended, a navigation client came or went).
  void checkMissions();
  proto::MissionReport missionOf(std::size_t vessel, std::uint64_t* revision) const;
  void sendMissions(Client& c);
  void sendError(Client& c, std::string_view field, std::string_view message, std::string_view in_reply_to,
                 bool fatal = false);
  void publishStates();
  void publishEnvironment();
  /// Sends the world (every boat and shallow) to the `world` subscribers, or to `only`.
  void publishWorld(Client* only = nullptr);
  /// After an edit: the world goes out once the messages handled together are done.
  void worldChanged();
  void publishEvent(const proto::Event& e);
  /// The run's own events of the last step (groundings, collisions, bad commands, faults).
  void sendState(Client& c);
  void sendEnvironment(Client& c);
  proto::EnvironmentReport environmentReport(std::size_t vessel) const;
  void flushAll();

  // the clock
  void startClock();
  void onRealtimeTick(std::uint64_t k);
  void scheduleQtTimerTick();
  std::int64_t deadlineNs(std::uint64_t k) const;  ///< wall deadline of realtime tick k
  void applyRealtimeScheduling();
  void restoreScheduling();
  void onFastTimer();
  void stepOnce();
  void stop(const std::string& reason);

  void writeEndpoints();
  void writeSummary();

  // adapters (io/service/adapter.hpp)
  const ScenarioRun& run() const override { return run_; }
  void drive(std::size_t vessel, const std::string& source, std::optional<ActuatorCommand> command) override;
  void step() override { stepOnce(); }
  void reset() override;
  void event(const std::string& kind, std::optional<std::size_t> vessel, const std::string& detail) override;
  void log(const std::string& line) override {
    if (!opt_.quiet) std::fprintf(stderr, "asvsim: serve: %s\n", line.c_str());
  }
  std::string peersLine() const;
  void publishPeers();
  std::unique_ptr<ScenarioRun> initial_run_;  ///< the run as it starts, for reset()
  std::uint64_t resets_ = 0;
  std::size_t sim_events_seen_ = 0;  ///< run_.state().events already published
  static constexpr std::size_t kMaxLoggedEvents = 10000;
  std::vector<json> event_log_;      ///< every published event, for summary.json
  std::uint64_t events_not_logged_ = 0;
  std::string csvName(std::size_t vessel) const;

  Scenario scenario_;
  ServiceOptions opt_;
  ScenarioRun run_;
  ServiceReport report_;
  std::vector<std::optional<Driver>> drivers_;
  std::uint64_t env_every_ = 20;
  std::uint64_t world_seq_ = 0;      ///< `seq` of the latest world update
  struct MissionSent {
    std::string source;
    std::uint64_t revision = 0;
    bool valid = false;
  };
  std::vector<MissionSent> mission_sent_;  ///< per vessel: the mission last published
  struct MissionReported {
    std::uint64_t client_id = 0;  ///< the navigation client that sent it (subscribed to move_to)
    std::uint64_t seq = 0;        ///< grows with every report received
    proto::MissionReport report;
  };
  std::vector<std::optional<MissionReported>> mission_reported_;  ///< per vessel: a navigation program's report
  std::uint64_t mission_reports_ = 0;
  /// The navigation client's report for a vessel, when it is live and still gets the move_to.
  const MissionReported* reportedMission(std::size_t vessel) const;
  QTimer held_timer_;                      ///< sends held rate-limited messages (wall clock)
  double held_due_s_ = 0.0;                ///< when held_timer_ fires [wall s]
  bool world_pending_ = false;       ///< an edit's world update is queued
  std::optional<std::size_t> laser_vessel_;  ///< the vessel the laser protocol serves (the first with a laser)
  std::vector<std::uint64_t> gps_fixes_seen_;  ///< per vessel: fixes already published
  struct LaserClient {
    QIODevice* dev = nullptr;
    std::function<void()> disconnect;
    laser_protocol::LaserSession session;
  };
  std::map<std::uint64_t, std::unique_ptr<LaserClient>> laser_clients_;
  std::uint64_t next_laser_id_ = 1;
  pid_t child_pid_ = -1;

  QEventLoop loop_;
  QObject context_;  ///< receiver of posted ticks
  std::vector<std::unique_ptr<QLocalServer>> local_servers_;
  std::vector<std::unique_ptr<QTcpServer>> tcp_servers_;
  std::vector<std::string> socket_files_;
  std::map<std::uint64_t, std::unique_ptr<Client>> clients_;
  std::uint64_t next_client_id_ = 1;
  bool reap_pending_ = false;
  std::uint64_t max_concurrent_ = 0;

  bool stopping_ = false;
  std::vector<std::unique_ptr<CsvTimeseriesWriter>> csv_;

  // realtime pacing
  std::int64_t t0_ns_ = 0;
  double wall_period_ns_ = 50e6;
  std::int64_t last_tick_ns_ = 0;
  std::uint64_t qt_k_ = 0;
  QTimer qt_timer_;
  QTimer fast_timer_;
  std::thread pacer_;
  std::atomic<bool> pacer_stop_{false};
  /// the pacer thread's one door into the event loop: an eventfd it adds one
  /// to per tick, read by a notifier on the loop's thread (a kernel object,
  /// no allocation per tick, and a hand-over ThreadSanitizer understands,
  /// which a queued Qt call across threads is not: docs/reliability.md)
  int tick_fd_ = -1;
  std::unique_ptr<QSocketNotifier> tick_notifier_;
  std::uint64_t next_tick_ = 1;
  /// the pacer thread posts a tick this long before its deadline; the event
  /// loop thread waits out the rest (waitUntilNs)
  static constexpr std::int64_t kWakeLeadNs = 1'000'000;
  static constexpr std::int64_t kQtTimerLeadNs = 2'000'000;
  bool sched_changed_ = false;
  int saved_policy_ = SCHED_OTHER;
  sched_param saved_param_{};
  std::int64_t first_step_ns_ = -1, last_step_ns_ = 0;
};

// ---- setup --------------------------------------------------------------------

void Server::listenAll() {
  std::vector<ListenAddress> addrs = opt_.listen;
  auto inRunDir = [this](const char* name) {
    ListenAddress a;
    a.kind = ListenAddress::Kind::kUnix;
    a.path = (fs::path(report_.run_dir) / name).string();
    if (a.path.size() > 107) throw ServiceError("socket path " + a.path + " is longer than 107 bytes; use --listen");
    return a;
  };
  if (addrs.empty()) addrs.push_back(inRunDir("asvsim.sock"));
  for (ListenAddress& a : addrs) a.protocol = ListenAddress::Protocol::kNative;
  std::vector<ListenAddress> laser = opt_.laser_listen;
  if (!laser.empty() && !laser_vessel_)
    throw ServiceError("--laser-listen: no vessel of scenario " + scenario_.name + " carries a laser");
  if (laser.empty() && laser_vessel_) laser.push_back(inRunDir("laser.sock"));
  for (ListenAddress& a : laser) a.protocol = ListenAddress::Protocol::kLaser;
  addrs.insert(addrs.end(), laser.begin(), laser.end());

  for (const ListenAddress& a : addrs) {
    const bool is_laser = a.protocol == ListenAddress::Protocol::kLaser;
    const char* option = is_laser ? "--laser-listen " : "--listen ";
    if (a.kind == ListenAddress::Kind::kUnix) {
      auto server = std::make_unique<QLocalServer>();
      server->setSocketOptions(QLocalServer::UserAccessOption);
      QLocalServer::removeServer(QString::fromStdString(a.path));
      if (!server->listen(QString::fromStdString(a.path)))
        throw ServiceError("cannot listen on unix:" + a.path + ": " + server->errorString().toStdString());
      ::chmod(a.path.c_str(), 0600);
      socket_files_.push_back(a.path);
      const std::string endpoint = a.text();
      QLocalServer* raw = server.get();
      QObject::connect(raw, &QLocalServer::newConnection, &context_, [this, raw, endpoint, is_laser] {
        while (raw->hasPendingConnections()) {
          QLocalSocket* s = raw->nextPendingConnection();
          if (is_laser) adoptLaser(s, [s] { s->disconnectFromServer(); });
          else adopt(s, [s] { s->disconnectFromServer(); }, [s] { s->abort(); }, endpoint);
        }
      });
      (is_laser ? report_.laser_endpoints : report_.endpoints).push_back(endpoint);
      local_servers_.push_back(std::move(server));
    } else {
      if (!isLoopbackHost(a.host) && !opt_.bind_any)
        throw ServiceError(option + a.text() + ": " + a.host +
                           " is not a loopback address; pass --bind-any to listen on it (anyone who can reach it can "
                           "drive the vessel)");
      QHostAddress host;
      if (a.host == "localhost") host = QHostAddress(QHostAddress::LocalHost);
      else if (!host.setAddress(QString::fromStdString(a.host)))
        throw ServiceError(option + a.text() + ": \"" + a.host + "\" is not an IP address");
      auto server = std::make_unique<QTcpServer>();
      if (!server->listen(host, a.port))
        throw ServiceError("cannot listen on " + a.text() + ": " + server->errorString().toStdString());
      ListenAddress bound = a;
      bound.host = server->serverAddress().toString().toStdString();
      bound.port = server->serverPort();
      const std::string endpoint = bound.text();
      QTcpServer* raw = server.get();
      QObject::connect(raw, &QTcpServer::newConnection, &context_, [this, raw, endpoint, is_laser] {
        while (raw->hasPendingConnections()) {
          QTcpSocket* s = raw->nextPendingConnection();
          s->setSocketOption(QAbstractSocket::LowDelayOption, 1);
          if (is_laser) adoptLaser(s, [s] { s->disconnectFromHost(); });
          else adopt(s, [s] { s->disconnectFromHost(); }, [s] { s->abort(); }, endpoint);
        }
      });
      (is_laser ? report_.laser_endpoints : report_.endpoints).push_back(endpoint);
      tcp_servers_.push_back(std::move(server));
    }
  }
}

// a connection of the seed laser protocol: bytes in, the session's replies out
void Server::adoptLaser(QIODevice* dev, std::function<void()> disconnect) {
  dev->setParent(nullptr);
  if (laser_clients_.size() >= opt_.max_clients) {
    // the seed protocol has no reply for this: the connection is closed at once
    ++report_.clients_refused;
    if (!opt_.quiet)
      std::fprintf(stderr, "asvsim: serve: laser connection refused: %zu open, the most allowed (--max-clients)\n",
                   laser_clients_.size());
    if (auto* l = qobject_cast<QLocalSocket*>(dev)) l->abort();
    else if (auto* t = qobject_cast<QTcpSocket*>(dev)) t->abort();
    dev->deleteLater();
    return;
  }
  limitReadBuffer(dev);
  const std::uint64_t id = next_laser_id_++;
  auto lc = std::make_unique<LaserClient>(LaserClient{
      dev, std::move(disconnect),
      laser_protocol::LaserSession(laser_protocol::laserParamsWire(*run_.model().sensors[*laser_vessel_].laser))});
  auto onBytes = [this, id] {
    auto it = laser_clients_.find(id);
    if (it == laser_clients_.end()) return;
    LaserClient& c = *it->second;
    const SensorSuiteState& ss = run_.state().sensors[*laser_vessel_];
    // a data reply is ~250 times its 4-byte request: read in small pieces and drop a client that asks
    // faster than it reads, as a native client beyond drop_client_bytes (a well-behaved one waits for each reply)
    while (c.dev->bytesAvailable() > 0 && !c.session.closeAfterReply()) {
      if (static_cast<std::size_t>(c.dev->bytesToWrite()) > opt_.drop_client_bytes) {
        ++report_.clients_dropped_slow;
        QObject::disconnect(c.dev, nullptr, &context_, nullptr);
        if (auto* l = qobject_cast<QLocalSocket*>(c.dev)) l->abort();
        else if (auto* t = qobject_cast<QTcpSocket*>(c.dev)) t->abort();
        c.dev->deleteLater();
        laser_clients_.erase(it);
        return;
      }
      const QByteArray in = c.dev->read(kLaserReadPiece);
      if (in.isEmpty()) break;
      const std::string out = c.session.feed(std::string_view(in.constData(), static_cast<std::size_t>(in.size())),
                                             ss.laser_scans > 0 ? &ss.laser : nullptr);
      if (!out.empty()) c.dev->write(out.data(), static_cast<qint64>(out.size()));
    }
    if (c.session.closeAfterReply()) c.disconnect();
  };
  QObject::connect(dev, &QIODevice::readyRead, &context_, onBytes);
  auto gone = [this, id] {
    auto it = laser_clients_.find(id);
    if (it == laser_clients_.end()) return;
    QObject::disconnect(it->second->dev, nullptr, &context_, nullptr);
    it->second->dev->deleteLater();
    laser_clients_.erase(it);
  };
  if (auto* l = qobject_cast<QLocalSocket*>(dev))
    QObject::connect(l, &QLocalSocket::disconnected, &context_, [gone] { QMetaObject::invokeMethod(QCoreApplication::instance(), gone, Qt::QueuedConnection); });
  else if (auto* t = qobject_cast<QTcpSocket*>(dev))
    QObject::connect(t, &QTcpSocket::disconnected, &context_, [gone] { QMetaObject::invokeMethod(QCoreApplication::instance(), gone, Qt::QueuedConnection); });
  laser_clients_.emplace(id, std::move(lc));
  QMetaObject::invokeMethod(&context_, onBytes, Qt::QueuedConnection);
}

void Server::adopt(QIODevice* dev, std::function<void()> disconnect, std::function<void()> abort, std::string endpoint) {
  // the connections that count against max_clients: open and not being closed
  std::size_t open = 0;
  for (const auto& [cid, other] : clients_)
    if (!other->gone && !other->closing) ++open;
  const bool refuse = open >= opt_.max_clients;
  limitReadBuffer(dev);
  auto c = std::make_unique<Client>();
  c->id = next_client_id_++;
  c->dev = dev;
  c->disconnect = std::move(disconnect);
  c->abort = std::move(abort);
  c->name = "client-" + std::to_string(c->id);
  c->endpoint = std::move(endpoint);
  c->held.resize(run_.model().vessels.size());
  const std::uint64_t id = c->id;
  // the server objects may outlive a client; the device goes with deleteLater in reap()
  dev->setParent(nullptr);
  QObject::connect(dev, &QIODevice::readyRead, &context_, [this, id] {
    auto it = clients_.find(id);
    if (it != clients_.end()) onReadable(*it->second);
  });
  if (auto* l = qobject_cast<QLocalSocket*>(dev)) {
    QObject::connect(l, &QLocalSocket::disconnected, &context_, [this, id] { markGone(id); });
    QObject::connect(l, &QLocalSocket::errorOccurred, &context_, [this, id, l](QLocalSocket::LocalSocketError) {
      if (l->state() != QLocalSocket::ConnectedState) markGone(id);
    });
  } else if (auto* t = qobject_cast<QTcpSocket*>(dev)) {
    QObject::connect(t, &QTcpSocket::disconnected, &context_, [this, id] { markGone(id); });
    QObject::connect(t, &QTcpSocket::errorOccurred, &context_, [this, id, t](QAbstractSocket::SocketError) {
      if (t->state() != QAbstractSocket::ConnectedState) markGone(id);
    });
  }
  Client& added = *clients_.emplace(id, std::move(c)).first->second;
  if (refuse) {
    // one fatal error, then the connection is closed (its bytes are never read)
    ++report_.clients_refused;
    sendError(added, "", "too many clients: " + std::to_string(open) +
                             " connections are open, the most this service accepts (asvsim serve --max-clients)",
              "", true);
    return;
  }
  ++report_.clients_accepted;
  max_concurrent_ = std::max<std::uint64_t>(max_concurrent_, open + 1);
  // bytes may already be waiting
  QMetaObject::invokeMethod(&context_, [this, id] {
    auto it = clients_.find(id);
    if (it != clients_.end() && it->second->dev->bytesAvailable() > 0) onReadable(*it->second);
  }, Qt::QueuedConnection);
}

// removal is always deferred to the event loop, so no handler holds a dangling Client&
void Server::markGone(std::uint64_t id) {
  auto it = clients_.find(id);
  if (it == clients_.end() || it->second->gone) return;
  it->second->gone = true;
  if (!reap_pending_) {
    reap_pending_ = true;
    QMetaObject::invokeMethod(&context_, [this] { reap(); }, Qt::QueuedConnection);
  }
}

void Server::reap() {
  reap_pending_ = false;
  std::vector<std::uint64_t> gone;
  for (auto& [id, c] : clients_)
    if (c->gone) gone.push_back(id);
  for (std::uint64_t id : gone) {
    std::unique_ptr<Client> c = std::move(clients_[id]);
    clients_.erase(id);
    QObject::disconnect(c->dev, nullptr, &context_, nullptr);
    c->dev->deleteLater();
    // the vessels it drove stop: motors and rudder to 0, and everyone hears of it
    for (std::size_t v = 0; v < drivers_.size(); ++v) {
      if (!drivers_[v] || drivers_[v]->client_id != id) continue;
      const Driver d = *drivers_[v];
      drivers_[v].reset();
      run_.setCommandOverride(v, ActuatorCommand{});
      proto::Event e;
      e.kind = "controller_lost";
      e.t_s = run_.timeSeconds();
      e.vessel = v;
      e.client = d.client;
      e.source = d.source;
      e.detail = "the controlling client disconnected; motors and rudder set to 0";
      publishEvent(e);
    }
  }
  for (auto& r : mission_reported_)
    if (r && clients_.find(r->client_id) == clients_.end()) r.reset();
  // a navigation client (topic move_to) gone: the in-process navigation's mission is the one again
  if (!stopping_) checkMissions();
}

// ---- input ----------------------------------------------------------------------

void Server::onReadable(Client& c) {
  const std::uint64_t id = c.id;
  // a client that has gone may still have sent its last lines: read them (replies are not sent)
  while (!c.closing && c.dev->bytesAvailable() > 0) {
    const QByteArray chunk = c.dev->read(64 * 1024);
    if (chunk.isEmpty()) break;
    c.inbuf.append(chunk.constData(), static_cast<std::size_t>(chunk.size()));
    std::size_t start = 0;
    for (;;) {
      const std::size_t nl = c.inbuf.find('\n', start);
      if (nl == std::string::npos) break;
      std::size_t len = nl - start;
      if (len > 0 && c.inbuf[start + len - 1] == '\r') --len;
      if (len > proto::kMaxLineBytes) {
        sendError(c, "", "line too long: " + std::to_string(len) + " bytes, the limit is " +
                             std::to_string(proto::kMaxLineBytes), "", true);
        return;
      }
      if (len > 0) handleLine(c, std::string_view(c.inbuf).substr(start, len));
      // a handler may have stopped the service or closed this client; the Client itself lives until reap()
      if (clients_.find(id) == clients_.end() || c.closing) return;
      start = nl + 1;
    }
    c.inbuf.erase(0, start);
    if (c.inbuf.size() > proto::kMaxLineBytes) {
      sendError(c, "", "line too long: more than " + std::to_string(proto::kMaxLineBytes) + " bytes without a newline",
                "", true);
      return;
    }
  }
}

void Server::handleLine(Client& c, std::string_view line) {
  auto decoded = proto::decodeClientMessage(line);
  if (auto* err = std::get_if<proto::DecodeError>(&decoded)) {
    sendError(c, err->field, err->message, err->type);
    return;
  }
  const proto::ClientMessage& m = std::get<proto::ClientMessage>(decoded);
  if (!c.greeted && !std::holds_alternative<proto::Hello>(m)) {
    sendError(c, "type", std::string("expected hello first, found ") + proto::typeName(m), proto::typeName(m));
    return;
  }
  std::visit([&](const auto& msg) { handle(c, msg); }, m);
  // a moveTo, a navigation client's (un)subscription to move_to: the missions may have changed
  if (!stopping_) checkMissions();
}

void Server::handle(Client& c, const proto::Hello& m) {
  if (c.greeted) {
    sendError(c, "type", "hello already received on this connection", "hello");
    return;
  }
  if (m.version < proto::kMinVersion) {
    sendError(c, "version",
              "expected a protocol version >= " + std::to_string(proto::kMinVersion) + ", found " +
                  std::to_string(m.version),
              "hello", true);
    return;
  }
  c.greeted = true;
  c.role = m.role;
  if (!m.client.empty()) c.name = m.client;
  proto::Welcome w;
  w.version = std::min(m.version, proto::kVersion);
  w.server = std::string("asvsim ") + versionString();
  w.client_id = c.id;
  w.control_period_s = nsToSeconds(run_.model().control_period_ns);
  w.physics_step_s = nsToSeconds(run_.model().physics_step_ns);
  w.clock = clockName(opt_.clock);
  w.speed = opt_.clock == ClockMode::kRealtime ? opt_.speed : 0.0;
  w.t_s = run_.timeSeconds();
  w.duration_s = scenario_.duration_s;
  if (opt_.duration_s) w.duration_s = *opt_.duration_s;
  for (std::size_t i = 0; i < run_.model().vessels.size(); ++i)
    w.vessels.push_back({i, run_.model().vessels[i].name, modelName(run_.model().vessels[i].dynamics)});
  for (const TopicInfo& t : kTopics) (t.available ? w.topics : w.planned_topics).push_back(t.name);
  send(c, proto::encodeWelcome(w));
}

void Server::handle(Client& c, const proto::Actuators& m) {
  if (c.role != proto::Role::kController) {
    sendError(c, "type", "actuators need role \"controller\" in hello; this client is an observer", "actuators");
    return;
  }
  if (m.vessel >= drivers_.size()) {
    sendError(c, "vessel",
              "expected a vessel index in [0, " + std::to_string(drivers_.size() - 1) + "], found " +
                  std::to_string(m.vessel),
              "actuators");
    return;
  }
  const std::string source = m.source.empty() ? c.name : m.source;
  std::optional<Driver>& d = drivers_[m.vessel];
  const bool same = d && d->client_id == c.id && d->source == source;
  if (!same) {
    if (d && m.priority <= d->priority) {
      sendError(c, "priority",
                "vessel " + std::to_string(m.vessel) + " is driven by client \"" + d->client + "\" (source \"" +
                    d->source + "\", priority " + std::to_string(d->priority) + "); send a priority above " +
                    std::to_string(d->priority) + " to take over",
                "actuators");
      return;
    }
    proto::Event e;
    e.kind = d ? "controller_changed" : "controller_claimed";
    e.t_s = run_.timeSeconds();
    e.vessel = m.vessel;
    e.client = c.name;
    e.source = source;
    e.detail = d ? "took over from \"" + d->client + "\" (source \"" + d->source + "\", priority " +
                       std::to_string(d->priority) + ") with priority " + std::to_string(m.priority)
                 : "priority " + std::to_string(m.priority);
    d = Driver{c.id, c.name, source, m.priority};
    publishEvent(e);
  } else {
    d->priority = m.priority;
  }
  run_.setCommandOverride(m.vessel,
                          ActuatorCommand{m.rudder_rad ? *m.rudder_rad : degToRad(m.rudder_deg), m.nl_rpm, m.nr_rpm});
  if (opt_.clock == ClockMode::kLockstep && m.step) stepOnce();
}

void Server::handle(Client& c, const proto::Subscribe& m) {
  std::vector<std::string> added;
  // every unknown (or unavailable) name goes into one error, however many there are
  std::size_t bad = 0;
  std::string first_field, named;
  for (std::size_t i = 0; i < m.topics.size(); ++i) {
    const TopicInfo* t = findTopic(m.topics[i]);
    if (t && t->available) {
      if (c.topics.insert(t->name).second) added.push_back(t->name);
      // the latest subscribe of a topic sets its limit (none: every message)
      if (const int r = rateTopicIndex(t->name); r >= 0) {
        if (m.max_hz) c.limits[static_cast<std::size_t>(r)] = RateLimit{1.0 / *m.max_hz, m.rate_clock};
        else c.limits[static_cast<std::size_t>(r)].reset();
        for (auto& per_vessel : c.held) per_vessel[static_cast<std::size_t>(r)].pending = false;
      }
      continue;
    }
    if (bad == 0) first_field = "topics[" + std::to_string(i) + "]";
    if (bad < kMaxTopicsNamedInError) {
      // a name is echoed up to 40 bytes, cut at a UTF-8 character boundary, so the reply stays small
      std::string name = m.topics[i];
      if (name.size() > 40) {
        std::size_t cut = 40;
        while (cut > 0 && (static_cast<unsigned char>(name[cut]) & 0xC0) == 0x80) --cut;
        name = name.substr(0, cut) + "...";
      }
      named += (bad ? ", " : "") + json(name).dump(-1, ' ', false, json::error_handler_t::replace) + " (topics[" +
               std::to_string(i) + "]" + (t ? ", not available yet" : "") + ")";
    }
    ++bad;
  }
  if (bad > 0) {
    std::string topics;
    for (const TopicInfo& t : kTopics)
      if (t.available) topics += std::string(topics.empty() ? "" : ", ") + t.name;
    std::string more = bad > kMaxTopicsNamedInError
                           ? " and " + std::to_string(bad - kMaxTopicsNamedInError) + " more"
                           : std::string();
    sendError(c, first_field,
              std::string(bad == 1 ? "unknown topic " : std::to_string(bad) + " unknown topics: ") + named + more +
                  "; expected " + topics,
              "subscribe");
  }
  send(c, proto::encodeAck("subscribe", run_.timeSeconds()));
  // a new subscriber gets the present value at once (a lockstep client needs the state at t before stepping)
  for (const std::string& t : added) {
    if (t == "state") sendState(c);
    if (t == "environment") sendEnvironment(c);
    if (t == "status") send(c, peersLine());
    if (t == "world") publishWorld(&c);
    if (t == "mission") sendMissions(c);
  }
}

void Server::handle(Client& c, const proto::Unsubscribe& m) {
  for (const std::string& t : m.topics) {
    c.topics.erase(t);
    if (const int r = rateTopicIndex(t); r >= 0) {
      c.limits[static_cast<std::size_t>(r)].reset();
      for (auto& per_vessel : c.held) per_vessel[static_cast<std::size_t>(r)] = HeldMessage{};
    }
  }
  send(c, proto::encodeAck("unsubscribe", run_.timeSeconds()));
}

void Server::worldEditDone(Client& c, const std::optional<WorldEditError>& err, const char* type) {
  if (err) {
    sendError(c, err->field, err->message, type);
    return;
  }
  send(c, proto::encodeAck(type, run_.timeSeconds()));
  proto::Event e;
  e.kind = "world_edit";
  e.t_s = run_.timeSeconds();
  e.client = c.name;
  e.detail = type;
  publishEvent(e);
  publishEnvironment();
}

void Server::handle(Client& c, const proto::SetCurrent& m) { worldEditDone(c, run_.applyCurrentEdit(m.edit), "set_current"); }
void Server::handle(Client& c, const proto::SetWind& m) { worldEditDone(c, run_.applyWindEdit(m.edit), "set_wind"); }
void Server::handle(Client& c, const proto::SetWaves& m) { worldEditDone(c, run_.applyWaveEdit(m.edit), "set_waves"); }

void Server::handle(Client& c, const proto::Step& m) {
  if (opt_.clock != ClockMode::kLockstep) {
    sendError(c, "type", std::string("step is accepted only with --clock lockstep; this service runs ") +
                             clockName(opt_.clock), "step");
    return;
  }
  if (c.role != proto::Role::kController) {
    sendError(c, "type", "step needs role \"controller\" in hello; this client is an observer", "step");
    return;
  }
  for (std::uint32_t i = 0; i < m.count && !stopping_; ++i) stepOnce();
}

void Server::handle(Client& c, const proto::Ping& m) { send(c, proto::encodePong(m.id, run_.timeSeconds())); }

// ---- move_to: to the navigation programs subscribed to it, else the in-process navigation ----

void Server::handle(Client& c, const proto::MoveToMsg& m) {
  if (m.vessel >= drivers_.size()) {
    sendError(c, "vessel",
              "expected a vessel index in [0, " + std::to_string(drivers_.size() - 1) + "], found " +
                  std::to_string(m.vessel),
              "move_to");
    return;
  }
  const auto resolved = proto::toMoveTo(m, scenario_.vessels[m.vessel].control.navigation.defaults);
  if (const auto* err = std::get_if<proto::DecodeError>(&resolved)) {
    sendError(c, err->field, err->message, "move_to");
    return;
  }
  const MoveTo& mv = std::get<MoveTo>(resolved);
  // the scenario's checks: waypoints on water of the map, follow-line points apart, ...
  const LandMap& map = run_.state().world.map();
  const IsWater is_water = [&map](double x_m, double y_m) { return !map.isLand({x_m, y_m}); };
  if (const std::string err = validateMoveTo(mv, is_water, &run_.model().georef); !err.empty()) {
    // "moveTo.params.min_speed_mps: expected ..." -> field min_speed_mps; "moveTo.wp2: ..." -> wp2
    std::string field = "wp2";
    if (const auto colon = err.find(':'); err.starts_with("moveTo.") && colon != std::string::npos) {
      field = err.substr(7, colon - 7);
      if (field.starts_with("params.")) field = field.substr(7);
    }
    sendError(c, field, err, "move_to");
    return;
  }
  std::size_t forwarded = 0;
  const std::string line = proto::encodeClientMessage(proto::fromMoveTo(mv, m.vessel));
  for (auto& [id, other] : clients_) {
    if (other->gone || !other->topics.count("move_to")) continue;
    send(*other, line);
    ++forwarded;
  }
  std::string detail;
  if (forwarded > 0) {
    detail = "forwarded to " + std::to_string(forwarded) + " navigation client(s)";
  } else if (auto* nav = dynamic_cast<NavigationController*>(run_.mutableController(m.vessel))) {
    try {
      nav->send(mv);
    } catch (const std::invalid_argument& e) {
      sendError(c, "wp2", e.what(), "move_to");
      return;
    }
    detail = "given to the in-process navigation";
    if (run_.commandOverride(m.vessel))
      detail += " (note: a client drives vessel " + std::to_string(m.vessel) + ", so it takes effect when that client lets go)";
  } else {
    sendError(c, "vessel",
              "no navigation runs for vessel " + std::to_string(m.vessel) +
                  ": start the service with --nav (asvsim-nav) or --nav=internal, or connect a navigation client "
                  "subscribed to topic move_to",
              "move_to");
    return;
  }
  send(c, proto::encodeAck("move_to", run_.timeSeconds(), std::nullopt, detail));
}

// ---- world edits with value ids ----------------------------------------------------

void Server::worldObjectEdited(Client& c, const char* type, std::uint64_t id) {
  send(c, proto::encodeAck(type, run_.timeSeconds(), id));
  proto::Event e;
  e.kind = "world_edit";
  e.t_s = run_.timeSeconds();
  e.client = c.name;
  e.detail = std::string(type) + " id " + std::to_string(id);
  publishEvent(e);
  worldChanged();
}

void Server::worldChanged() {
  if (world_pending_) return;
  world_pending_ = true;
  // edits that arrive together (a GUI drag) make one update, sent as soon as they are handled
  QMetaObject::invokeMethod(&context_, [this] {
    world_pending_ = false;
    if (!stopping_) {
      publishWorld();
      flushAll();
    }
  }, Qt::QueuedConnection);
}

void Server::publishWorld(Client* only) {
  std::vector<std::string> lines;
  const auto sendTo = [&](Client& c) {
    if (c.gone) return;
    if (lines.empty()) lines = proto::encodeWorld(proto::worldReport(run_.state().world, run_.timeSeconds(), ++world_seq_));
    // a slow client skips whole updates (the next one has everything), never a part of one
    if (static_cast<std::size_t>(c.dev->bytesToWrite()) > opt_.skip_state_bytes) {
      ++report_.states_skipped;
      return;
    }
    for (const std::string& l : lines)
      if (!send(c, l)) return;
  };
  if (only) {
    sendTo(*only);
    return;
  }
  for (auto& [id, c] : clients_)
    if (c->topics.count("world")) sendTo(*c);
}

namespace {
std::string staleBoat(std::uint64_t id) {
  return "expected the id of a boat in the world, found " + std::to_string(id) +
         " (removed, or never added; ids come from the add_boat reply)";
}
std::string staleShallow(std::uint64_t id) {
  return "expected the id of a shallow in the world, found " + std::to_string(id) +
         " (removed, or never added; ids come from the add_shallow reply)";
}
}  // namespace

void Server::handle(Client& c, const proto::AddBoat& m) {
  World& world = run_.mutableState().world;
  if (world.boatCount() >= kMaxBoats) {
    sendError(c, "type", "the world holds " + std::to_string(kMaxBoats) + " boats, the most allowed; remove one first",
              "add_boat");
    return;
  }
  BoatDef d = m.def;
  if (m.at) {
    const PointNed p = run_.model().georef.toNed(*m.at);
    d.x_m = p.x_m;
    d.y_m = p.y_m;
  }
  if (const auto err = validateBoatDef(d, world.map())) {
    sendError(c, m.at && (err->field == "x_m" || err->field == "y_m") ? "lat_deg" : err->field, err->message, "add_boat");
    return;
  }
  BoatId id;
  try {
    id = world.addBoat(d);
  } catch (const std::invalid_argument& e) {
    sendError(c, "x_m", e.what(), "add_boat");
    return;
  }
  worldObjectEdited(c, "add_boat", proto::boatWireId(id));
}

void Server::handle(Client& c, const proto::MoveBoat& m) {
  World& world = run_.mutableState().world;
  const BoatId id = proto::boatFromWireId(m.id);
  if (!world.contains(id)) {
    sendError(c, "id", staleBoat(m.id), "move_boat");
    return;
  }
  const Boat& b = world.boat(id);
  BoatDef d = b.def;
  d.x_m = m.x_m.value_or(b.state.x_m);
  d.y_m = m.y_m.value_or(b.state.y_m);
  if (m.at) {
    const PointNed p = run_.model().georef.toNed(*m.at);
    d.x_m = p.x_m;
    d.y_m = p.y_m;
  }
  d.heading_rad = m.heading_deg ? degToRad(wrap360(*m.heading_deg)) : b.state.heading_rad;
  d.speed_mps = b.state.speed_mps;
  if (const auto err = validateBoatDef(d, world.map())) {
    sendError(c, err->field, err->message, "move_boat");
    return;
  }
  world.moveBoat(id, d.x_m, d.y_m, d.heading_rad);
  worldObjectEdited(c, "move_boat", m.id);
}

void Server::handle(Client& c, const proto::RemoveBoat& m) {
  if (!run_.mutableState().world.removeBoat(proto::boatFromWireId(m.id))) {
    sendError(c, "id", staleBoat(m.id), "remove_boat");
    return;
  }
  worldObjectEdited(c, "remove_boat", m.id);
}

void Server::handle(Client& c, const proto::SetBoatSpeed& m) {
  World& world = run_.mutableState().world;
  const BoatId id = proto::boatFromWireId(m.id);
  if (!world.contains(id)) {
    sendError(c, "id", staleBoat(m.id), "set_boat_speed");
    return;
  }
  world.setBoatSpeed(id, m.speed_mps);
  worldObjectEdited(c, "set_boat_speed", m.id);
}

void Server::handle(Client& c, const proto::AddShallow& m) {
  World& world = run_.mutableState().world;
  if (world.shallowIds().size() >= kMaxShallows) {
    sendError(c, "type",
              "the world holds " + std::to_string(kMaxShallows) + " shallows, the most allowed; remove one first",
              "add_shallow");
    return;
  }
  ShallowDef d = m.def;
  if (m.at) {
    const PointNed p = run_.model().georef.toNed(*m.at);
    d.x_m = p.x_m;
    d.y_m = p.y_m;
  }
  if (const auto err = validateShallowDef(d)) {
    sendError(c, err->field, err->message, "add_shallow");
    return;
  }
  worldObjectEdited(c, "add_shallow", proto::shallowWireId(world.addShallow(d)));
}

void Server::handle(Client& c, const proto::MoveShallow& m) {
  World& world = run_.mutableState().world;
  const ShallowId id = proto::shallowFromWireId(m.id);
  if (!world.contains(id)) {
    sendError(c, "id", staleShallow(m.id), "move_shallow");
    return;
  }
  ShallowDef d = world.shallow(id);
  if (m.x_m) d.x_m = *m.x_m;
  if (m.y_m) d.y_m = *m.y_m;
  if (m.at) {
    const PointNed p = run_.model().georef.toNed(*m.at);
    d.x_m = p.x_m;
    d.y_m = p.y_m;
  }
  if (m.axis_deg) d.axis_rad = degToRad(wrap360(*m.axis_deg));
  if (const auto err = validateShallowDef(d)) {
    sendError(c, err->field, err->message, "move_shallow");
    return;
  }
  world.setShallow(id, d);
  worldObjectEdited(c, "move_shallow", m.id);
}

void Server::handle(Client& c, const proto::RemoveShallow& m) {
  if (!run_.mutableState().world.removeShallow(proto::shallowFromWireId(m.id))) {
    sendError(c, "id", staleShallow(m.id), "remove_shallow");
    return;
  }
  worldObjectEdited(c, "remove_shallow", m.id);
}

// ---- faults started at run time ------------------------------------------------------

void Server::handle(Client& c, const proto::InjectFault& m) {
  // the scenario loader's own reader checks the keys, so every fault kind it knows is accepted here
  std::vector<std::pair<std::string, std::string>> fields;
  bool has_start = false;
  for (const proto::FaultField& f : m.fault) {
    fields.emplace_back(f.key, f.value);
    has_start = has_start || f.key == "t_s";
  }
  const double now_s = run_.timeSeconds();
  if (!has_start) {
    char buf[32];
    std::snprintf(buf, sizeof buf, "%.17g", now_s);
    fields.emplace_back("t_s", buf);
  }
  FaultDef def;
  try {
    def = parseFault(withDuration(scenario_, opt_), fields, "inject_fault");
  } catch (const ScenarioError& e) {
    sendError(c, e.keyPath(), e.message(), "inject_fault");
    return;
  }
  if (def.t_s < now_s) {
    sendError(c, "fault.t_s",
              "expected a start time at or after the simulated time now (" + shortNumber(now_s) +
                  " s), found " + shortNumber(def.t_s) + " s; leave t_s out to start at once",
              "inject_fault");
    return;
  }
  try {
    run_.addFault(def);
  } catch (const std::invalid_argument& e) {
    sendError(c, "type", e.what(), "inject_fault");
    return;
  }
  std::string detail = describeFault(def) + " on vessel " + std::to_string(def.vessel) + " from t = " +
                       shortNumber(def.t_s) + " s";
  detail += std::isfinite(def.duration_s) ? " for " + shortNumber(def.duration_s) + " s" : " to the end";
  send(c, proto::encodeAck("inject_fault", now_s, std::nullopt, detail));
  proto::Event e;
  e.kind = "fault_injected";
  e.t_s = now_s;
  e.vessel = def.vessel;
  e.client = c.name;
  e.detail = detail;
  publishEvent(e);
}

// ---- sensor topics: every reading queued during the tick, then the queues are cleared ----

void Server::publishSensors() {
  for (std::size_t v = 0; v < run_.state().sensors.size(); ++v) {
    SensorSuiteState& ss = run_.mutableState().sensors[v];
    const SensorSuiteParams& sp = run_.model().sensors[v];
    const bool new_fix = ss.gps_fixes != gps_fixes_seen_[v];
    gps_fixes_seen_[v] = ss.gps_fixes;
    if (ss.laser_pending.empty() && ss.sonar_pending.empty() && ss.sweeps_pending.empty() && !new_fix) continue;
    std::vector<std::string> laser_lines;  // encoded once, for the first subscriber that needs them
    for (auto& [id, c] : clients_) {
      if (c->gone) continue;
      if (c->topics.count("laser") && sp.laser) {
        if (laser_lines.empty())
          for (const LaserScan& scan : ss.laser_pending) laser_lines.push_back(proto::encodeLaser(v, *sp.laser, scan));
        for (std::size_t i = 0; i < laser_lines.size(); ++i)
          sendLimited(*c, kRateLaser, v, nsToSeconds(ss.laser_pending[i].stamp_ns), laser_lines[i]);
      }
      if (c->topics.count("sonar_ping"))
        for (const auto& p : ss.sonar_pending)
          sendLimited(*c, kRateSonarPing, v, nsToSeconds(p.t_ns), proto::encodeSonarPing(v, nsToSeconds(p.t_ns), p.ping));
      if (c->topics.count("sonar_sweep") && sp.sonar)
        for (const auto& w : ss.sweeps_pending)
          send(*c, proto::encodeSonarSweep(v, nsToSeconds(w.t_ns), sp.sonar->scanlines, sp.sonar->bins, w.matrix), true);
      if (new_fix && c->topics.count("gps"))
        sendLimited(*c, kRateGps, v, nsToSeconds(ss.gps_stamp_ns), proto::encodeGps(v, nsToSeconds(ss.gps_stamp_ns), ss.gps));
    }
    ss.laser_pending.clear();
    ss.sonar_pending.clear();
    ss.sweeps_pending.clear();
  }
}

// ---- the helper program (asvsim-nav) ---------------------------------------------------

void Server::startChild() {
  if (opt_.child_argv.empty()) return;
  const std::string endpoint = report_.endpoints.empty() ? "" : report_.endpoints.front();
  std::vector<std::string> args = opt_.child_argv;
  for (std::string& a : args)
    if (const auto pos = a.find("{endpoint}"); pos != std::string::npos) a.replace(pos, 10, endpoint);
  std::vector<char*> argv;
  for (std::string& a : args) argv.push_back(a.data());
  argv.push_back(nullptr);
  pid_t pid = -1;
  if (::posix_spawn(&pid, argv[0], nullptr, nullptr, argv.data(), environ) != 0)
    throw ServiceError("cannot start " + args[0]);
  child_pid_ = pid;
  if (!opt_.quiet) std::fprintf(stderr, "asvsim: serve: started %s (pid %d)\n", args[0].c_str(), static_cast<int>(pid));
}

void Server::stopChild() {
  if (child_pid_ <= 0) return;
  int status = 0;
  if (::waitpid(child_pid_, &status, WNOHANG) == 0) {
    ::kill(child_pid_, SIGTERM);
    const std::int64_t until = monotonicNs() + 2'000'000'000;
    while (::waitpid(child_pid_, &status, WNOHANG) == 0) {
      if (monotonicNs() > until) {
        ::kill(child_pid_, SIGKILL);
        ::waitpid(child_pid_, &status, 0);
        break;
      }
      std::this_thread::sleep_for(std::chrono::milliseconds(5));
    }
  }
  child_pid_ = -1;
}

// ---- output ---------------------------------------------------------------------

bool Server::send(Client& c, const std::string& line, bool droppable) {
  if (c.gone) return false;
  const auto queued = static_cast<std::size_t>(c.dev->bytesToWrite());
  if (queued > opt_.drop_client_bytes) {
    // a client that does not read never stalls the simulation: it goes
    ++report_.clients_dropped_slow;
    c.closing = true;
    c.abort();
    markGone(c.id);
    return false;
  }
  if (droppable && queued > opt_.skip_state_bytes) {
    ++report_.states_skipped;
    return false;
  }
  c.dev->write(line.data(), static_cast<qint64>(line.size()));
  return true;
}

void Server::sendError(Client& c, std::string_view field, std::string_view message, std::string_view in_reply_to,
                       bool fatal) {
  ++report_.protocol_errors;
  send(c, proto::encodeError(field, message, in_reply_to, fatal));
  if (fatal && !c.closing) {
    c.closing = true;
    c.disconnect();
    // a peer that does not read keeps the graceful close waiting for its bytes: cut it after a while
    const std::uint64_t id = c.id;
    QTimer::singleShot(kFatalCloseGraceMs, &context_, [this, id] {
      auto it = clients_.find(id);
      if (it == clients_.end() || it->second->gone) return;
      it->second->abort();
      markGone(id);
    });
  }
}

void Server::sendState(Client& c) {
  // the present state goes out at once, limit or not (and starts the limit's interval)
  for (std::size_t v = 0; v < run_.model().vessels.size(); ++v) {
    if (sendLimited(c, kRateState, v, run_.timeSeconds(),
                    proto::encodeState(v, run_.model().vessels[v].name, run_.sample(v), run_.state().vessels[v]), true))
      ++report_.states_sent;
  }
}

bool Server::sendLimited(Client& c, int topic, std::size_t vessel, double t_sim_s, const std::string& line, bool force) {
  const std::optional<RateLimit>& lim = c.limits[static_cast<std::size_t>(topic)];
  if (!lim || vessel >= c.held.size()) return send(c, line, true);
  HeldMessage& h = c.held[vessel][static_cast<std::size_t>(topic)];
  const bool wall = lim->clock == proto::RateClock::kWall;
  const double now = wall ? static_cast<double>(monotonicNs()) * 1e-9 : t_sim_s;
  // the interval has passed (or simulated time went back, after a reset): the newest goes out
  if (force || now - h.last_sent_s >= lim->interval_s - 1e-9 || now < h.last_sent_s) {
    h.pending = false;
    h.line.clear();
    if (!send(c, line, true)) return false;
    h.last_sent_s = now;
    return true;
  }
  if (h.pending) ++report_.rate_limited;
  h.pending = true;
  h.line = line;
  if (wall) scheduleHeldFlush(h.last_sent_s + lim->interval_s);
  return false;
}

void Server::scheduleHeldFlush(double due_wall_s) {
  if (held_timer_.isActive() && held_due_s_ <= due_wall_s) return;
  held_due_s_ = due_wall_s;
  const double left_ms = (due_wall_s - static_cast<double>(monotonicNs()) * 1e-9) * 1e3;
  held_timer_.start(static_cast<int>(std::clamp(std::ceil(left_ms), 0.0, 3.6e6)));
}

void Server::flushHeld(bool all) {
  // all: the run stops, every held message goes out; else those whose wall interval has passed
  const double now = static_cast<double>(monotonicNs()) * 1e-9;
  double next_due = std::numeric_limits<double>::infinity();
  for (auto& [id, c] : clients_) {
    if (c->gone) continue;
    for (std::size_t v = 0; v < c->held.size(); ++v)
      for (std::size_t t = 0; t < kRateTopics; ++t) {
        HeldMessage& h = c->held[v][t];
        const std::optional<RateLimit>& lim = c->limits[t];
        if (!h.pending || !lim) continue;
        const bool wall = lim->clock == proto::RateClock::kWall;
        if (!all && !wall) continue;
        const double due = h.last_sent_s + lim->interval_s;
        if (!all && now < due - 1e-6) {
          next_due = std::min(next_due, due);
          continue;
        }
        h.pending = false;
        if (send(*c, h.line, true)) {
          if (t == kRateState) ++report_.states_sent;
          if (wall) h.last_sent_s = now;
        }
        h.line.clear();
      }
  }
  if (std::isfinite(next_due)) scheduleHeldFlush(next_due);
  flushAll();
}

const Server::MissionReported* Server::reportedMission(std::size_t vessel) const {
  const std::optional<MissionReported>& r = mission_reported_[vessel];
  if (!r) return nullptr;
  const auto it = clients_.find(r->client_id);
  if (it == clients_.end() || it->second->gone || !it->second->topics.count("move_to")) return nullptr;
  return &*r;
}

void Server::handle(Client& c, const proto::MissionMsg& m) {
  // only a navigation program (it gets the move_to) knows the mission it executes
  if (!c.topics.count("move_to")) {
    sendError(c, "type",
              "mission reports come from a navigation program: subscribe to topic move_to first (docs/protocol.md, "
              "mission)",
              "mission");
    return;
  }
  if (m.report.vessel >= mission_reported_.size()) {
    sendError(c, "vessel",
              "expected a vessel index in [0, " + std::to_string(mission_reported_.size() - 1) + "], found " +
                  std::to_string(m.report.vessel),
              "mission");
    return;
  }
  MissionReported r{c.id, ++mission_reports_, m.report};
  r.report.source = "client";
  r.report.client = c.name;
  mission_reported_[m.report.vessel] = std::move(r);
}

proto::MissionReport Server::missionOf(std::size_t vessel, std::uint64_t* revision) const {
  // the mission of the navigation a move_to for this vessel goes to (section move_to)
  *revision = 0;
  for (const auto& [id, c] : clients_)
    if (!c->gone && c->topics.count("move_to")) {
      if (const MissionReported* rep = reportedMission(vessel)) {
        *revision = rep->seq;
        return rep->report;
      }
      proto::MissionReport r;
      r.vessel = vessel;
      r.t_s = run_.timeSeconds();
      r.source = "external";
      return r;
    }
  if (const auto* nav = dynamic_cast<const NavigationController*>(run_.controller(vessel))) {
    *revision = nav->missionRevision();
    return proto::missionReport(vessel, run_.timeSeconds(), *nav);
  }
  proto::MissionReport r;
  r.vessel = vessel;
  r.t_s = run_.timeSeconds();
  r.source = "none";
  return r;
}

void Server::sendMissions(Client& c) {
  for (std::size_t v = 0; v < run_.model().vessels.size(); ++v) {
    std::uint64_t rev = 0;
    send(c, proto::encodeMission(missionOf(v, &rev)));
  }
}

void Server::checkMissions() {
  bool forwarded = false;
  for (const auto& [id, c] : clients_) forwarded = forwarded || (!c->gone && c->topics.count("move_to"));
  for (std::size_t v = 0; v < mission_sent_.size(); ++v) {
    const auto* nav = forwarded ? nullptr : dynamic_cast<const NavigationController*>(run_.controller(v));
    const MissionReported* reported = forwarded ? reportedMission(v) : nullptr;
    const char* source = reported ? "client" : forwarded ? "external" : nav ? "navigation" : "none";
    const std::uint64_t rev = reported ? reported->seq : nav ? nav->missionRevision() : 0;
    MissionSent& sent = mission_sent_[v];
    if (sent.valid && sent.source == source && sent.revision == rev) continue;
    sent = MissionSent{source, rev, true};
    std::string line;
    for (auto& [id, c] : clients_) {
      if (c->gone || !c->topics.count("mission")) continue;
      if (line.empty()) {
        std::uint64_t r = 0;
        line = proto::encodeMission(missionOf(v, &r));
      }
      send(*c, line);
    }
  }
}

void Server::publishStates() {
  std::vector<std::string> lines;
  for (auto& [id, c] : clients_) {
    if (c->gone || !c->topics.count("state")) continue;
    if (lines.empty())
      for (std::size_t v = 0; v < run_.model().vessels.size(); ++v)
        lines.push_back(proto::encodeState(v, run_.model().vessels[v].name, run_.sample(v), run_.state().vessels[v]));
    for (std::size_t v = 0; v < lines.size(); ++v)
      if (sendLimited(*c, kRateState, v, run_.timeSeconds(), lines[v])) ++report_.states_sent;
  }
}

proto::EnvironmentReport Server::environmentReport(std::size_t vessel) const {
  const Sample s = run_.sample(vessel);
  const EnvironmentParams& p = run_.model().environment;
  proto::EnvironmentReport e;
  e.vessel = vessel;
  e.t_s = s.t_s;
  e.current_manual = p.current.manual;
  e.wind_manual = p.wind.manual;
  e.waves_mode = p.waves.mode == WaveParams::Mode::kOff ? "off" : p.waves.mode == WaveParams::Mode::kManual ? "manual"
                                                                                                           : "from_wind";
  e.current_speed_kn = mpsToKnots(s.current_speed_mps);
  e.current_toward_deg = s.current_toward_deg;
  e.wind_speed_kn = mpsToKnots(s.wind_speed_mps);
  e.wind_from_deg = s.wind_from_deg;
  e.wave_amplitude_m = s.wave_amplitude_m;
  e.wave_period_s = s.wave_period_s;
  e.wave_length_m = s.wave_length_m;
  e.wave_toward_deg = wrap360(radToDeg(run_.state().environment.waves.toward_rad));
  return e;
}

void Server::sendEnvironment(Client& c) {
  for (std::size_t v = 0; v < run_.model().vessels.size(); ++v) send(c, proto::encodeEnvironment(environmentReport(v)), true);
}

void Server::publishEnvironment() {
  std::vector<std::string> lines;
  for (auto& [id, c] : clients_) {
    if (c->gone || !c->topics.count("environment")) continue;
    if (lines.empty())
      for (std::size_t v = 0; v < run_.model().vessels.size(); ++v)
        lines.push_back(proto::encodeEnvironment(environmentReport(v)));
    for (const std::string& l : lines) send(*c, l, true);
  }
}

void Server::publishEvent(const proto::Event& e) {
  const std::string line = proto::encodeEvent(e);
  for (auto& [id, c] : clients_)
    if (!c->gone && c->topics.count("events")) send(*c, line);
  // the event log (summary.json "events"), bounded: a flood of events must not grow the service without limit
  if (event_log_.size() < kMaxLoggedEvents) event_log_.push_back(json::parse(line));
  else ++events_not_logged_;
  if (!opt_.quiet)
    std::fprintf(stderr, "asvsim: serve: t=%.2f s: %s%s%s%s%s\n", e.t_s, e.kind.c_str(), e.client.empty() ? "" : " by ",
                 e.client.c_str(), e.vessel ? (" (vessel " + std::to_string(*e.vessel) + ")").c_str() : "",
                 e.detail.empty() ? "" : (": " + e.detail).c_str());
}

void Server::publishSimEvents() {
  // groundings, collisions, bad commands and faults the step logged (SimEvent) go out as `events` too
  const std::vector<SimEvent>& all = run_.state().events;
  for (; sim_events_seen_ < all.size(); ++sim_events_seen_) {
    const SimEvent& se = all[sim_events_seen_];
    proto::Event e;
    e.kind = se.kind;
    e.t_s = se.t_s;
    e.vessel = se.vessel;
    e.x_m = se.x_m;
    e.y_m = se.y_m;
    e.other = se.other;
    char where[96];
    std::snprintf(where, sizeof where, " at x = %.2f m, y = %.2f m", se.x_m, se.y_m);
    e.detail = se.other + where;
    publishEvent(e);
  }
}

void Server::flushAll() {
  // push what the sockets accept now without blocking; Qt writes the rest from the event loop
  for (auto& [id, c] : clients_) {
    if (c->gone) continue;
    if (auto* l = qobject_cast<QLocalSocket*>(c->dev)) l->flush();
    else if (auto* t = qobject_cast<QTcpSocket*>(c->dev)) t->flush();
  }
}

// ---- the clock --------------------------------------------------------------------

void Server::stepOnce() {
  if (stopping_) return;
  if (run_.done()) {
    stop("duration");
    return;
  }
  const std::int64_t t_start = monotonicNs();
  if (first_step_ns_ < 0) first_step_ns_ = t_start;
  run_.stepControlPeriod();
  publishSimEvents();
  checkMissions();
  for (std::size_t v = 0; v < csv_.size(); ++v) csv_[v]->write(run_.sample(v));
  publishSensors();
  publishStates();
  for (auto& a : opt_.adapters) a->afterStep();
  if (run_.controlPeriods() % env_every_ == 0) {
    publishEnvironment();
    publishWorld();
    publishPeers();
  }
  flushAll();
  last_step_ns_ = monotonicNs();
  report_.timing.step_ms.add(static_cast<double>(last_step_ns_ - t_start) * 1e-6);
  if (run_.done()) stop("duration");
}

std::int64_t Server::deadlineNs(std::uint64_t k) const {
  return t0_ns_ + static_cast<std::int64_t>(std::llround(static_cast<double>(k) * wall_period_ns_));
}

void Server::onRealtimeTick(std::uint64_t k) {
  if (stopping_) return;
  // the tick is delivered kWakeLeadNs early; the last stretch is waited here,
  // in the thread that steps, so no thread hop sits between deadline and step
  const std::int64_t deadline = deadlineNs(k);
  waitUntilNs(deadline, opt_.spin_ns);
  const std::int64_t now = monotonicNs();
  const double lateness_ms = static_cast<double>(now - deadline) * 1e-6;
  report_.timing.lateness_ms.add(lateness_ms);
  if (lateness_ms > report_.timing.late_threshold_ms) ++report_.timing.late_ticks;
  if (last_tick_ns_ > 0) report_.timing.period_ms.add(static_cast<double>(now - last_tick_ns_) * 1e-6);
  last_tick_ns_ = now;
  stepOnce();
}

void Server::scheduleQtTimerTick() {
  if (stopping_) return;
  ++qt_k_;
  // the precise timer (1 ms resolution, wakes when the event loop is idle)
  // brings the loop to kQtTimerLeadNs before the deadline
  const std::int64_t early_ns = deadlineNs(qt_k_) - monotonicNs() - kQtTimerLeadNs;
  qt_timer_.start(static_cast<int>(std::max<std::int64_t>(0, early_ns / 1'000'000)));
}

void Server::onFastTimer() {
  // run free for about a millisecond, then let the event loop service the sockets
  const std::int64_t until = monotonicNs() + 1'000'000;
  while (!stopping_ && monotonicNs() < until) {
    const std::int64_t now = monotonicNs();
    if (last_tick_ns_ > 0) report_.timing.period_ms.add(static_cast<double>(now - last_tick_ns_) * 1e-6);
    last_tick_ns_ = now;
    stepOnce();
  }
}

void Server::applyRealtimeScheduling() {
  TimingReport& t = report_.timing;
  t.rt_priority_requested = opt_.rt_priority;
  pthread_getschedparam(pthread_self(), &saved_policy_, &saved_param_);
  std::string note = makeThreadRealtime(opt_.rt_priority);
  if (opt_.rt_priority > 0 && note.empty()) {
    sched_changed_ = true;
    t.rt_priority_applied = opt_.rt_priority;
    // the pages in use now stay in memory: no page fault inside a tick
    if (mlockall(MCL_CURRENT) == 0) t.memory_locked = true;
    else note = std::string("mlockall refused: ") + std::strerror(errno);
  }
  t.scheduling_note = note;
  if (!note.empty() && !opt_.quiet)
    std::fprintf(stderr, "asvsim: serve: --rt-priority %d: %s (needs root or CAP_SYS_NICE; running without)\n",
                 opt_.rt_priority, note.c_str());
}

void Server::restoreScheduling() {
  if (!sched_changed_) return;
  pthread_setschedparam(pthread_self(), saved_policy_, &saved_param_);
  if (report_.timing.memory_locked) munlockall();
  sched_changed_ = false;
}

void Server::startClock() {
  t0_ns_ = monotonicNs();
  wall_period_ns_ = static_cast<double>(run_.model().control_period_ns) / opt_.speed;
  switch (opt_.clock) {
    case ClockMode::kRealtime: {
      applyRealtimeScheduling();
      if (opt_.pacer == Pacer::kThread) {
        tick_fd_ = ::eventfd(0, EFD_NONBLOCK | EFD_CLOEXEC);
        if (tick_fd_ < 0) throw ServiceError(std::string("eventfd for the realtime pacer: ") + std::strerror(errno));
        tick_notifier_ = std::make_unique<QSocketNotifier>(tick_fd_, QSocketNotifier::Read);
        QObject::connect(tick_notifier_.get(), &QSocketNotifier::activated, &context_, [this] {
          // the ticks that came since the last read, in order (a loop that fell behind catches up)
          std::uint64_t n = 0;
          if (::read(tick_fd_, &n, sizeof n) != static_cast<ssize_t>(sizeof n)) return;
          for (std::uint64_t i = 0; i < n; ++i) onRealtimeTick(next_tick_++);
        });
        pacer_ = std::thread([this] {
          makeThreadRealtime(opt_.rt_priority);  // its outcome is the event loop thread's, reported once
          const std::uint64_t one = 1;
          for (std::uint64_t k = 1; !pacer_stop_.load(); ++k) {
            sleepUntilNs(deadlineNs(k) - kWakeLeadNs);
            if (pacer_stop_.load()) break;
            if (::write(tick_fd_, &one, sizeof one) != static_cast<ssize_t>(sizeof one)) break;
          }
        });
      } else {
        qt_timer_.setSingleShot(true);
        qt_timer_.setTimerType(Qt::PreciseTimer);
        QObject::connect(&qt_timer_, &QTimer::timeout, &context_, [this] {
          onRealtimeTick(qt_k_);
          scheduleQtTimerTick();
        });
        scheduleQtTimerTick();
      }
      break;
    }
    case ClockMode::kFast:
      fast_timer_.setInterval(0);
      QObject::connect(&fast_timer_, &QTimer::timeout, &context_, [this] { onFastTimer(); });
      fast_timer_.start();
      break;
    case ClockMode::kLockstep:
      break;  // steps come from the controlling client's messages
  }
}

void Server::stop(const std::string& reason) {
  if (stopping_) return;
  stopping_ = true;
  report_.reason = reason;
  held_timer_.stop();
  flushHeld(true);  // a rate-limited client gets the latest of each topic before `stopped`
  proto::Event e;
  e.kind = "stopped";
  e.t_s = run_.timeSeconds();
  e.detail = reason;
  publishEvent(e);
  flushAll();
  loop_.quit();
}

// ---- adapters ---------------------------------------------------------------------

void Server::drive(std::size_t vessel, const std::string& source, std::optional<ActuatorCommand> command) {
  if (vessel >= drivers_.size()) return;
  std::optional<Driver>& d = drivers_[vessel];
  if (!command) {
    if (d && d->client_id == 0 && d->source == source) d.reset();
    run_.setCommandOverride(vessel, std::nullopt);
    return;
  }
  // an adapter drives like a client with id 0 and the highest priority: a native controller is displaced
  if (!d || d->client_id != 0 || d->source != source) {
    proto::Event e;
    e.kind = d ? "controller_changed" : "controller_claimed";
    e.t_s = run_.timeSeconds();
    e.vessel = vessel;
    e.client = source;
    e.source = source;
    e.detail = d ? "adapter took over from \"" + d->client + "\"" : "adapter";
    d = Driver{0, source, source, std::numeric_limits<int>::max()};
    publishEvent(e);
  }
  run_.setCommandOverride(vessel, *command);
}

void Server::reset() {
  // everything simulated starts over; who drives which vessel (a connection, not simulated state) stays,
  // with the command it holds
  const double t_before = run_.timeSeconds();
  std::vector<std::optional<ActuatorCommand>> held;
  for (std::size_t v = 0; v < drivers_.size(); ++v) held.push_back(run_.commandOverride(v));
  publishSimEvents();
  run_.resetTo(*initial_run_);
  sim_events_seen_ = run_.state().events.size();
  for (MissionSent& m : mission_sent_) m.valid = false;  // fresh controllers: their missions go out again
  checkMissions();
  worldChanged();  // world subscribers get the world as it is at the start again
  for (std::size_t v = 0; v < drivers_.size(); ++v)
    if (drivers_[v]) run_.setCommandOverride(v, held[v]);
  for (std::size_t v = 0; v < gps_fixes_seen_.size(); ++v) gps_fixes_seen_[v] = run_.state().sensors[v].gps_fixes;
  ++resets_;
  // the time series so far is kept beside the new one: timeseries.csv -> timeseries.reset-1.csv
  for (std::size_t v = 0; v < csv_.size(); ++v) {
    csv_[v].reset();
    const fs::path now = fs::path(report_.run_dir) / csvName(v);
    fs::path kept = now;
    kept.replace_extension(".reset-" + std::to_string(resets_) + ".csv");
    std::error_code ec;
    fs::rename(now, kept, ec);
    csv_[v] = std::make_unique<CsvTimeseriesWriter>(now.string());
    csv_[v]->write(run_.sample(v));
  }
  for (auto& a : opt_.adapters) a->afterReset();
  proto::Event e;
  e.kind = "reset";
  e.t_s = run_.timeSeconds();
  char buf[200];
  std::snprintf(buf, sizeof buf,
                "the run was put back to its start from t = %.6f s (reset %llu): state, world, controllers, "
                "sensors and faults as at t = 0",
                t_before, static_cast<unsigned long long>(resets_));
  e.detail = buf;
  publishEvent(e);
  publishStates();
  flushAll();
}

std::string Server::csvName(std::size_t v) const {
  return v == 0 ? "timeseries.csv" : "timeseries_" + std::to_string(v) + "_" + run_.model().vessels[v].name + ".csv";
}

void Server::event(const std::string& kind, std::optional<std::size_t> vessel, const std::string& detail) {
  proto::Event e;
  e.kind = kind;
  e.t_s = run_.timeSeconds();
  e.vessel = vessel;
  e.detail = detail;
  publishEvent(e);
}

std::string Server::peersLine() const {
  proto::PeersReport r;
  r.t_s = run_.timeSeconds();
  for (const auto& a : opt_.adapters) {
    const AdapterStatus st = a->status();
    r.adapters.push_back({st.kind, st.endpoint, st.up, st.peers, st.rx, st.tx, st.drops, st.last_error});
  }
  for (const auto& [id, c] : clients_)
    if (!c->gone) r.clients.push_back({id, c->name, c->endpoint});
  return proto::encodePeers(r);
}

void Server::publishPeers() {
  std::string line;
  for (auto& [id, c] : clients_) {
    if (c->gone || !c->topics.count("status")) continue;
    if (line.empty()) line = peersLine();
    send(*c, line, true);
  }
}

// ---- files ------------------------------------------------------------------------

void Server::writeEndpoints() {
  json j;
  j["pid"] = ::getpid();
  j["endpoints"] = report_.endpoints;
  j["laser_endpoints"] = report_.laser_endpoints;
  if (child_pid_ > 0) j["child_pid"] = child_pid_;
  j["clock"] = clockName(opt_.clock);
  j["scenario"] = scenario_.name;
  writeFileAtomically((fs::path(report_.run_dir) / "endpoints.json").string(), j.dump(2) + "\n");
}

json statsJson(const RunningStats& s) {
  return {{"count", s.count()}, {"mean", s.mean()}, {"sd", s.sd()}, {"min", s.min()}, {"max", s.max()}};
}

void Server::writeSummary() {
  const TimingReport& t = report_.timing;
  json j;
  j["scenario"] = scenario_.name;
  j["clock"] = clockName(opt_.clock);
  j["speed"] = opt_.speed;
  j["reason"] = report_.reason;
  j["t_s"] = report_.t_s;
  j["control_period_s"] = nsToSeconds(run_.model().control_period_ns);
  j["control_periods"] = report_.control_periods;
  j["resets"] = resets_;
  // every `events` message of the run, in order (the first kMaxLoggedEvents; events_total counts them all)
  j["events"] = event_log_;
  j["events_total"] = event_log_.size() + events_not_logged_;
  if (events_not_logged_ > 0) j["events_not_logged"] = events_not_logged_;
  char hash[32];
  std::snprintf(hash, sizeof hash, "%016llx", static_cast<unsigned long long>(report_.state_hash));
  j["state_hash"] = hash;
  j["endpoints"] = report_.endpoints;
  j["timing"] = {{"period_ms", statsJson(t.period_ms)},
                 {"lateness_ms", statsJson(t.lateness_ms)},
                 {"step_ms", statsJson(t.step_ms)},
                 {"late_ticks", t.late_ticks},
                 {"late_threshold_ms", t.late_threshold_ms},
                 {"spin_ms", static_cast<double>(opt_.spin_ns) * 1e-6},
                 {"scheduling", {{"policy", t.rt_priority_applied > 0 ? "SCHED_FIFO" : "SCHED_OTHER"},
                                 {"priority_requested", t.rt_priority_requested},
                                 {"priority", t.rt_priority_applied},
                                 {"memory_locked", t.memory_locked},
                                 {"note", t.scheduling_note}}},
                 {"wall_s", t.wall_s},
                 {"periods_per_wall_s", t.periods_per_wall_s}};
  j["clients"] = {{"accepted", report_.clients_accepted},
                  {"max_concurrent", max_concurrent_},
                  {"dropped_slow", report_.clients_dropped_slow},
                  {"refused", report_.clients_refused},
                  {"protocol_errors", report_.protocol_errors},
                  {"states_sent", report_.states_sent},
                  {"states_skipped", report_.states_skipped},
                  {"rate_limited", report_.rate_limited}};
  json vessels = json::array();
  for (std::size_t v = 0; v < run_.model().vessels.size(); ++v) {
    json final_state;
    const auto& cols = sampleColumns();
    const auto vals = sampleValues(run_.sample(v));
    for (std::size_t i = 0; i < cols.size(); ++i) final_state[cols[i]] = vals[i];
    vessels.push_back({{"name", run_.model().vessels[v].name}, {"final", final_state}});
  }
  j["vessels"] = vessels;
  if (!report_.adapters.empty()) j["adapters"] = json::parse(peersLine())["adapters"];
  report_.summary_path = (fs::path(report_.run_dir) / "summary.json").string();
  writeFileAtomically(report_.summary_path, j.dump(2) + "\n");
}

// ---- the run ------------------------------------------------------------------------

ServiceReport Server::run() {
  if (!QCoreApplication::instance()) throw ServiceError("runService needs a QCoreApplication");
  // the service's sockets talk to peers the user named (NMEA, ArduPilot,
  // clients): never through a desktop proxy (Qt would ask libproxy, in a
  // thread of its own, before each UDP datagram and TCP connect)
  QNetworkProxy::setApplicationProxy(QNetworkProxy::NoProxy);
  if (!(opt_.speed > 0.0) || !std::isfinite(opt_.speed))
    throw ServiceError("--speed: expected a positive number, found " + std::to_string(opt_.speed));
  report_.run_dir = prepareRunDir(opt_.run_dir);
  listenAll();
  // one vessel, one commanding adapter: two command streams on one vessel would take it from each other every frame
  std::map<std::size_t, std::string> commanded;
  for (auto& a : opt_.adapters) {
    const auto v = a->commandedVessel();
    if (!v) continue;
    const AdapterStatus st = a->status();
    const std::string who = st.kind + " " + st.endpoint;
    if (const std::string e = vesselIndexError(*v, run_.model().vessels.size()); !e.empty())
      throw ServiceError(who + ": " + e);
    if (const auto it = commanded.find(*v); it != commanded.end())
      throw ServiceError(who + " and " + it->second + " would both command vessel " + std::to_string(*v) + " (" +
                         run_.model().vessels[*v].name +
                         "); give each its own vessel (--can-vessel, --ardupilot-vessel; docs/protocol.md, "
                         "\"Who drives a vessel\")");
    commanded.emplace(*v, who);
  }
  for (auto& a : opt_.adapters) {
    if (a->ownsClock() && opt_.clock != ClockMode::kLockstep)
      throw ServiceError(a->status().kind + " " + a->status().endpoint + " steps the simulation: it needs --clock lockstep");
    a->start(*this);
  }

  if (scenario_.outputs.timeseries) {
    for (std::size_t v = 0; v < run_.model().vessels.size(); ++v) {
      csv_.push_back(std::make_unique<CsvTimeseriesWriter>((fs::path(report_.run_dir) / csvName(v)).string()));
      csv_.back()->write(run_.sample(v));
    }
  }

  // SIGINT/SIGTERM end the run cleanly through the event loop
  if (::pipe2(g_signal_pipe, O_CLOEXEC | O_NONBLOCK) != 0) throw ServiceError("cannot create the signal pipe");
  struct sigaction sa {}, old_int {}, old_term {}, old_pipe {};
  sa.sa_handler = onStopSignal;
  sigemptyset(&sa.sa_mask);
  ::sigaction(SIGINT, &sa, &old_int);
  ::sigaction(SIGTERM, &sa, &old_term);
  struct sigaction ign {};
  ign.sa_handler = SIG_IGN;
  ::sigaction(SIGPIPE, &ign, &old_pipe);
  QSocketNotifier notifier(g_signal_pipe[0], QSocketNotifier::Read);
  QObject::connect(&notifier, &QSocketNotifier::activated, &context_, [this] {
    char buf[16];
    while (::read(g_signal_pipe[0], buf, sizeof buf) > 0) {
    }
    stop("signal");
  });
  QTimer wall_limit;
  if (opt_.max_wall_s > 0.0) {
    wall_limit.setSingleShot(true);
    QObject::connect(&wall_limit, &QTimer::timeout, &context_, [this] { stop("max_wall"); });
    wall_limit.start(static_cast<int>(std::min(opt_.max_wall_s * 1000.0, 2e9)));
  }

  startChild();
  writeEndpoints();
  if (!opt_.quiet) {
    std::string eps;
    for (const auto& e : report_.endpoints) eps += " " + e;
    std::fprintf(stderr, "asvsim: serve: %s on%s (clock %s), run dir %s\n", scenario_.name.c_str(), eps.c_str(),
                 clockName(opt_.clock), report_.run_dir.c_str());
  }

  // a run with nothing to do ends at once
  if (run_.done()) stop("duration");
  else startClock();
  if (!stopping_) loop_.exec();

  pacer_stop_ = true;
  if (pacer_.joinable()) pacer_.join();
  tick_notifier_.reset();
  if (tick_fd_ >= 0) ::close(tick_fd_);
  tick_fd_ = -1;
  restoreScheduling();
  for (auto& a : opt_.adapters) {
    a->stop();
    report_.adapters.push_back(a->status());
  }
  qt_timer_.stop();
  fast_timer_.stop();
  // give the clients a moment to receive the `stopped` event, then close
  for (auto& [id, c] : clients_) {
    if (c->gone) continue;
    c->dev->waitForBytesWritten(100);
    c->abort();
  }
  for (auto& [id, lc] : laser_clients_) {
    QObject::disconnect(lc->dev, nullptr, &context_, nullptr);
    delete lc->dev;
  }
  laser_clients_.clear();
  for (auto& s : local_servers_) s->close();
  for (auto& s : tcp_servers_) s->close();
  for (const std::string& f : socket_files_) ::unlink(f.c_str());
  for (auto& [id, c] : clients_) {
    QObject::disconnect(c->dev, nullptr, &context_, nullptr);
    delete c->dev;
  }
  clients_.clear();
  QCoreApplication::processEvents();  // run the deleteLater of reaped sockets
  stopChild();

  ::sigaction(SIGINT, &old_int, nullptr);
  ::sigaction(SIGTERM, &old_term, nullptr);
  ::sigaction(SIGPIPE, &old_pipe, nullptr);
  ::close(g_signal_pipe[0]);
  ::close(g_signal_pipe[1]);
  g_signal_pipe[0] = g_signal_pipe[1] = -1;

  for (auto& w : csv_) w->flush();
  report_.t_s = run_.timeSeconds();
  report_.control_periods = run_.controlPeriods();
  report_.state_hash = stateHash(run_.state());
  if (first_step_ns_ >= 0) {
    report_.timing.wall_s = static_cast<double>(last_step_ns_ - first_step_ns_) * 1e-9;
    if (report_.timing.wall_s > 0.0)
      report_.timing.periods_per_wall_s = static_cast<double>(report_.timing.step_ms.count() - 1) / report_.timing.wall_s;
  }
  writeSummary();
  return report_;
}

}  // namespace

ServiceReport runService(const Scenario& scenario, const ServiceOptions& options) {
  Server server(scenario, options);
  return server.run();
}

std::string reportLine(const ServiceReport& r) {
  const TimingReport& t = r.timing;
  char buf[512];
  int n = std::snprintf(buf, sizeof buf, "asvsim: serve: stopped (%s) at t=%.2f s after %llu control periods; ",
                        r.reason.c_str(), r.t_s, static_cast<unsigned long long>(r.control_periods));
  if (t.period_ms.count() > 0 && t.lateness_ms.count() > 0) {
    n += std::snprintf(buf + n, sizeof buf - static_cast<std::size_t>(n),
                       "period mean %.3f ms, sd %.3f ms, max %.3f ms, late ticks %llu (> %.1f ms); ", t.period_ms.mean(),
                       t.period_ms.sd(), t.period_ms.max(), static_cast<unsigned long long>(t.late_ticks),
                       t.late_threshold_ms);
  }
  std::snprintf(buf + n, sizeof buf - static_cast<std::size_t>(n), "%.0f periods/s; results in %s",
                t.periods_per_wall_s, r.summary_path.c_str());
  return buf;
}

}  // namespace asvsim::service

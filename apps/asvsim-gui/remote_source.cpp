#include "remote_source.hpp"

#include <algorithm>
#include <chrono>
#include <functional>
#include <map>
#include <set>
#include <cmath>

#include <QCoreApplication>
#include <QElapsedTimer>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QLocalSocket>
#include <QNetworkProxy>
#include <QTcpSocket>
#include <QTimer>

#include "asvsim/core/units.hpp"
#include "asvsim/io/protocol/codec.hpp"
#include "asvsim/sim/runner.hpp"

namespace asvsim::gui {
namespace {

/// The state message's fields (docs/protocol.md section 5), onto the Sample.
struct StateField {
  const char* name;
  double Sample::* member;
};
constexpr StateField kStateFields[] = {
    {"t_s", &Sample::t_s},
    {"x_m", &Sample::x_m},
    {"y_m", &Sample::y_m},
    {"lat_deg", &Sample::lat_deg},
    {"lon_deg", &Sample::lon_deg},
    {"heading_deg", &Sample::heading_deg},
    {"course_deg", &Sample::course_deg},
    {"sog_mps", &Sample::sog_mps},
    {"u_mps", &Sample::u_mps},
    {"v_mps", &Sample::v_mps},
    {"r_dps", &Sample::r_dps},
    {"rdot_dps2", &Sample::rdot_dps2},
    {"nl_rpm", &Sample::nl_rpm},
    {"nr_rpm", &Sample::nr_rpm},
    {"rudder_deg", &Sample::rudder_deg},
    {"uflow_mps", &Sample::uflow_mps},
    {"pitch_deg", &Sample::pitch_deg},
    {"roll_deg", &Sample::roll_deg},
    {"current_speed_mps", &Sample::current_speed_mps},
    {"current_toward_deg", &Sample::current_toward_deg},
    {"wind_speed_mps", &Sample::wind_speed_mps},
    {"wind_from_deg", &Sample::wind_from_deg},
    {"wave_amplitude_m", &Sample::wave_amplitude_m},
    {"wave_period_s", &Sample::wave_period_s},
    {"wave_length_m", &Sample::wave_length_m},
};

/// Topics the window can draw, in the order they are asked for.
const QStringList kWantedTopics = {"state", "environment", "events", "laser", "sonar_ping", "gps", "status", "world", "mission"};

/// Topics the window asks for at most kDisplayHz messages a second of wall time
/// (subscribe max_hz, docs/protocol.md): a served run faster than real time
/// (--clock fast, ArduPilot lockstep at 1200 Hz) sends thousands of states a
/// second, and the window shows one snapshot per 33 ms anyway. sonar_ping is
/// not limited: every scanline goes into the sweep picture.
const QStringList kDisplayRateTopics = {"state", "laser", "gps"};
constexpr double kDisplayHz = 30.0;

QStringList stringList(const QJsonValue& v) {
  QStringList out;
  for (const QJsonValue& e : v.toArray()) out << e.toString();
  return out;
}

/// One line for a client or peer of a `status` message, whatever fields it has.
QString describe(const QJsonValue& v) {
  if (v.isString()) return v.toString();
  if (!v.isObject()) return QString::fromUtf8(QJsonDocument(QJsonArray{v}).toJson(QJsonDocument::Compact)).mid(1).chopped(1);
  const QJsonObject o = v.toObject();
  QStringList head, rest;
  for (const char* k : {"name", "client", "kind", "protocol", "role", "state", "connected", "address", "endpoint"}) {
    const QJsonValue f = o.value(k);
    if (f.isUndefined() || f.isNull()) continue;
    head << (f.isBool() ? QString("%1 %2").arg(k, f.toBool() ? "yes" : "no") : f.toVariant().toString());
  }
  for (auto it = o.begin(); it != o.end(); ++it) {
    const QString k = it.key();
    if (QStringList{"name", "client", "kind", "protocol", "role", "state", "connected", "address", "endpoint"}.contains(k)) continue;
    if (it->isObject() || it->isArray()) continue;
    rest << QString("%1 %2").arg(k, it->toVariant().toString());
  }
  return head.join(" · ") + (rest.isEmpty() ? QString() : "  (" + rest.join(", ") + ")");
}

std::vector<Arrow> uniformArrows(const VectorFieldParams& p) {
  std::vector<Arrow> out;
  for (int r = 0; r < p.rows; ++r)
    for (int c = 0; c < p.cols; ++c)
      out.push_back({p.origin_x_m + r * p.spacing_m, p.origin_y_m + c * p.spacing_m, p.manual_speed_mps, p.manual_toward_rad});
  return out;
}

}  // namespace

/// Lives in the RemoteSource's thread: socket, parsing, snapshot building.
class RemoteClient : public QObject {
 public:
  RemoteClient(RemoteSource* owner, QString address, const Scenario& scenario) : owner_(owner), address_(std::move(address)) {
    // the static world: map, georeference, hulls, field grids, sensors, shallows
    const ScenarioRun run(scenario);
    const SimModel& m = run.model();
    map_ = m.map;
    georef_ = m.georef;
    environment_ = m.environment;
    scenario_name_ = scenario.name;
    for (const auto& v : m.vessels) hulls_.push_back({v.hull.length_m, v.hull.beam_m});
    if (!m.sensors.empty()) {
      laser_ = m.sensors[0].laser;
      sonar_ = m.sensors[0].sonar;
    }
    run.state().world.forEachShallow([&](const ShallowDef& d, ShallowId id) { shallows_.push_back({id, d}); });
  }

  void init() {
    if (address_.startsWith("unix:")) {
      local_ = new QLocalSocket(this);
      dev_ = local_;
      connect(local_, &QLocalSocket::connected, this, &RemoteClient::onConnected);
      connect(local_, &QLocalSocket::disconnected, this, &RemoteClient::onLost);
      connect(local_, &QLocalSocket::errorOccurred, this, [this](QLocalSocket::LocalSocketError) { onError(local_->errorString()); });
    } else {
      tcp_ = new QTcpSocket(this);
      tcp_->setProxy(QNetworkProxy::NoProxy);  // the server the user named, not a desktop proxy
      dev_ = tcp_;
      connect(tcp_, &QTcpSocket::connected, this, &RemoteClient::onConnected);
      connect(tcp_, &QTcpSocket::disconnected, this, &RemoteClient::onLost);
      connect(tcp_, &QTcpSocket::errorOccurred, this, [this](QAbstractSocket::SocketError) { onError(tcp_->errorString()); });
    }
    connect(dev_, &QIODevice::readyRead, this, &RemoteClient::onReadyRead);
    retry_ = new QTimer(this);
    retry_->setSingleShot(true);
    connect(retry_, &QTimer::timeout, this, &RemoteClient::connectNow);
    auto* rate = new QTimer(this);
    connect(rate, &QTimer::timeout, this, &RemoteClient::onSecond);
    rate->start(1000);
    move_timer_ = new QTimer(this);
    move_timer_->setSingleShot(true);
    connect(move_timer_, &QTimer::timeout, this, &RemoteClient::sendMoves);
    auto* pub = new QTimer(this);
    connect(pub, &QTimer::timeout, this, [this] {
      if (dirty_) publish();
    });
    pub->start(33);
    publish();
    connectNow();
  }

  void shutdown() {
    closing_ = true;
    if (local_) local_->abort();
    if (tcp_) tcp_->abort();
  }

  void send(const std::string& line) {
    if (!dev_ || !connected_) {
      owner_->postMessage("not connected: the edit was not sent");
      return;
    }
    dev_->write(line.data(), static_cast<qint64>(line.size()));
  }

 private:
  void setInfo(const std::function<void(ConnectionInfo&)>& f) {
    {
      std::lock_guard<std::mutex> lock(owner_->mutex_);
      f(owner_->info_);
    }
    owner_->postConnectionChanged();
  }

  void connectNow() {
    if (closing_) return;
    buffer_.clear();
    if (local_) {
      local_->abort();
      local_->connectToServer(address_.mid(5));
    } else {
      tcp_->abort();
      const QString hp = address_.mid(4);
      const int colon = static_cast<int>(hp.lastIndexOf(':'));
      QString host = hp.left(colon);
      if (host.startsWith('[')) host = host.mid(1, host.size() - 2);
      tcp_->connectToHost(host, static_cast<quint16>(hp.mid(colon + 1).toUInt()));
    }
  }

  void onConnected() {
    connected_ = true;
    protocol::Hello h;
    h.client = "asvsim-gui";
    h.role = protocol::Role::kObserver;
    const std::string line = protocol::encodeClientMessage(h);
    dev_->write(line.data(), static_cast<qint64>(line.size()));
    setInfo([](ConnectionInfo& c) { c.detail = "hello sent"; });
  }

  void onError(const QString& what) {
    if (closing_) return;
    setInfo([&](ConnectionInfo& c) { c.detail = what; });
    if (!connected_) scheduleRetry();
  }

  void onLost() {
    if (closing_) return;
    const bool was = connected_;
    connected_ = false;
    if (was) {
      ever_lost_ = true;
      setInfo([](ConnectionInfo& c) {
        c.state = ConnectionInfo::State::kLost;
        c.peers.clear();
      });
      owner_->postMessage(QString("connection to %1 lost").arg(address_));
      dirty_ = true;
    }
    scheduleRetry();
  }

  void scheduleRetry() {
    if (!retry_->isActive()) retry_->start(1000);
  }

  void onSecond() {
    const std::uint64_t n = received_ - received_last_second_;
    received_last_second_ = received_;
    setInfo([&](ConnectionInfo& c) {
      c.messages_per_s = static_cast<double>(n);
      c.messages = received_;
    });
    // the measured realtime factor
    const double wall = clock_.isValid() ? static_cast<double>(clock_.nsecsElapsed()) * 1e-9 : 0.0;
    if (wall > 0.0) rt_factor_ = (t_s_ - rt_t0_) / wall;
    clock_.start();
    rt_t0_ = t_s_;
    if (n > 0) dirty_ = true;
  }

  void onReadyRead() {
    buffer_ += dev_->readAll();
    qsizetype nl;
    while ((nl = buffer_.indexOf('\n')) >= 0) {
      QByteArray line = buffer_.left(nl);
      buffer_.remove(0, nl + 1);
      if (line.endsWith('\r')) line.chop(1);
      if (line.isEmpty()) continue;
      ++received_;
      if (line.startsWith("{\"type\":\"world\"")) {  // the server's own encoding: parsed by the codec
        onWorld(line);
        continue;
      }
      QJsonParseError err{};
      const QJsonDocument doc = QJsonDocument::fromJson(line, &err);
      if (!doc.isObject()) continue;
      if (doc.object().value("type").toString() == "mission") {  // parsed by the codec
        onMission(line);
        continue;
      }
      handle(doc.object());
    }
  }

  void handle(const QJsonObject& o) {
    const QString type = o.value("type").toString();
    if (type == "state") onState(o);
    else if (type == "environment") onEnvironment(o);
    else if (type == "events") onEvent(o);
    else if (type == "welcome") onWelcome(o);
    else if (type == "error") onServerError(o);
    else if (type == "peers" || type == "status") onStatus(o);
    else if (type == "ack") onAck(o);
    else if (type == "laser") onLaser(o);
    else if (type == "sonar_ping") onSonarPing(o);
    else if (type == "world") onWorld(QJsonDocument(o).toJson(QJsonDocument::Compact));
    // pong, gps, sonar_sweep: nothing to draw (the gps positions are in `state`)
  }

  void onWelcome(const QJsonObject& o) {
    const double t = o.value("t_s").toDouble();
    if (t + 1e-9 < t_s_) {  // a new run behind the same address: start the drawing over
      tracks_.clear();
      history_.clear();
      events_.clear();
      reached_listed_.clear();
      next_history_s_ = 0.0;
    }
    t_s_ = t;
    duration_s_ = o.value("duration_s").toDouble();
    speed_ = o.value("speed").toDouble();
    clock_name_ = o.value("clock").toString();
    names_.clear();
    for (const QJsonValue& v : o.value("vessels").toArray()) names_.push_back(v.toObject().value("name").toString().toStdString());
    samples_.resize(std::max(samples_.size(), names_.size()));
    tracks_.resize(samples_.size());
    const QStringList offered = stringList(o.value("topics"));
    QStringList want, missing;
    for (const QString& t2 : kWantedTopics) (offered.contains(t2) ? want : missing) << t2;
    world_topic_ = want.contains("world");
    world_ = protocol::WorldAssembler{};
    mission_known_ = false;
    // two subscriptions: the high-rate topics at the display's rate in wall time, the rest as they come
    // (a server without rate limits ignores max_hz and sends everything, as before)
    subscriptions_.clear();
    protocol::Subscribe limited, plain;
    limited.max_hz = kDisplayHz;
    limited.rate_clock = protocol::RateClock::kWall;
    QStringList limited_names, plain_names;
    for (const QString& t2 : want) {
      const bool lim = kDisplayRateTopics.contains(t2);
      (lim ? limited : plain).topics.push_back(t2.toStdString());
      (lim ? limited_names : plain_names) << t2;
    }
    for (const auto& [sub, names] : {std::pair{&limited, &limited_names}, std::pair{&plain, &plain_names}}) {
      if (sub->topics.empty()) continue;
      subscriptions_.push_back(*names);
      const std::string line = protocol::encodeClientMessage(*sub);
      dev_->write(line.data(), static_cast<qint64>(line.size()));
    }
    const QString server = QString("%1, clock %2%3, protocol %4")
                               .arg(o.value("server").toString(), clock_name_,
                                    clock_name_ == "realtime" ? QString(" ×%1").arg(speed_) : QString(),
                                    QString::number(o.value("version").toInt()));
    const bool again = ever_lost_;
    // a server that offers the `move_to` topic speaks the protocol additions of
    // move_to, add_boat, move_boat, add_shallow (docs/protocol.md section 4)
    {
      std::lock_guard<std::mutex> lock(owner_->mutex_);
      owner_->extended_ = offered.contains("move_to");
    }
    setInfo([&](ConnectionInfo& c) {
      c.state = ConnectionInfo::State::kConnected;
      c.server = server;
      c.topics = want;
      c.unavailable = missing;
      c.detail = QString("client id %1").arg(o.value("client_id").toInteger());
      if (again) ++c.reconnects;
    });
    owner_->postMessage(QString("attached to %1 (%2)").arg(address_, server));
    dirty_ = true;
  }

  void onServerError(const QJsonObject& o) {
    const QString field = o.value("field").toString();
    const QString msg = o.value("message").toString();
    if (o.value("in_reply_to").toString() == "subscribe" && field.startsWith("topics[")) {
      // "topic not available": drawn without it (the error comes before the ack of its subscribe)
      const int i = field.mid(7).chopped(1).toInt();
      const QStringList& names = subscriptions_.empty() ? QStringList{} : subscriptions_.front();
      const QString topic = i >= 0 && i < names.size() ? names[i] : field;
      setInfo([&](ConnectionInfo& c) {
        c.topics.removeAll(topic);
        if (!c.unavailable.contains(topic)) c.unavailable << topic;
      });
      return;
    }
    const QString in = o.value("in_reply_to").toString();
    if (in == "add_shallow" && !pending_shallows_.empty() && !world_topic_) pending_shallows_.erase(pending_shallows_.begin());
    if (in == "move_to" && !pending_moves_.empty()) pending_moves_.erase(pending_moves_.begin());
    owner_->postMessage(QString("server: %1%2%3").arg(o.value("in_reply_to").toString(), field.isEmpty() ? "" : " " + field + ": ", msg));
  }

  void onState(const QJsonObject& o) {
    const std::size_t v = static_cast<std::size_t>(std::max<qint64>(0, o.value("vessel").toInteger()));
    if (v >= 64) return;
    if (samples_.size() <= v) {
      samples_.resize(v + 1);
      tracks_.resize(v + 1);
    }
    if (names_.size() <= v) names_.resize(v + 1);
    names_[v] = o.value("name").toString().toStdString();
    Sample& s = samples_[v];
    for (const StateField& f : kStateFields) s.*(f.member) = o.value(f.name).toDouble();
    have_state_ = true;
    if (v == 0) {
      if (s.t_s + 1e-9 < t_s_ - 1.0) {  // time went back: a new run
        tracks_.assign(tracks_.size(), {});
        history_.clear();
        next_history_s_ = 0.0;
      }
      t_s_ = s.t_s;
      if (s.t_s + 1e-9 >= next_history_s_) {
        history_.push_back({s.t_s, s.sog_mps, s.u_mps, s.heading_deg, s.course_deg, s.nl_rpm, s.nr_rpm, s.rudder_deg});
        if (history_.size() > 20000) history_.erase(history_.begin(), history_.begin() + 10000);
        next_history_s_ = s.t_s + 0.25;
      }
    }
    auto& tr = tracks_[v];
    const Vec2 p{s.x_m, s.y_m};
    if (tr.empty() || std::hypot(p.x - tr.back().x, p.y - tr.back().y) > 0.5) tr.push_back(p);
    dirty_ = true;
  }

  void onEnvironment(const QJsonObject& o) {
    const QJsonObject c = o.value("current").toObject(), w = o.value("wind").toObject(), wv = o.value("waves").toObject();
    environment_.current.manual = c.value("mode").toString() == "manual";
    environment_.current.manual_speed_mps = knotsToMps(c.value("speed_kn").toDouble());
    environment_.current.manual_toward_rad = degToRad(c.value("toward_deg").toDouble());
    environment_.wind.manual = w.value("mode").toString() == "manual";
    environment_.wind.manual_speed_mps = knotsToMps(w.value("speed_kn").toDouble());
    environment_.wind.manual_toward_rad = degToRad(wrap360(w.value("from_deg").toDouble() + 180.0));
    const QString mode = wv.value("mode").toString();
    environment_.waves.mode = mode == "manual" ? WaveParams::Mode::kManual : mode == "off" ? WaveParams::Mode::kOff : WaveParams::Mode::kFromWind;
    waves_.amplitude_m = wv.value("amplitude_m").toDouble();
    waves_.period_s = wv.value("period_s").toDouble();
    waves_.length_m = wv.value("length_m").toDouble();
    waves_.toward_rad = degToRad(wv.value("toward_deg").toDouble());
    if (environment_.waves.mode == WaveParams::Mode::kManual) {
      environment_.waves.amplitude_m = waves_.amplitude_m;
      environment_.waves.period_s = waves_.period_s;
      environment_.waves.length_m = waves_.length_m;
      environment_.waves.toward_rad = waves_.toward_rad;
    }
    have_environment_ = true;
    dirty_ = true;
  }

  void onEvent(const QJsonObject& o) {
    SimEvent e;
    e.t_s = o.value("t_s").toDouble();
    e.kind = o.value("kind").toString().toStdString();
    e.vessel = static_cast<std::size_t>(std::max<qint64>(0, o.value("vessel").toInteger()));
    e.x_m = o.value("x_m").toDouble(samples_.empty() ? 0.0 : samples_[0].x_m);
    e.y_m = o.value("y_m").toDouble(samples_.empty() ? 0.0 : samples_[0].y_m);
    QStringList who;
    for (const char* k : {"client", "source"})
      if (!o.value(k).toString().isEmpty()) who << o.value(k).toString();
    QString other = o.value("other").toString();
    if (other.isEmpty()) other = who.join("/");
    if (!o.value("detail").toString().isEmpty()) other += (other.isEmpty() ? "" : ": ") + o.value("detail").toString();
    e.other = other.toStdString();
    events_.push_back(e);
    if (events_.size() > 500) events_.erase(events_.begin(), events_.begin() + 100);
    dirty_ = true;
  }

  void onStatus(const QJsonObject& o) {
    QStringList peers;
    for (const QJsonValue& v : o.value("clients").toArray()) {
      const QJsonObject cl = v.toObject();
      peers << QString("client %1 %2 (%3)").arg(cl.value("id").toVariant().toString(), cl.value("name").toString(),
                                                cl.value("endpoint").toString());
    }
    for (const QJsonValue& v : o.value("adapters").toArray()) {
      const QJsonObject a = v.toObject();
      QStringList ps;
      for (const QJsonValue& p : a.value("peers").toArray()) ps << p.toString();
      QString line = QString("%1 %2 %3: %4; rx %5 tx %6 drops %7")
                         .arg(a.value("kind").toString(), a.value("endpoint").toString(), a.value("up").toBool() ? "up" : "down",
                              ps.isEmpty() ? QString("no peer") : ps.join(", "), a.value("rx").toVariant().toString(),
                              a.value("tx").toVariant().toString(), a.value("drops").toVariant().toString());
      if (!a.value("last_error").toString().isEmpty()) line += "; " + a.value("last_error").toString();
      peers << line;
    }
    for (const char* k : {"peers", "hardware"})  // other shapes: shown as they come
      for (const QJsonValue& e : o.value(k).toArray()) peers << describe(e);
    setInfo([&](ConnectionInfo& c) { c.peers = peers; });
  }

  void onAck(const QJsonObject& o) {
    const QString what = o.value("in_reply_to").toString();
    if (what == "subscribe" && !subscriptions_.empty()) subscriptions_.erase(subscriptions_.begin());
    if (what == "add_shallow" && !pending_shallows_.empty() && !world_topic_) {
      ShallowView sv{ShallowId{}, pending_shallows_.front()};
      pending_shallows_.erase(pending_shallows_.begin());
      shallows_.push_back(sv);
      dirty_ = true;
    } else if (what == "move_to" && !pending_moves_.empty()) {
      const MoveTo m = pending_moves_.front();
      pending_moves_.erase(pending_moves_.begin());
      // the server's `mission` for vessel 0 follows and is the one drawn
      if (mission_known_) return;
      if (m.flag == MoveToFlag::kNewWp) waypoints_.clear();
      WaypointView wv;
      wv.mode = m.mode;
      wv.wp1 = resolveWaypoint(m.wp1, &georef_);
      wv.wp2 = resolveWaypoint(m.wp2, &georef_);
      wv.tolerance_m = m.params ? m.params->tolerance_m : 3.0;
      waypoints_.push_back(wv);
      dirty_ = true;
    }
  }

  /// A `mission` line: vessel 0's mission as the served navigation holds it. With
  /// source "navigation" or "client" it replaces what is drawn; otherwise (a
  /// navigation program that does not report its mission, or none) the moveTos
  /// this window sent are drawn, as acked.
  void onMission(const QByteArray& line) {
    const auto m = protocol::decodeMission(std::string_view(line.constData(), static_cast<std::size_t>(line.size())));
    if (!m || m->vessel != 0) return;
    // the in-process navigation's, or the one a navigation program (asvsim-nav) reported
    const bool known = m->source == "navigation" || m->source == "client";
    if (!known) {
      if (mission_known_) waypoints_.clear();  // the served mission no longer applies
      mission_known_ = false;
      dirty_ = true;
      return;
    }
    mission_known_ = true;
    waypoints_.clear();
    for (const MissionLeg& l : m->legs) {
      WaypointView wv;
      wv.mode = l.mode;
      wv.wp1 = l.wp1;
      wv.wp2 = l.wp2;
      wv.tolerance_m = l.params.tolerance_m;
      wv.reached = l.status == MissionLeg::Status::kReached;
      wv.active = l.status == MissionLeg::Status::kActive;
      waypoints_.push_back(wv);
      // a waypoint reached is listed with the events, as in-process
      if (wv.reached && reached_listed_.insert(l.index).second) {
        events_.push_back(waypointReachedEvent(l.index, l.t_reached_s, l.wp2));
      }
    }
    dirty_ = true;
  }

  /// A `world` line: every boat and shallow of the served world, in one or more parts.
  void onWorld(const QByteArray& line) {
    auto part = protocol::decodeWorldPart(std::string_view(line.constData(), static_cast<std::size_t>(line.size())));
    if (!part) return;
    auto whole = world_.feed(std::move(*part));
    if (!whole) return;
    world_t_s_ = whole->t_s;
    boats_.clear();
    boats_.reserve(whole->boats.size());
    for (const protocol::WorldBoat& b : whole->boats) {
      BoatView v;
      v.id = protocol::boatFromWireId(b.id);
      v.def = b.now;
      v.state.x_m = b.now.x_m;
      v.state.y_m = b.now.y_m;
      v.state.heading_rad = b.now.heading_rad;
      v.state.speed_mps = b.now.speed_mps;
      boats_.push_back(v);
    }
    shallows_.clear();
    for (const protocol::WorldShallow& sh : whole->shallows) shallows_.push_back({protocol::shallowFromWireId(sh.id), sh.def});
    pending_shallows_.clear();
    dirty_ = true;
  }

 public:
  /// A boat dragged on the map: the latest position of each boat goes out at most
  /// every 50 ms (a drag makes a mouse move every few milliseconds; each edit is an
  /// event and a world update for every client of the server).
  void queueMove(std::uint64_t wire_id, double x_m, double y_m) {
    moves_[wire_id] = {x_m, y_m};
    if (!move_timer_->isActive()) move_timer_->start(50);
    // drawn where it was dropped at once (publish() sails it on from the last
    // world update, so it is set back by that much); the server's next world
    // update, after the move, puts the served position in its place
    const double dt = std::clamp(t_s_ - world_t_s_, 0.0, 2.0);
    for (BoatView& b : boats_) {
      if (protocol::boatWireId(b.id) != wire_id) continue;
      b.state.x_m = x_m - b.state.speed_mps * std::cos(b.state.heading_rad) * dt;
      b.state.y_m = y_m - b.state.speed_mps * std::sin(b.state.heading_rad) * dt;
      publish();
    }
  }

  /// Without the `world` topic: remembered until the server's ack, then drawn.
  void expectShallow(const ShallowDef& d) {
    if (!world_topic_) pending_shallows_.push_back(d);
  }
  void expectMoveTo(const MoveTo& m) { pending_moves_.push_back(m); }

 private:
  void sendMoves() {
    for (const auto& [id, at] : moves_) {
      protocol::MoveBoat m;
      m.id = id;
      m.x_m = at.first;
      m.y_m = at.second;
      send(protocol::encodeClientMessage(m));
    }
    moves_.clear();
  }

  void onLaser(const QJsonObject& o) {
    if (!laser_) return;
    if (o.contains("vessel") && o.value("vessel").toInteger() != 0) return;
    const QJsonArray r = o.value(o.contains("ranges_mm") ? "ranges_mm" : "ranges_m").toArray();
    const double scale = o.contains("ranges_mm") ? 1.0 : 1000.0;
    laser_scan_.ranges_mm.clear();
    laser_scan_.hits.clear();
    for (const QJsonValue& v : r) laser_scan_.ranges_mm.push_back(static_cast<std::uint32_t>(std::max(0.0, v.toDouble() * scale)));
    const QJsonArray hits = o.value("hits").toArray();
    if (hits.size() == r.size())
      for (const QJsonValue& v : hits) laser_scan_.hits.push_back(static_cast<LaserHit>(std::clamp(v.toInt(), 0, 3)));
    laser_scan_.stamp_ns = secondsToNs(o.value("t_s").toDouble());
    dirty_ = true;
  }

  void onSonarPing(const QJsonObject& o) {
    if (!sonar_) return;
    if (o.contains("vessel") && o.value("vessel").toInteger() != 0) return;
    const int line = o.value("line").toInt(-1);
    const QJsonArray bins = o.value(o.contains("bins") ? "bins" : "echoes").toArray();
    const int nb = sonar_->bins, nl = sonar_->scanlines;
    if (line < 0 || line >= nl || nb <= 0) return;
    sonar_matrix_.resize(static_cast<std::size_t>(nl * nb), 0);
    for (int i = 0; i < nb && i < bins.size(); ++i)
      sonar_matrix_[static_cast<std::size_t>(line * nb + i)] = static_cast<std::uint8_t>(std::clamp(bins[i].toInt(), 0, 255));
    sonar_line_ = line;
    sonar_range_m_ = o.value("range_m").toDouble(sonar_range_m_);
    dirty_ = true;
  }

  void publish() {
    auto s = std::make_shared<Snapshot>();
    {
      std::lock_guard<std::mutex> lock(owner_->mutex_);
      s->serial = owner_->snapshot_ ? owner_->snapshot_->serial + 1 : 1;
    }
    s->scenario_name = scenario_name_;
    s->t_s = t_s_;
    s->duration_s = duration_s_;
    s->running = connected_ && clock_name_ != "lockstep";
    s->speed_factor = clock_name_ == "realtime" ? speed_ : 0.0;
    s->realtime_factor = rt_factor_;
    s->map = map_;
    s->georef = georef_;
    for (std::size_t v = 0; v < samples_.size(); ++v) {
      VesselView vv;
      vv.name = v < names_.size() ? names_[v] : std::string();
      if (v < hulls_.size()) {
        vv.length_m = hulls_[v].first;
        vv.beam_m = hulls_[v].second;
      }
      vv.sample = samples_[v];
      vv.track = tracks_[v];
      s->vessels.push_back(std::move(vv));
    }
    s->shallows = shallows_;
    // boats sail straight at their speed (turning only at land): between the server's
    // world updates (one a simulated second) they are drawn where that puts them now
    const double dt = std::clamp(t_s_ - world_t_s_, 0.0, 2.0);
    s->boats.reserve(boats_.size());
    for (const BoatView& b : boats_) {
      BoatView v = b;
      v.state.x_m += v.state.speed_mps * std::cos(v.state.heading_rad) * dt;
      v.state.y_m += v.state.speed_mps * std::sin(v.state.heading_rad) * dt;
      v.hull = heptagonHull(v.def.length_m, v.def.width_m);
      const double c = std::cos(v.state.heading_rad), sn = std::sin(v.state.heading_rad);
      for (Vec2& q : v.hull) q = {v.state.x_m + q.x * c - q.y * sn, v.state.y_m + q.x * sn + q.y * c};
      s->boats.push_back(v);
    }
    s->environment = environment_;
    // the fields: uniform manual values on the grid; an automatic field is only known at the vessels
    const auto fieldOrVessels = [&](const VectorFieldParams& p, bool current) {
      if (p.manual || !have_state_) return p.manual ? uniformArrows(p) : std::vector<Arrow>{};
      std::vector<Arrow> out;
      for (const Sample& v : samples_)
        out.push_back(current ? Arrow{v.x_m, v.y_m, v.current_speed_mps, degToRad(v.current_toward_deg)}
                              : Arrow{v.x_m, v.y_m, v.wind_speed_mps, degToRad(wrap360(v.wind_from_deg + 180.0))});
      return out;
    };
    s->current_arrows = fieldOrVessels(environment_.current, true);
    s->wind_arrows = fieldOrVessels(environment_.wind, false);
    s->waves = waves_;
    if (!have_environment_ && !samples_.empty()) {
      s->waves.amplitude_m = samples_[0].wave_amplitude_m;
      s->waves.period_s = samples_[0].wave_period_s;
      s->waves.length_m = samples_[0].wave_length_m;
    }
    if (s->waves.period_s > 0.0) s->waves.phase_rad = std::fmod(2.0 * kPi * t_s_ / s->waves.period_s, 2.0 * kPi);
    s->laser = laser_;
    s->laser_scan = laser_scan_;
    s->sonar = sonar_;
    s->sonar_matrix = sonar_matrix_;
    s->sonar_line = sonar_line_;
    s->sonar_range_m = sonar_ ? (sonar_range_m_ > 0.0 ? sonar_range_m_ : sonar_->range_slow_m) : 0.0;
    s->events = events_;
    s->waypoints = waypoints_;
    const std::size_t hist_n = std::min<std::size_t>(history_.size(), 2400);
    s->history.assign(history_.end() - static_cast<std::ptrdiff_t>(hist_n), history_.end());
    {
      std::lock_guard<std::mutex> lock(owner_->mutex_);
      owner_->snapshot_ = std::move(s);
    }
    dirty_ = false;
  }

  RemoteSource* owner_;
  QString address_;
  QLocalSocket* local_ = nullptr;
  QTcpSocket* tcp_ = nullptr;
  QIODevice* dev_ = nullptr;
  QTimer* retry_ = nullptr;
  QTimer* move_timer_ = nullptr;
  std::map<std::uint64_t, std::pair<double, double>> moves_;  ///< dragged boats not sent yet: x, y [m]
  QByteArray buffer_;
  bool connected_ = false, closing_ = false, ever_lost_ = false, dirty_ = true;
  bool have_state_ = false, have_environment_ = false;
  std::uint64_t received_ = 0, received_last_second_ = 0;
  QElapsedTimer clock_;
  double rt_t0_ = 0.0, rt_factor_ = 0.0;
  std::vector<QStringList> subscriptions_;  ///< the topics of each subscribe not acked yet, in order
  bool mission_known_ = false;  ///< the server reports vessel 0's mission (topic mission, source navigation)
  std::set<std::size_t> reached_listed_;  ///< mission legs whose arrival is in events_

  // from the scenario file
  std::shared_ptr<const LandMap> map_;
  Georef georef_;
  std::string scenario_name_;
  std::vector<std::pair<double, double>> hulls_;
  std::optional<LaserParams> laser_;
  std::optional<SonarParams> sonar_;
  std::vector<ShallowView> shallows_;  ///< replaced by the server's with the `world` topic
  // from the server
  bool world_topic_ = false;          ///< subscribed to `world`
  protocol::WorldAssembler world_;
  std::vector<BoatView> boats_;       ///< as of world_t_s_
  double world_t_s_ = 0.0;
  EnvironmentParams environment_;
  WaveState waves_;
  QString clock_name_;
  double t_s_ = 0.0, duration_s_ = 0.0, speed_ = 0.0;
  std::vector<std::string> names_;
  std::vector<Sample> samples_;
  std::vector<std::vector<Vec2>> tracks_;
  std::vector<HistoryPoint> history_;
  double next_history_s_ = 0.0;
  std::vector<SimEvent> events_;
  std::vector<WaypointView> waypoints_;
  std::vector<ShallowDef> pending_shallows_;
  std::vector<MoveTo> pending_moves_;
  LaserScan laser_scan_;
  std::vector<std::uint8_t> sonar_matrix_;
  int sonar_line_ = -1;
  double sonar_range_m_ = 0.0;
};

// ---------------------------------------------------------------------------

// Every call between the window and the client goes through a CallQueue
// (call_queue.hpp), none through a queued Qt call.
RemoteSource::RemoteSource(QString address, const Scenario& scenario, QObject* parent) : SimSource(parent) {
  info_.state = ConnectionInfo::State::kConnecting;
  info_.address = address;
  client_ = new RemoteClient(this, address, scenario);
  client_->moveToThread(&thread_);
  // the client's queue is not its child: the last call deletes the client
  client_calls_ = new CallQueue;
  client_calls_->moveToThread(&thread_);
  thread_.setObjectName("asvsim-attach");
  thread_.start();
  client_calls_->postAndWait([c = client_] { c->init(); });
}

RemoteSource::~RemoteSource() {
  client_calls_->postAndWait([c = client_] {
    c->shutdown();
    delete c;  // with its sockets and timers, in their thread
  });
  thread_.quit();
  thread_.wait();
  delete client_calls_;  // its thread has ended
}

bool RemoteSource::validAddress(const QString& a, QString* why) {
  bool ok = false;
  if (a.startsWith("unix:")) ok = a.size() > 5;
  else if (a.startsWith("tcp:")) {
    const QString hp = a.mid(4);
    const qsizetype colon = hp.lastIndexOf(':');
    bool num = false;
    const uint port = colon > 0 ? hp.mid(colon + 1).toUInt(&num) : 0;
    ok = colon > 0 && num && port > 0 && port < 65536;
  }
  if (!ok && why) *why = QString("%1: expected unix:PATH or tcp:HOST:PORT").arg(a);
  return ok;
}

SnapshotPtr RemoteSource::latest() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return snapshot_;
}

ConnectionInfo RemoteSource::connection() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return info_;
}

SourceCapabilities RemoteSource::capabilities() const {
  bool ext = false;
  {
    std::lock_guard<std::mutex> lock(mutex_);
    ext = extended_;
  }
  SourceCapabilities c;
  c.run_controls = c.reset = c.recording = c.open_scenario = false;
  c.move_to = c.boats = c.shallows = ext;
  c.world_edits = true;
  c.why_run = "attached: the server runs the clock (asvsim serve --clock/--speed/--duration); the protocol has no run control";
  c.why_move_to = "attached: this server's protocol has no move_to message (docs/protocol.md; it offers no move_to topic)";
  c.why_boats = "attached: this server's protocol has no add_boat/move_boat message (docs/protocol.md)";
  c.why_shallows = "attached: this server's protocol has no add_shallow message (docs/protocol.md)";
  c.why_recording = "attached: the server writes the time series into its run directory (outputs.timeseries)";
  c.why_open = "attached: the scenario is the server's";
  return c;
}

void RemoteSource::sendLine(std::string line) {
  client_calls_->post([c = client_, l = std::move(line)] { c->send(l); });
}


void RemoteSource::setWind(const FieldEdit& e) { sendLine(protocol::encodeClientMessage(protocol::SetWind{e})); }
void RemoteSource::setCurrent(const FieldEdit& e) { sendLine(protocol::encodeClientMessage(protocol::SetCurrent{e})); }
void RemoteSource::setWaves(const WaveEdit& e) { sendLine(protocol::encodeClientMessage(protocol::SetWaves{e})); }

void RemoteSource::addBoat(const BoatDef& d) {
  if (!capabilities().boats) return emit message(capabilities().why_boats);
  sendLine(protocol::encodeClientMessage(protocol::AddBoat{d, std::nullopt}));
}

void RemoteSource::moveBoat(BoatId id, double x_m, double y_m) {
  if (!capabilities().boats) return emit message(capabilities().why_boats);
  client_calls_->post([c = client_, w = protocol::boatWireId(id), x_m, y_m] { c->queueMove(w, x_m, y_m); });
}

void RemoteSource::addShallow(const ShallowDef& d) {
  if (!capabilities().shallows) return emit message(capabilities().why_shallows);
  client_calls_->post([c = client_, d] { c->expectShallow(d); });
  sendLine(protocol::encodeClientMessage(protocol::AddShallow{d, std::nullopt}));
}

void RemoteSource::sendMoveTo(std::size_t vessel, const MoveTo& m) {
  if (!capabilities().move_to) return emit message(capabilities().why_move_to);
  client_calls_->post([c = client_, m] { c->expectMoveTo(m); });
  sendLine(protocol::encodeClientMessage(protocol::fromMoveTo(m, vessel)));
}

void RemoteSource::setRecording(const std::string& path) {
  if (!path.empty()) emit message(capabilities().why_recording);
}
void RemoteSource::load(Scenario, std::string) { emit message(capabilities().why_open); }

void RemoteSource::runFor(double seconds) {
  const double t0 = latest()->t_s;
  QElapsedTimer wall;
  wall.start();
  while (latest()->t_s < t0 + seconds && wall.elapsed() < 30000) {
    QCoreApplication::processEvents(QEventLoop::AllEvents, 20);
    QThread::msleep(5);
  }
}

}  // namespace asvsim::gui

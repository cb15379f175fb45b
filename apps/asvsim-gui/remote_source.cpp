#include "remote_source.hpp"

#include "remote_client.hpp"

namespace asvsim::gui {

// Every call between the window and the client goes through a CallQueue
// (call_queue.hpp), none through a queued Qt call.
RemoteSource::RemoteSource(QString address, const Scenario& scenario, std::optional<std::string> token, QObject* parent)
    : SimSource(parent) {
  info_.state = ConnectionInfo::State::kConnecting;
  info_.address = address;
  client_ = new RemoteClient(this, address, scenario, std::move(token));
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
  thread_.join();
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
  sendLine(protocol::encodeClientMessage(protocol::AddBoat{d, std::nullopt, {}}));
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

// The seed laser protocol endpoint: bytes in, the session's replies out.

#include "laser_endpoint.hpp"

#include <cstdio>

#include <QCoreApplication>
#include <QLocalSocket>
#include <QTcpSocket>

#include "sessions.hpp"

namespace asvsim::service {
namespace {
/// Bytes of laser requests handled at a time (64 requests, at most ~280 kB of replies).
constexpr qint64 kLaserReadPiece = 256;
}  // namespace

void LaserEndpoint::adopt(QIODevice* dev, std::function<void()> disconnect) {
  dev->setParent(nullptr);
  if (connections_.size() >= max_clients_) {
    // the seed protocol has no reply for this: the connection is closed at once
    ++report_.clients_refused;
    if (!quiet_)
      std::fprintf(stderr, "asvsim: serve: laser connection refused: %zu open, the most allowed (--max-clients)\n",
                   connections_.size());
    abortDevice(dev);
    dev->deleteLater();
    return;
  }
  limitReadBuffer(dev);
  const std::uint64_t id = next_id_++;
  connections_.emplace(id, std::make_unique<Connection>(Connection{
      dev, std::move(disconnect),
      laser_protocol::LaserSession(laser_protocol::laserParamsWire(*run_.model().sensors[vessel_].laser))}));
  QObject::connect(dev, &QIODevice::readyRead, context_, [this, id] { onBytes(id); });
  auto gone = [this, id] { drop(id); };
  if (auto* l = qobject_cast<QLocalSocket*>(dev))
    QObject::connect(l, &QLocalSocket::disconnected, context_, [gone] {
      QMetaObject::invokeMethod(QCoreApplication::instance(), gone, Qt::QueuedConnection);
    });
  else if (auto* t = qobject_cast<QTcpSocket*>(dev))
    QObject::connect(t, &QTcpSocket::disconnected, context_, [gone] {
      QMetaObject::invokeMethod(QCoreApplication::instance(), gone, Qt::QueuedConnection);
    });
  QMetaObject::invokeMethod(context_, [this, id] { onBytes(id); }, Qt::QueuedConnection);
}

void LaserEndpoint::onBytes(std::uint64_t id) {
  auto it = connections_.find(id);
  if (it == connections_.end()) return;
  Connection& c = *it->second;
  const SensorSuiteState& ss = run_.state().sensors[vessel_];
  // a data reply is ~250 times its 4-byte request: read in small pieces and drop a client that asks
  // faster than it reads, as a native client beyond drop_client_bytes (a well-behaved one waits for each reply)
  while (c.dev->bytesAvailable() > 0 && !c.session.closeAfterReply()) {
    if (static_cast<std::size_t>(c.dev->bytesToWrite()) > drop_client_bytes_) {
      ++report_.clients_dropped_slow;
      QObject::disconnect(c.dev, nullptr, context_, nullptr);
      abortDevice(c.dev);
      c.dev->deleteLater();
      connections_.erase(it);
      return;
    }
    const QByteArray in = c.dev->read(kLaserReadPiece);
    if (in.isEmpty()) break;
    const std::string out = c.session.feed(std::string_view(in.constData(), static_cast<std::size_t>(in.size())),
                                           ss.laser_scans > 0 ? &ss.laser : nullptr);
    if (!out.empty()) c.dev->write(out.data(), static_cast<qint64>(out.size()));
  }
  if (c.session.closeAfterReply()) c.disconnect();
}

void LaserEndpoint::drop(std::uint64_t id) {
  auto it = connections_.find(id);
  if (it == connections_.end()) return;
  QObject::disconnect(it->second->dev, nullptr, context_, nullptr);
  it->second->dev->deleteLater();
  connections_.erase(it);
}

void LaserEndpoint::closeAll() {
  for (auto& [id, c] : connections_) {
    QObject::disconnect(c->dev, nullptr, context_, nullptr);
    delete c->dev;
  }
  connections_.clear();
}

}  // namespace asvsim::service

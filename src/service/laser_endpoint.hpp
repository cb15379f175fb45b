#pragma once
// The thesis's laser protocol (docs/protocol.md section 10): each connection
// is a LaserSession fed the bytes it sends and answered with the latest scan
// of the vessel the endpoint serves (the first with a laser).

#include <cstdint>
#include <functional>
#include <map>
#include <memory>

#include <QIODevice>
#include <QObject>

#include "asvsim/io/protocol/laser_codec.hpp"
#include "asvsim/service/service.hpp"
#include "asvsim/sim/runner.hpp"

namespace asvsim::service {

class LaserEndpoint {
 public:
  /// `vessel` carries the laser; connections beyond `max_clients` are closed
  /// at once, one that asks faster than it reads (more than
  /// `drop_client_bytes` unsent) is dropped. Counters go to `report`.
  LaserEndpoint(const ScenarioRun& run, std::size_t vessel, std::size_t max_clients, std::size_t drop_client_bytes,
                bool quiet, QObject* context, ServiceReport& report)
      : run_(run), vessel_(vessel), max_clients_(max_clients), drop_client_bytes_(drop_client_bytes), quiet_(quiet),
        context_(context), report_(report) {}
  ~LaserEndpoint() { closeAll(); }

  void adopt(QIODevice* dev, std::function<void()> disconnect);
  /// Closes and deletes every connection.
  void closeAll();

 private:
  struct Connection {
    QIODevice* dev = nullptr;
    std::function<void()> disconnect;
    laser_protocol::LaserSession session;
  };
  void onBytes(std::uint64_t id);
  void drop(std::uint64_t id);

  const ScenarioRun& run_;
  std::size_t vessel_;
  std::size_t max_clients_, drop_client_bytes_;
  bool quiet_;
  QObject* context_;
  ServiceReport& report_;
  std::map<std::uint64_t, std::unique_ptr<Connection>> connections_;
  std::uint64_t next_id_ = 1;
};

}  // namespace asvsim::service

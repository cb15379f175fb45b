// The listeners (QLocalServer / QTcpServer) of the native and laser endpoints.

#include "transport.hpp"

#include <sys/stat.h>
#include <unistd.h>

#include <filesystem>

#include <QHostAddress>
#include <QLocalSocket>
#include <QTcpSocket>

namespace asvsim::service {

std::vector<ListenAddress> listenAddresses(const ServiceOptions& opt, const std::string& run_dir, bool has_laser,
                                           const std::string& scenario_name) {
  std::vector<ListenAddress> addrs = opt.listen;
  auto inRunDir = [&run_dir](const char* name) {
    ListenAddress a;
    a.kind = ListenAddress::Kind::kUnix;
    a.path = (std::filesystem::path(run_dir) / name).string();
    if (a.path.size() > 107) throw ServiceError("socket path " + a.path + " is longer than 107 bytes; use --listen");
    return a;
  };
  if (addrs.empty()) addrs.push_back(inRunDir("asvsim.sock"));
  for (ListenAddress& a : addrs) a.protocol = ListenAddress::Protocol::kNative;
  std::vector<ListenAddress> laser = opt.laser_listen;
  if (!laser.empty() && !has_laser)
    throw ServiceError("--laser-listen: no vessel of scenario " + scenario_name + " carries a laser");
  if (laser.empty() && has_laser) laser.push_back(inRunDir("laser.sock"));
  for (ListenAddress& a : laser) a.protocol = ListenAddress::Protocol::kLaser;
  addrs.insert(addrs.end(), laser.begin(), laser.end());
  return addrs;
}

Transport::Endpoints Transport::listen(const std::vector<ListenAddress>& addrs, const Accept& native,
                                         const Accept& laser) {
  Endpoints endpoints;
  for (const ListenAddress& a : addrs) {
    const bool is_laser = a.protocol == ListenAddress::Protocol::kLaser;
    const Accept& accept = is_laser ? laser : native;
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
      QObject::connect(raw, &QLocalServer::newConnection, context_, [raw, endpoint, accept] {
        while (raw->hasPendingConnections()) {
          QLocalSocket* s = raw->nextPendingConnection();
          accept(s, [s] { s->disconnectFromServer(); }, [s] { s->abort(); }, endpoint);
        }
      });
      (is_laser ? endpoints.laser : endpoints.native).push_back(endpoint);
      local_servers_.push_back(std::move(server));
    } else {
      if (!isLoopbackHost(a.host) && !bind_any_)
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
      QObject::connect(raw, &QTcpServer::newConnection, context_, [raw, endpoint, accept] {
        while (raw->hasPendingConnections()) {
          QTcpSocket* s = raw->nextPendingConnection();
          s->setSocketOption(QAbstractSocket::LowDelayOption, 1);
          accept(s, [s] { s->disconnectFromHost(); }, [s] { s->abort(); }, endpoint);
        }
      });
      (is_laser ? endpoints.laser : endpoints.native).push_back(endpoint);
      tcp_servers_.push_back(std::move(server));
    }
  }
  return endpoints;
}

void Transport::close() {
  for (auto& s : local_servers_) s->close();
  for (auto& s : tcp_servers_) s->close();
  for (const std::string& f : socket_files_) ::unlink(f.c_str());
  socket_files_.clear();
}

}  // namespace asvsim::service

#include <charconv>
#include <cmath>

#include "asvsim/service/service.hpp"

namespace asvsim::service {

std::string ListenAddress::text() const {
  if (kind == Kind::kUnix) return "unix:" + path;
  const bool v6 = host.find(':') != std::string::npos;
  return "tcp:" + (v6 ? "[" + host + "]" : host) + ":" + std::to_string(port);
}

ListenAddress parseListenAddress(std::string_view text) {
  const std::string t(text);
  ListenAddress a;
  if (text.starts_with("unix:")) {
    a.kind = ListenAddress::Kind::kUnix;
    a.path = t.substr(5);
    if (a.path.empty()) throw ServiceError("--listen " + t + ": expected unix:PATH, found an empty path");
    // sockaddr_un.sun_path holds 108 bytes with the terminating zero
    if (a.path.size() > 107)
      throw ServiceError("--listen " + t + ": socket path longer than 107 bytes (" + std::to_string(a.path.size()) + ")");
    return a;
  }
  if (text.starts_with("tcp:")) {
    a.kind = ListenAddress::Kind::kTcp;
    std::string rest = t.substr(4);
    const auto colon = rest.rfind(':');
    if (colon == std::string::npos) throw ServiceError("--listen " + t + ": expected tcp:HOST:PORT, found no port");
    std::string host = rest.substr(0, colon);
    const std::string port = rest.substr(colon + 1);
    if (host.size() >= 2 && host.front() == '[' && host.back() == ']') host = host.substr(1, host.size() - 2);
    if (host.empty()) throw ServiceError("--listen " + t + ": expected tcp:HOST:PORT, found an empty host");
    unsigned value = 0;
    const auto [end, ec] = std::from_chars(port.data(), port.data() + port.size(), value);
    if (port.empty() || ec != std::errc() || end != port.data() + port.size() || value > 65535)
      throw ServiceError("--listen " + t + ": expected a port number 0..65535, found \"" + port + "\"");
    a.host = host;
    a.port = static_cast<std::uint16_t>(value);
    return a;
  }
  throw ServiceError("--listen " + t + ": expected unix:PATH or tcp:HOST:PORT");
}

bool isLoopbackHost(const std::string& host) {
  if (host == "localhost" || host == "::1") return true;
  // 127.0.0.0/8 in dotted quad form
  if (!host.starts_with("127.")) return false;
  int parts = 0;
  std::size_t i = 0;
  while (i <= host.size()) {
    const std::size_t dot = std::min(host.find('.', i), host.size());
    unsigned v = 0;
    const auto [end, ec] = std::from_chars(host.data() + i, host.data() + dot, v);
    if (dot == i || ec != std::errc() || end != host.data() + dot || v > 255) return false;
    ++parts;
    i = dot + 1;
  }
  return parts == 4;
}

void RunningStats::add(double x) {
  if (n_ == 0) min_ = max_ = x;
  ++n_;
  const double d = x - mean_;
  mean_ += d / static_cast<double>(n_);
  m2_ += d * (x - mean_);
  min_ = std::min(min_, x);
  max_ = std::max(max_, x);
}

double RunningStats::sd() const { return n_ > 0 ? std::sqrt(m2_ / static_cast<double>(n_)) : 0.0; }

const char* clockName(ClockMode c) {
  switch (c) {
    case ClockMode::kRealtime: return "realtime";
    case ClockMode::kFast: return "fast";
    case ClockMode::kLockstep: return "lockstep";
  }
  return "?";
}

}  // namespace asvsim::service

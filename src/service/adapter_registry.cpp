// The adapter registry and the spec readers the adapters' factories use.

#include <charconv>
#include <cmath>
#include <cstdlib>
#include <stdexcept>

#include "asvsim/service/adapter.hpp"
#include "asvsim/service/service.hpp"

namespace asvsim::service {

namespace {
std::string flag(const AdapterSpec& s, const std::string& name) { return "--" + s.kind + "-" + name; }
}  // namespace

double AdapterSpec::number(const std::string& name, double fallback) const {
  const auto it = options.find(name);
  if (it == options.end()) return fallback;
  const std::string& t = it->second;
  char* end = nullptr;
  const double v = std::strtod(t.c_str(), &end);
  if (t.empty() || *end != '\0' || !std::isfinite(v))
    throw ServiceError(flag(*this, name) + ": expected a number, found \"" + t + "\"");
  return v;
}

std::size_t AdapterSpec::index(const std::string& name, std::size_t fallback) const {
  const auto it = options.find(name);
  if (it == options.end()) return fallback;
  const std::string& t = it->second;
  std::size_t v = 0;
  const auto [ptr, ec] = std::from_chars(t.data(), t.data() + t.size(), v);
  if (t.empty() || ec != std::errc() || ptr != t.data() + t.size())
    throw ServiceError(flag(*this, name) + ": expected a vessel index, found \"" + t + "\"");
  return v;
}

std::string AdapterSpec::text(const std::string& name, const std::string& fallback) const {
  const auto it = options.find(name);
  return it == options.end() ? fallback : it->second;
}

std::vector<std::string> AdapterSpec::list(const std::string& name) const {
  std::vector<std::string> out;
  const auto it = options.find(name);
  if (it == options.end() || it->second.empty()) return out;
  std::size_t start = 0;
  const std::string& t = it->second;
  for (;;) {
    const std::size_t comma = t.find(',', start);
    out.push_back(t.substr(start, comma == std::string::npos ? std::string::npos : comma - start));
    if (comma == std::string::npos) break;
    start = comma + 1;
  }
  return out;
}

AdapterRegistry& AdapterRegistry::instance() {
  static AdapterRegistry registry;  // built on first use, so registrations in any order of static init work
  return registry;
}

void AdapterRegistry::add(const std::string& kind, const std::string& summary, AdapterFactory factory) {
  if (kind.empty() || !factory) throw std::logic_error("an adapter registers with a name and a factory");
  if (!kinds_.emplace(kind, Kind{summary, std::move(factory)}).second)
    throw std::logic_error("adapter \"" + kind + "\" registered twice");
}

std::vector<std::string> AdapterRegistry::kinds() const {
  std::vector<std::string> names;
  for (const auto& [name, k] : kinds_) names.push_back(name);
  return names;
}

std::string AdapterRegistry::summary(const std::string& kind) const {
  const auto it = kinds_.find(kind);
  return it == kinds_.end() ? std::string() : it->second.summary;
}

std::shared_ptr<Adapter> AdapterRegistry::create(const AdapterSpec& spec) const {
  const auto it = kinds_.find(spec.kind);
  if (it == kinds_.end()) {
    std::string names;
    for (const auto& [name, k] : kinds_) names += (names.empty() ? "" : ", ") + name;
    throw ServiceError("no adapter \"" + spec.kind + "\"; registered: " + (names.empty() ? "none" : names));
  }
  return it->second.factory(spec);
}

std::string specNumber(double v) {
  char buf[32];
  const auto [ptr, ec] = std::to_chars(buf, buf + sizeof buf, v);
  return ec == std::errc() ? std::string(buf, ptr) : std::to_string(v);
}

}  // namespace asvsim::service

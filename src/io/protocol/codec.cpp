#include "asvsim/io/protocol/codec.hpp"

#include <cmath>
#include <limits>

#include <nlohmann/json.hpp>

namespace asvsim::protocol {
namespace {

using nlohmann::json;

// what a JSON value is, for "expected X, found Y" messages
const char* kindOf(const json& v) {
  switch (v.type()) {
    case json::value_t::null: return "null";
    case json::value_t::boolean: return "a boolean";
    case json::value_t::number_integer:
    case json::value_t::number_unsigned: return "an integer";
    case json::value_t::number_float: return "a number";
    case json::value_t::string: return "a string";
    case json::value_t::array: return "an array";
    case json::value_t::object: return "an object";
    default: return "something else";
  }
}

struct Bad {
  DecodeError err;
};

// field readers: throw Bad naming the field
class Fields {
 public:
  Fields(const json& obj, std::string type) : obj_(obj), type_(std::move(type)) {}

  [[noreturn]] void fail(const std::string& field, const std::string& message) const {
    throw Bad{DecodeError{field, message, type_}};
  }

  const json* find(const char* key) const {
    auto it = obj_.find(key);
    return it == obj_.end() ? nullptr : &*it;
  }

  std::optional<double> number(const char* key) const {
    const json* v = find(key);
    if (!v) return std::nullopt;
    if (!v->is_number()) fail(key, std::string("expected a number, found ") + kindOf(*v));
    const double d = v->get<double>();
    if (!std::isfinite(d)) fail(key, "expected a finite number");
    return d;
  }
  double requiredNumber(const char* key) const {
    auto d = number(key);
    if (!d) fail(key, "required field missing: expected a number");
    return *d;
  }
  std::optional<std::int64_t> integer(const char* key, std::int64_t lo, std::int64_t hi) const {
    const json* v = find(key);
    if (!v) return std::nullopt;
    if (!v->is_number_integer())
      fail(key, std::string("expected an integer, found ") + kindOf(*v));
    const std::int64_t i = v->is_number_unsigned()
                               ? static_cast<std::int64_t>(std::min<std::uint64_t>(v->get<std::uint64_t>(),
                                                                                   static_cast<std::uint64_t>(hi) + 1))
                               : v->get<std::int64_t>();
    if (i < lo || i > hi)
      fail(key, "expected an integer in [" + std::to_string(lo) + ", " + std::to_string(hi) + "], found " +
                    v->dump());
    return i;
  }
  std::optional<std::string> string(const char* key) const {
    const json* v = find(key);
    if (!v) return std::nullopt;
    if (!v->is_string()) fail(key, std::string("expected a string, found ") + kindOf(*v));
    return v->get<std::string>();
  }
  std::optional<bool> boolean(const char* key) const {
    const json* v = find(key);
    if (!v) return std::nullopt;
    if (!v->is_boolean()) fail(key, std::string("expected a boolean, found ") + kindOf(*v));
    return v->get<bool>();
  }
  std::vector<std::string> stringArray(const char* key) const {
    const json* v = find(key);
    if (!v) fail(key, "required field missing: expected an array of strings");
    if (!v->is_array()) fail(key, std::string("expected an array of strings, found ") + kindOf(*v));
    std::vector<std::string> out;
    for (std::size_t i = 0; i < v->size(); ++i) {
      const json& e = (*v)[i];
      if (!e.is_string())
        fail(std::string(key) + "[" + std::to_string(i) + "]", std::string("expected a string, found ") + kindOf(e));
      out.push_back(e.get<std::string>());
    }
    return out;
  }

  // toward_deg or from_deg (not both), as in scenario files
  std::optional<double> toward() const {
    if (find("toward_deg") && find("from_deg")) fail("from_deg", "expected either toward_deg or from_deg, found both");
    if (const auto from = number("from_deg")) return *from + 180.0;
    return number("toward_deg");
  }

  bool manualMode() const {
    const auto mode = string("mode");
    if (!mode) fail("mode", "required field missing: expected \"auto\" or \"manual\"");
    if (*mode == "manual") return true;
    if (*mode == "auto") return false;
    fail("mode", "expected \"auto\" or \"manual\", found \"" + *mode + "\"");
  }

 private:
  const json& obj_;
  std::string type_;
};

ClientMessage decodeObject(const json& obj, const std::string& type) {
  const Fields f(obj, type);
  if (type == "hello") {
    Hello h;
    const auto v = f.integer("version", 0, 1'000'000);
    if (!v) f.fail("version", "required field missing: expected an integer");
    h.version = static_cast<int>(*v);
    h.client = f.string("client").value_or("");
    const auto role = f.string("role").value_or("observer");
    if (role == "controller") h.role = Role::kController;
    else if (role == "observer") h.role = Role::kObserver;
    else f.fail("role", "expected \"controller\" or \"observer\", found \"" + role + "\"");
    return h;
  }
  if (type == "actuators") {
    Actuators a;
    a.vessel = static_cast<std::size_t>(f.integer("vessel", 0, 1'000'000).value_or(0));
    a.rudder_deg = f.requiredNumber("rudder_deg");
    a.nl_rpm = f.requiredNumber("nl_rpm");
    a.nr_rpm = f.requiredNumber("nr_rpm");
    a.source = f.string("source").value_or("");
    a.priority = static_cast<int>(f.integer("priority", -1'000'000, 1'000'000).value_or(0));
    a.step = f.boolean("step").value_or(true);
    return a;
  }
  if (type == "subscribe") return Subscribe{f.stringArray("topics")};
  if (type == "unsubscribe") return Unsubscribe{f.stringArray("topics")};
  if (type == "set_current" || type == "set_wind") {
    FieldEdit e;
    e.manual = f.manualMode();
    e.speed_kn = f.number("speed_kn");
    e.toward_deg = f.toward();
    if (type == "set_current") return SetCurrent{e};
    return SetWind{e};
  }
  if (type == "set_waves") {
    WaveEdit e;
    const auto mode = f.string("mode");
    if (!mode) f.fail("mode", "required field missing: expected \"off\", \"from_wind\" or \"manual\"");
    if (*mode == "off") e.mode = WaveParams::Mode::kOff;
    else if (*mode == "from_wind") e.mode = WaveParams::Mode::kFromWind;
    else if (*mode == "manual") e.mode = WaveParams::Mode::kManual;
    else f.fail("mode", "expected \"off\", \"from_wind\" or \"manual\", found \"" + *mode + "\"");
    e.amplitude_m = f.number("amplitude_m");
    e.period_s = f.number("period_s");
    e.length_m = f.number("length_m");
    e.toward_deg = f.toward();
    return SetWaves{e};
  }
  if (type == "step") return Step{static_cast<std::uint32_t>(f.integer("count", 1, 1'000'000).value_or(1))};
  if (type == "ping") {
    Ping p;
    if (const json* id = f.find("id")) p.id = id->is_string() ? id->get<std::string>() : id->dump();
    return p;
  }
  f.fail("type", "unknown message type \"" + type +
                     "\"; expected hello, actuators, subscribe, unsubscribe, set_current, set_wind, set_waves, step "
                     "or ping");
}

std::string line(const json& j) {
  std::string s = j.dump(-1, ' ', false, json::error_handler_t::replace);
  s.push_back('\n');
  return s;
}

}  // namespace

const char* typeName(const ClientMessage& m) {
  static const char* const names[] = {"hello",    "actuators", "subscribe", "unsubscribe", "set_current",
                                      "set_wind", "set_waves", "step",      "ping"};
  return names[m.index()];
}

std::variant<ClientMessage, DecodeError> decodeClientMessage(std::string_view text) {
  if (text.size() > kMaxLineBytes)
    return DecodeError{"", "line too long: " + std::to_string(text.size()) + " bytes, the limit is " +
                               std::to_string(kMaxLineBytes), ""};
  const json j = json::parse(text.begin(), text.end(), nullptr, false);
  if (j.is_discarded()) return DecodeError{"", "not valid JSON", ""};
  if (!j.is_object()) return DecodeError{"", std::string("expected a JSON object, found ") + kindOf(j), ""};
  auto it = j.find("type");
  if (it == j.end()) return DecodeError{"type", "required field missing: expected a string", ""};
  if (!it->is_string()) return DecodeError{"type", std::string("expected a string, found ") + kindOf(*it), ""};
  const std::string type = it->get<std::string>();
  try {
    return decodeObject(j, type);
  } catch (const Bad& b) {
    return b.err;
  }
}

std::string encodeClientMessage(const ClientMessage& m) {
  json j;
  j["type"] = typeName(m);
  std::visit(
      [&j](const auto& msg) {
        using T = std::decay_t<decltype(msg)>;
        if constexpr (std::is_same_v<T, Hello>) {
          j["version"] = msg.version;
          j["client"] = msg.client;
          j["role"] = msg.role == Role::kController ? "controller" : "observer";
        } else if constexpr (std::is_same_v<T, Actuators>) {
          j["vessel"] = msg.vessel;
          j["rudder_deg"] = msg.rudder_deg;
          j["nl_rpm"] = msg.nl_rpm;
          j["nr_rpm"] = msg.nr_rpm;
          if (!msg.source.empty()) j["source"] = msg.source;
          j["priority"] = msg.priority;
          if (!msg.step) j["step"] = false;
        } else if constexpr (std::is_same_v<T, Subscribe> || std::is_same_v<T, Unsubscribe>) {
          j["topics"] = msg.topics;
        } else if constexpr (std::is_same_v<T, SetCurrent> || std::is_same_v<T, SetWind>) {
          j["mode"] = msg.edit.manual ? "manual" : "auto";
          if (msg.edit.speed_kn) j["speed_kn"] = *msg.edit.speed_kn;
          if (msg.edit.toward_deg) j["toward_deg"] = *msg.edit.toward_deg;
        } else if constexpr (std::is_same_v<T, SetWaves>) {
          j["mode"] = msg.edit.mode == WaveParams::Mode::kOff        ? "off"
                      : msg.edit.mode == WaveParams::Mode::kFromWind ? "from_wind"
                                                                     : "manual";
          if (msg.edit.amplitude_m) j["amplitude_m"] = *msg.edit.amplitude_m;
          if (msg.edit.period_s) j["period_s"] = *msg.edit.period_s;
          if (msg.edit.length_m) j["length_m"] = *msg.edit.length_m;
          if (msg.edit.toward_deg) j["toward_deg"] = *msg.edit.toward_deg;
        } else if constexpr (std::is_same_v<T, Step>) {
          j["count"] = msg.count;
        } else if constexpr (std::is_same_v<T, Ping>) {
          j["id"] = msg.id;
        }
      },
      m);
  return line(j);
}

std::string encodeWelcome(const Welcome& w) {
  json j;
  j["type"] = "welcome";
  j["version"] = w.version;
  j["server"] = w.server;
  j["client_id"] = w.client_id;
  j["control_period_s"] = w.control_period_s;
  j["physics_step_s"] = w.physics_step_s;
  j["clock"] = w.clock;
  j["speed"] = w.speed;
  j["t_s"] = w.t_s;
  j["duration_s"] = w.duration_s;
  j["max_line_bytes"] = kMaxLineBytes;
  json vessels = json::array();
  for (const VesselInfo& v : w.vessels) vessels.push_back({{"index", v.index}, {"name", v.name}, {"model", v.model}});
  j["vessels"] = vessels;
  j["topics"] = w.topics;
  j["planned_topics"] = w.planned_topics;
  return line(j);
}

std::string encodeState(std::size_t vessel, const std::string& name, const Sample& s) {
  json j;
  j["type"] = "state";
  j["vessel"] = vessel;
  j["name"] = name;
  const auto& cols = sampleColumns();
  const std::vector<double> vals = sampleValues(s);
  for (std::size_t i = 0; i < cols.size(); ++i) j[cols[i]] = vals[i];
  return line(j);
}

std::string encodeEnvironment(const EnvironmentReport& e) {
  json j;
  j["type"] = "environment";
  j["vessel"] = e.vessel;
  j["t_s"] = e.t_s;
  j["current"] = {{"mode", e.current_manual ? "manual" : "auto"},
                  {"speed_kn", e.current_speed_kn},
                  {"toward_deg", e.current_toward_deg}};
  j["wind"] = {{"mode", e.wind_manual ? "manual" : "auto"}, {"speed_kn", e.wind_speed_kn}, {"from_deg", e.wind_from_deg}};
  j["waves"] = {{"mode", e.waves_mode},
                {"amplitude_m", e.wave_amplitude_m},
                {"period_s", e.wave_period_s},
                {"length_m", e.wave_length_m},
                {"toward_deg", e.wave_toward_deg}};
  return line(j);
}

std::string encodeEvent(const Event& e) {
  json j;
  j["type"] = "events";
  j["kind"] = e.kind;
  j["t_s"] = e.t_s;
  if (e.vessel) j["vessel"] = *e.vessel;
  if (!e.client.empty()) j["client"] = e.client;
  if (!e.source.empty()) j["source"] = e.source;
  if (!e.detail.empty()) j["detail"] = e.detail;
  return line(j);
}

std::string encodeError(std::string_view field, std::string_view message, std::string_view in_reply_to, bool fatal) {
  json j;
  j["type"] = "error";
  j["field"] = std::string(field);
  j["message"] = std::string(message);
  if (!in_reply_to.empty()) j["in_reply_to"] = std::string(in_reply_to);
  j["fatal"] = fatal;
  return line(j);
}

std::string encodePong(std::string_view id, double t_s) {
  return line(json{{"type", "pong"}, {"id", std::string(id)}, {"t_s", t_s}});
}

std::string encodeAck(std::string_view in_reply_to, double t_s) {
  return line(json{{"type", "ack"}, {"in_reply_to", std::string(in_reply_to)}, {"t_s", t_s}});
}

}  // namespace asvsim::protocol

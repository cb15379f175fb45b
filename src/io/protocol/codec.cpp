#include "asvsim/io/protocol/codec.hpp"

#include <charconv>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <initializer_list>
#include <limits>
#include <stdexcept>
#include <type_traits>
#include <utility>

#include "asvsim/core/format.hpp"
#include "asvsim/core/units.hpp"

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
std::string num(double v) { return formatNumber(v); }

class Fields {
 public:
  Fields(const json& obj, std::string type, std::string prefix = {})
      : obj_(obj), type_(std::move(type)), prefix_(std::move(prefix)) {}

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

  // a number in a range; open ends as in the scenario's Range::openClosed
  std::optional<double> ranged(const char* key, double lo, double hi, bool lo_open = false) const {
    const auto d = number(key);
    if (!d) return d;
    if ((lo_open ? !(*d > lo) : !(*d >= lo)) || !(*d <= hi))
      fail(key, std::string("expected a number in ") + (lo_open ? "(" : "[") + num(lo) + ", " + num(hi) + "], found " +
                    num(*d));
    return d;
  }
  std::uint64_t requiredId(const char* key) const {
    const json* v = find(key);
    if (!v) fail(key, "required field missing: expected an integer id (from the add reply)");
    if (!v->is_number_unsigned() && !(v->is_number_integer() && v->get<std::int64_t>() >= 0))
      fail(key, std::string("expected a non-negative integer id, found ") + kindOf(*v));
    return v->get<std::uint64_t>();
  }
  // {x_m, y_m} or {lat_deg, lon_deg} in this object (not both); nothing: nullopt
  std::optional<Waypoint> position(const std::string& prefix, bool required) const {
    const bool geo = find("lat_deg") || find("lon_deg");
    const bool ned = find("x_m") || find("y_m");
    if (geo && ned) fail(prefix + (find("lat_deg") ? "lat_deg" : "lon_deg"), "expected either x_m/y_m or lat_deg/lon_deg, found both");
    auto need = [&](const char* k, double lo, double hi, const char* with) {
      const auto d = Fields(obj_, type_, prefix).rangedP(k, lo, hi);
      if (!d) fail(prefix + k, std::string("required field missing: expected a number (with ") + with + ")");
      return *d;
    };
    if (geo) return Waypoint{LatLon{need("lat_deg", -90.0, 90.0, "lon_deg"), need("lon_deg", -180.0, 180.0, "lat_deg")}};
    if (ned) return Waypoint{PointNed{need("x_m", -kMaxPositionM, kMaxPositionM, "y_m"), need("y_m", -kMaxPositionM, kMaxPositionM, "x_m")}};
    if (required) fail(prefix.empty() ? "x_m" : prefix.substr(0, prefix.size() - 1), "required: expected {x_m, y_m} or {lat_deg, lon_deg}");
    return std::nullopt;
  }
  std::optional<double> rangedP(const char* key, double lo, double hi) const {
    const json* v = find(key);
    if (!v) return std::nullopt;
    if (!v->is_number()) fail(prefix_ + key, std::string("expected a number, found ") + kindOf(*v));
    const double d = v->get<double>();
    if (!std::isfinite(d) || d < lo || d > hi)
      fail(prefix_ + key, "expected a number in [" + num(lo) + ", " + num(hi) + "], found " + v->dump());
    return d;
  }
  const json& object() const { return obj_; }
  const std::string& type() const { return type_; }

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
  std::string prefix_;  ///< "wp2." for a nested waypoint
};

// a nested waypoint object: {x_m, y_m} or {lat_deg, lon_deg}
Waypoint waypointField(const Fields& f, const char* key) {
  const json* v = f.find(key);
  if (!v) f.fail(key, "required field missing: expected {x_m, y_m} or {lat_deg, lon_deg}");
  if (!v->is_object()) f.fail(key, std::string("expected an object {x_m, y_m} or {lat_deg, lon_deg}, found ") + kindOf(*v));
  const Fields w(*v, f.type(), std::string(key) + ".");
  return *w.position(std::string(key) + ".", true);
}

MoveToMsg decodeMoveTo(const Fields& f) {
  MoveToMsg m;
  m.vessel = static_cast<std::size_t>(f.integer("vessel", 0, 1'000'000).value_or(0));
  const std::string mode = f.string("mode").value_or("waypoint");
  if (mode == "waypoint") m.mode = MoveToMode::kWaypoint;
  else if (mode == "follow_line") m.mode = MoveToMode::kFollowLine;
  else f.fail("mode", "expected \"waypoint\" or \"follow_line\", found \"" + mode + "\"");
  const std::string flag = f.string("flag").value_or("add_wp");
  if (flag == "add_wp") m.flag = MoveToFlag::kAddWp;
  else if (flag == "new_wp") m.flag = MoveToFlag::kNewWp;
  else f.fail("flag", "expected \"add_wp\" or \"new_wp\", found \"" + flag + "\"");
  m.wp2 = waypointField(f, "wp2");
  if (m.mode == MoveToMode::kFollowLine) m.wp1 = waypointField(f, "wp1");
  else if (f.find("wp1")) f.fail("wp1", "expected no wp1 in mode waypoint (the leg starts where the vessel is), found one");
  MoveToParamFields& p = m.params;
  p.cruise_speed_mps = f.ranged("cruise_speed_mps", 0.0, kMoveToMaxSpeedMps, true);
  p.min_speed_mps = f.ranged("min_speed_mps", 0.0, kMoveToMaxSpeedMps);
  if (const auto ref = f.string("speed_reference")) {
    if (*ref == "water") p.speed_reference = SpeedReference::kWater;
    else if (*ref == "ground") p.speed_reference = SpeedReference::kGround;
    else f.fail("speed_reference", "expected \"water\" or \"ground\", found \"" + *ref + "\"");
  }
  p.max_yaw_rate_dps = f.ranged("max_yaw_rate_dps", 0.0, kMoveToMaxYawRateDps);
  p.tolerance_m = f.ranged("tolerance_m", 0.0, kMoveToMaxToleranceM, true);
  p.arrival_heading_deg = f.number("arrival_heading_deg");
  p.arrival_heading_tolerance_deg = f.ranged("arrival_heading_tolerance_deg", 0.0, kMoveToMaxHeadingToleranceDeg);
  return m;
}

// position of an add_*: x_m/y_m or lat_deg/lon_deg
void readAddPosition(const Fields& f, double& x_m, double& y_m, std::optional<LatLon>& at) {
  const Waypoint w = *f.position("", true);
  if (const auto* p = std::get_if<PointNed>(&w)) {
    x_m = p->x_m;
    y_m = p->y_m;
  } else {
    at = std::get<LatLon>(w);
  }
}

// a move_boat or move_shallow: the item's id; x_m and/or y_m (the other is kept), or lat_deg and lon_deg;
// and its angle (heading_deg, axis_deg), unset to keep it
template <class T>
T decodeMove(const Fields& f, std::optional<double> T::*angle_deg, const char* angle_key) {
  T m;
  m.id = f.requiredId("id");
  if (f.find("lat_deg") || f.find("lon_deg")) {
    m.at = std::get<LatLon>(*f.position("", true));
  } else {
    m.x_m = f.ranged("x_m", -kMaxPositionM, kMaxPositionM);
    m.y_m = f.ranged("y_m", -kMaxPositionM, kMaxPositionM);
  }
  m.*angle_deg = f.number(angle_key);
  return m;
}

std::optional<MissionReport> missionFromJson(const json& j);

ClientMessage decodeObject(const json& obj, const std::string& type) {
  const Fields f(obj, type);
  if (type == "mission") {
    auto r = missionFromJson(obj);
    if (!r)
      f.fail("", "expected a mission report as the mission topic's (vessel, t_s, source, legs with index, wp2 {x_m, "
                 "y_m}, tolerance_m; docs/protocol.md section 5)");
    if (r->source.size() > kMaxNameBytes) f.fail("source", "expected at most " + std::to_string(kMaxNameBytes) + " bytes");
    if (r->client.size() > kMaxNameBytes) f.fail("client", "expected at most " + std::to_string(kMaxNameBytes) + " bytes");
    if (r->legs.size() > kMissionMaxReached + kMissionMaxAhead)
      f.fail("legs", "expected at most " + std::to_string(kMissionMaxReached + kMissionMaxAhead) + " legs, found " +
                         std::to_string(r->legs.size()));
    return MissionMsg{std::move(*r)};
  }
  if (type == "hello") {
    Hello h;
    const auto v = f.integer("version", 0, 1'000'000);
    if (!v) f.fail("version", "required field missing: expected an integer");
    h.version = static_cast<int>(*v);
    h.client = f.string("client").value_or("");
    if (h.client.size() > kMaxNameBytes)
      f.fail("client", "expected a name of at most " + std::to_string(kMaxNameBytes) + " bytes, found " +
                           std::to_string(h.client.size()));
    const auto role = f.string("role").value_or("observer");
    if (role == "controller") h.role = Role::kController;
    else if (role == "observer") h.role = Role::kObserver;
    else f.fail("role", "expected \"controller\" or \"observer\", found \"" + role + "\"");
    return h;
  }
  if (type == "actuators") {
    Actuators a;
    a.vessel = static_cast<std::size_t>(f.integer("vessel", 0, 1'000'000).value_or(0));
    if (f.find("rudder_rad") && f.find("rudder_deg")) f.fail("rudder_rad", "expected either rudder_deg or rudder_rad, found both");
    a.rudder_rad = f.number("rudder_rad");
    if (a.rudder_rad) a.rudder_deg = *a.rudder_rad * 57.29577951308232;
    else a.rudder_deg = f.requiredNumber("rudder_deg");
    a.nl_rpm = f.requiredNumber("nl_rpm");
    a.nr_rpm = f.requiredNumber("nr_rpm");
    a.source = f.string("source").value_or("");
    if (a.source.size() > kMaxNameBytes)
      f.fail("source", "expected a name of at most " + std::to_string(kMaxNameBytes) + " bytes, found " +
                           std::to_string(a.source.size()));
    a.priority = static_cast<int>(f.integer("priority", -1'000'000, 1'000'000).value_or(0));
    a.step = f.boolean("step").value_or(true);
    return a;
  }
  if (type == "subscribe") {
    Subscribe m;
    m.topics = f.stringArray("topics");
    m.max_hz = f.ranged("max_hz", 0.0, kMaxSubscribeHz, true);
    if (const auto c = f.string("rate_clock")) {
      if (*c == "wall") m.rate_clock = RateClock::kWall;
      else if (*c == "sim") m.rate_clock = RateClock::kSim;
      else f.fail("rate_clock", "expected \"wall\" or \"sim\", found \"" + *c + "\"");
    }
    return m;
  }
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
  if (type == "move_to") return decodeMoveTo(f);
  if (type == "add_boat") {
    AddBoat a;
    BoatDef& d = a.def;
    readAddPosition(f, d.x_m, d.y_m, a.at);
    d.heading_rad = f.number("heading_deg").value_or(0.0);  // degrees here; converted below
    d.speed_mps = f.number("speed_mps").value_or(0.0);
    d.length_m = f.number("length_m").value_or(d.length_m);
    d.width_m = f.number("width_m").value_or(d.width_m);
    d.height_m = f.number("height_m").value_or(d.height_m);
    d.draft_m = f.number("draft_m").value_or(d.draft_m);
    d.heading_rad = degToRad(wrap360(d.heading_rad));
    return a;
  }
  if (type == "move_boat") return decodeMove(f, &MoveBoat::heading_deg, "heading_deg");
  if (type == "remove_boat") return RemoveBoat{f.requiredId("id")};
  if (type == "set_boat_speed") {
    SetBoatSpeed m;
    m.id = f.requiredId("id");
    const auto speed = f.ranged("speed_mps", 0.0, kMaxBoatSpeedMps);
    if (!speed) f.fail("speed_mps", "required field missing: expected a number");
    m.speed_mps = *speed;
    return m;
  }
  if (type == "add_shallow") {
    AddShallow a;
    ShallowDef& d = a.def;
    readAddPosition(f, d.x_m, d.y_m, a.at);
    d.axis_rad = degToRad(wrap360(f.number("axis_deg").value_or(0.0)));
    d.length_m = f.number("length_m").value_or(d.length_m);
    d.width_m = f.number("width_m").value_or(d.width_m);
    d.depth_m = f.number("depth_m").value_or(d.depth_m);
    return a;
  }
  if (type == "move_shallow") return decodeMove(f, &MoveShallow::axis_deg, "axis_deg");
  if (type == "remove_shallow") return RemoveShallow{f.requiredId("id")};
  if (type == "inject_fault") {
    const json* v = f.find("fault");
    if (!v) f.fail("fault", "required field missing: expected an object with the keys of a scenario fault");
    if (!v->is_object()) f.fail("fault", std::string("expected an object with the keys of a scenario fault, found ") + kindOf(*v));
    if (v->size() > kMaxFaultFields)
      f.fail("fault", "expected at most " + std::to_string(kMaxFaultFields) + " keys, found " + std::to_string(v->size()));
    InjectFault m;
    for (auto it = v->begin(); it != v->end(); ++it) {
      const json& val = it.value();
      FaultField field{it.key(), "", val.is_string()};
      if (val.is_string()) field.value = val.get<std::string>();
      else if (val.is_number() || val.is_boolean()) field.value = val.dump();
      else f.fail("fault." + it.key(), std::string("expected a string, a number or a boolean, found ") + kindOf(val));
      m.fault.push_back(std::move(field));
    }
    return m;
  }
  f.fail("type", "unknown message type \"" + type +
                     "\"; expected hello, actuators, subscribe, unsubscribe, set_current, set_wind, set_waves, step, "
                     "ping, move_to, add_boat, move_boat, remove_boat, set_boat_speed, add_shallow, move_shallow, "
                     "remove_shallow, inject_fault or mission");
}

json waypointJson(const Waypoint& w) {
  if (const auto* p = std::get_if<PointNed>(&w)) return {{"x_m", p->x_m}, {"y_m", p->y_m}};
  const LatLon& ll = std::get<LatLon>(w);
  return {{"lat_deg", ll.lat_deg}, {"lon_deg", ll.lon_deg}};
}

void putPosition(json& j, double x_m, double y_m, const std::optional<LatLon>& at) {
  if (at) {
    j["lat_deg"] = at->lat_deg;
    j["lon_deg"] = at->lon_deg;
  } else {
    j["x_m"] = x_m;
    j["y_m"] = y_m;
  }
}

void encodeMoveToFields(json& j, const MoveToMsg& m) {
  j["vessel"] = m.vessel;
  j["mode"] = m.mode == MoveToMode::kWaypoint ? "waypoint" : "follow_line";
  j["flag"] = m.flag == MoveToFlag::kAddWp ? "add_wp" : "new_wp";
  if (m.wp1) j["wp1"] = waypointJson(*m.wp1);
  j["wp2"] = waypointJson(m.wp2);
  const MoveToParamFields& p = m.params;
  if (p.cruise_speed_mps) j["cruise_speed_mps"] = *p.cruise_speed_mps;
  if (p.min_speed_mps) j["min_speed_mps"] = *p.min_speed_mps;
  if (p.speed_reference) j["speed_reference"] = *p.speed_reference == SpeedReference::kWater ? "water" : "ground";
  if (p.max_yaw_rate_dps) j["max_yaw_rate_dps"] = *p.max_yaw_rate_dps;
  if (p.tolerance_m) j["tolerance_m"] = *p.tolerance_m;
  if (p.arrival_heading_deg) j["arrival_heading_deg"] = *p.arrival_heading_deg;
  if (p.arrival_heading_tolerance_deg) j["arrival_heading_tolerance_deg"] = *p.arrival_heading_tolerance_deg;
}

std::string line(const json& j) {
  std::string s = j.dump(-1, ' ', false, json::error_handler_t::replace);
  s.push_back('\n');
  return s;
}

}  // namespace

const char* typeName(const ClientMessage& m) {
  static const char* const names[] = {"hello",       "actuators",  "subscribe",      "unsubscribe", "set_current",
                                      "set_wind",    "set_waves",  "step",           "ping",        "move_to",
                                      "add_boat",    "move_boat",  "remove_boat",    "set_boat_speed", "add_shallow",
                                      "move_shallow", "remove_shallow", "inject_fault", "mission"};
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
        if constexpr (std::is_same_v<T, MissionMsg>) {
          j = json::parse(encodeMission(msg.report));
        } else if constexpr (std::is_same_v<T, Hello>) {
          j["version"] = msg.version;
          j["client"] = msg.client;
          j["role"] = msg.role == Role::kController ? "controller" : "observer";
        } else if constexpr (std::is_same_v<T, Actuators>) {
          j["vessel"] = msg.vessel;
          if (msg.rudder_rad) j["rudder_rad"] = *msg.rudder_rad;
          else j["rudder_deg"] = msg.rudder_deg;
          j["nl_rpm"] = msg.nl_rpm;
          j["nr_rpm"] = msg.nr_rpm;
          if (!msg.source.empty()) j["source"] = msg.source;
          j["priority"] = msg.priority;
          if (!msg.step) j["step"] = false;
        } else if constexpr (std::is_same_v<T, Subscribe>) {
          j["topics"] = msg.topics;
          if (msg.max_hz) {
            j["max_hz"] = *msg.max_hz;
            j["rate_clock"] = msg.rate_clock == RateClock::kSim ? "sim" : "wall";
          }
        } else if constexpr (std::is_same_v<T, Unsubscribe>) {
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
        } else if constexpr (std::is_same_v<T, MoveToMsg>) {
          encodeMoveToFields(j, msg);
        } else if constexpr (std::is_same_v<T, AddBoat>) {
          putPosition(j, msg.def.x_m, msg.def.y_m, msg.at);
          j["heading_deg"] = radToDeg(msg.def.heading_rad);
          j["speed_mps"] = msg.def.speed_mps;
          j["length_m"] = msg.def.length_m;
          j["width_m"] = msg.def.width_m;
          j["height_m"] = msg.def.height_m;
          j["draft_m"] = msg.def.draft_m;
        } else if constexpr (std::is_same_v<T, MoveBoat> || std::is_same_v<T, MoveShallow>) {
          j["id"] = msg.id;
          if (msg.at) {
            j["lat_deg"] = msg.at->lat_deg;
            j["lon_deg"] = msg.at->lon_deg;
          }
          if (msg.x_m) j["x_m"] = *msg.x_m;
          if (msg.y_m) j["y_m"] = *msg.y_m;
          if constexpr (std::is_same_v<T, MoveBoat>) {
            if (msg.heading_deg) j["heading_deg"] = *msg.heading_deg;
          } else {
            if (msg.axis_deg) j["axis_deg"] = *msg.axis_deg;
          }
        } else if constexpr (std::is_same_v<T, RemoveBoat> || std::is_same_v<T, RemoveShallow>) {
          j["id"] = msg.id;
        } else if constexpr (std::is_same_v<T, SetBoatSpeed>) {
          j["id"] = msg.id;
          j["speed_mps"] = msg.speed_mps;
        } else if constexpr (std::is_same_v<T, AddShallow>) {
          putPosition(j, msg.def.x_m, msg.def.y_m, msg.at);
          j["axis_deg"] = radToDeg(msg.def.axis_rad);
          j["length_m"] = msg.def.length_m;
          j["width_m"] = msg.def.width_m;
          j["depth_m"] = msg.def.depth_m;
        } else if constexpr (std::is_same_v<T, InjectFault>) {
          json fault = json::object();
          for (const FaultField& field : msg.fault) {
            if (field.is_string) {
              fault[field.key] = field.value;
            } else {
              const json v = json::parse(field.value, nullptr, false);
              fault[field.key] = v.is_discarded() ? json(field.value) : v;
            }
          }
          j["fault"] = fault;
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

std::string encodeState(std::size_t vessel, const std::string& name, const Sample& s, const VesselState& raw) {
  json j;
  j["type"] = "state";
  j["vessel"] = vessel;
  j["name"] = name;
  const auto& cols = sampleColumns();
  const std::vector<double> vals = sampleValues(s);
  for (std::size_t i = 0; i < cols.size(); ++i) j[cols[i]] = vals[i];
  j["psi_rad"] = raw.psi_rad;
  j["r_radps"] = raw.nu_r.r;
  j["vn_mps"] = raw.vn_mps;
  j["ve_mps"] = raw.ve_mps;
  j["rudder_rad"] = raw.actuators.rudder_rad;
  return line(j);
}

std::optional<StateView> decodeStateView(std::string_view text) {
  const json j = json::parse(text.begin(), text.end(), nullptr, false);
  if (!j.is_object() || j.value("type", "") != "state") return std::nullopt;
  auto get = [&j](const char* k, double& out) {
    auto it = j.find(k);
    if (it == j.end() || !it->is_number()) return false;
    out = it->get<double>();
    return true;
  };
  StateView v;
  double vessel = 0.0, r_dps = 0.0, heading_deg = 0.0, rudder_deg = 0.0;
  VesselState& s = v.state;
  if (!get("vessel", vessel) || !get("t_s", v.t_s) || !get("x_m", s.x_m) || !get("y_m", s.y_m) ||
      !get("u_mps", s.nu_r.u) || !get("v_mps", s.nu_r.v) || !get("nl_rpm", s.actuators.nL_rpm) ||
      !get("nr_rpm", s.actuators.nR_rpm) || !get("uflow_mps", s.uflow_mps))
    return std::nullopt;
  v.vessel = static_cast<std::size_t>(vessel);
  // the exact fields when the server sends them, else from the display units
  if (!get("psi_rad", s.psi_rad)) {
    if (!get("heading_deg", heading_deg)) return std::nullopt;
    s.psi_rad = degToRad(heading_deg);
  }
  if (!get("r_radps", s.nu_r.r)) {
    if (!get("r_dps", r_dps)) return std::nullopt;
    s.nu_r.r = degToRad(r_dps);
  }
  if (!get("vn_mps", s.vn_mps) || !get("ve_mps", s.ve_mps)) {
    double sog = 0.0, course = 0.0;
    if (!get("sog_mps", sog) || !get("course_deg", course)) return std::nullopt;
    s.vn_mps = sog * std::cos(degToRad(course));
    s.ve_mps = sog * std::sin(degToRad(course));
  }
  if (!get("rudder_rad", s.actuators.rudder_rad)) {
    if (get("rudder_deg", rudder_deg)) s.actuators.rudder_rad = degToRad(rudder_deg);
  }
  return v;
}

std::string encodeLaser(std::size_t vessel, const LaserParams& laser, const LaserScan& scan) {
  const double increment_deg = laser.beam_count > 1 ? radToDeg(laser.fov_rad) / (laser.beam_count - 1) : 0.0;
  std::string s = "{\"type\":\"laser\",\"vessel\":" + std::to_string(vessel) +
                  ",\"t_s\":" + json(nsToSeconds(scan.stamp_ns)).dump() +
                  ",\"angle_min_deg\":" + json(-0.5 * radToDeg(laser.fov_rad)).dump() +
                  ",\"angle_increment_deg\":" + json(increment_deg).dump() +
                  ",\"range_max_m\":" + json(laser.max_range_m).dump() + ",\"ranges_mm\":[";
  for (std::size_t i = 0; i < scan.ranges_mm.size(); ++i) {
    if (i) s.push_back(',');
    s += std::to_string(scan.ranges_mm[i]);
  }
  s += "],\"hits\":[";
  for (std::size_t i = 0; i < scan.hits.size(); ++i) {
    if (i) s.push_back(',');
    s.push_back(static_cast<char>('0' + static_cast<int>(scan.hits[i])));
  }
  s += "]}\n";
  return s;
}

std::string encodeSonarPing(std::size_t vessel, double t_s, const SonarPing& ping) {
  json j{{"type", "sonar_ping"},      {"vessel", vessel},       {"t_s", t_s},
         {"line", ping.line},          {"bearing_deg", radToDeg(ping.bearing_rad)},
         {"range_m", ping.range_m},    {"duration_s", nsToSeconds(ping.duration_ns)},
         {"bins", ping.bins}};
  return line(j);
}

std::string encodeSonarSweep(std::size_t vessel, double t_s, int scanlines, int bins,
                             const std::vector<std::uint8_t>& matrix) {
  json j{{"type", "sonar_sweep"}, {"vessel", vessel}, {"t_s", t_s}, {"scanlines", scanlines}, {"bins", bins},
         {"matrix", matrix}};
  return line(j);
}

std::string encodeGps(std::size_t vessel, double t_s, const GpsFix& fix) {
  json j{{"type", "gps"},
         {"vessel", vessel},
         {"t_s", t_s},
         {"lat_deg", fix.position.lat_deg},
         {"lon_deg", fix.position.lon_deg},
         {"sog_mps", fix.sog_mps},
         {"cog_deg", radToDeg(fix.cog_rad)}};
  return line(j);
}

std::string messageType(std::string_view text) {
  const json j = json::parse(text.begin(), text.end(), nullptr, false);
  if (!j.is_object()) return "";
  auto it = j.find("type");
  return it != j.end() && it->is_string() ? it->get<std::string>() : "";
}

std::variant<MoveTo, DecodeError> toMoveTo(const MoveToMsg& m, const MoveToParams& defaults) {
  MoveTo mv;
  mv.mode = m.mode;
  mv.flag = m.flag;
  if (m.wp1) mv.wp1 = *m.wp1;
  mv.wp2 = m.wp2;
  const MoveToParamFields& f = m.params;
  if (f.any()) {
    MoveToParams p = defaults;
    if (f.cruise_speed_mps) p.cruise_speed_mps = *f.cruise_speed_mps;
    if (f.min_speed_mps) p.min_speed_mps = *f.min_speed_mps;
    if (p.min_speed_mps > p.cruise_speed_mps)
      return DecodeError{f.min_speed_mps ? "min_speed_mps" : "cruise_speed_mps",
                         "expected min_speed_mps <= cruise_speed_mps, found min " + num(p.min_speed_mps) +
                             " > cruise " + num(p.cruise_speed_mps),
                         "move_to"};
    if (f.speed_reference) p.speed_reference = *f.speed_reference;
    if (f.max_yaw_rate_dps) p.max_yaw_rate_radps = degToRad(*f.max_yaw_rate_dps);
    if (f.tolerance_m) p.tolerance_m = *f.tolerance_m;
    if (f.arrival_heading_deg) p.arrival_heading_rad = degToRad(wrap360(*f.arrival_heading_deg));
    if (f.arrival_heading_tolerance_deg) p.arrival_heading_tolerance_rad = degToRad(*f.arrival_heading_tolerance_deg);
    mv.params = p;
  }
  return mv;
}

MoveToMsg fromMoveTo(const MoveTo& m, std::size_t vessel) {
  MoveToMsg w;
  w.vessel = vessel;
  w.mode = m.mode;
  w.flag = m.flag;
  if (m.mode == MoveToMode::kFollowLine) w.wp1 = m.wp1;
  w.wp2 = m.wp2;
  if (m.params) {
    const MoveToParams& p = *m.params;
    w.params.cruise_speed_mps = p.cruise_speed_mps;
    w.params.min_speed_mps = p.min_speed_mps;
    w.params.speed_reference = p.speed_reference;
    w.params.max_yaw_rate_dps = radToDeg(p.max_yaw_rate_radps);
    w.params.tolerance_m = p.tolerance_m;
    if (p.arrival_heading_rad) w.params.arrival_heading_deg = radToDeg(*p.arrival_heading_rad);
    w.params.arrival_heading_tolerance_deg = radToDeg(p.arrival_heading_tolerance_rad);
  }
  return w;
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

MissionReport missionReport(std::size_t vessel, double t_s, const NavigationController& nav) {
  MissionReport r;
  r.vessel = vessel;
  r.t_s = t_s;
  r.source = "navigation";
  std::vector<MissionLeg> all = nav.mission();
  std::size_t reached = 0;
  while (reached < all.size() && all[reached].status == MissionLeg::Status::kReached) ++reached;
  const std::size_t ahead = all.size() - reached;
  r.reached_omitted = reached > kMissionMaxReached ? reached - kMissionMaxReached : 0;
  r.pending_omitted = ahead > kMissionMaxAhead ? ahead - kMissionMaxAhead : 0;
  r.legs.assign(all.begin() + static_cast<std::ptrdiff_t>(r.reached_omitted),
                all.end() - static_cast<std::ptrdiff_t>(r.pending_omitted));
  for (const MissionLeg& l : all)
    if (l.status == MissionLeg::Status::kActive) r.active = l.index;
  return r;
}

namespace {
const char* statusName(MissionLeg::Status s) {
  switch (s) {
    case MissionLeg::Status::kReached: return "reached";
    case MissionLeg::Status::kActive: return "active";
    case MissionLeg::Status::kPending: return "pending";
  }
  return "pending";
}
}  // namespace

std::string encodeMission(const MissionReport& r) {
  json legs = json::array();
  for (const MissionLeg& l : r.legs) {
    json o{{"index", l.index},
           {"mode", l.mode == MoveToMode::kFollowLine ? "follow_line" : "waypoint"},
           {"status", statusName(l.status)},
           {"wp2", {{"x_m", l.wp2.x_m}, {"y_m", l.wp2.y_m}}},
           {"cruise_speed_mps", l.params.cruise_speed_mps},
           {"min_speed_mps", l.params.min_speed_mps},
           {"speed_reference", l.params.speed_reference == SpeedReference::kGround ? "ground" : "water"},
           {"max_yaw_rate_dps", radToDeg(l.params.max_yaw_rate_radps)},
           {"tolerance_m", l.params.tolerance_m}};
    if (l.mode == MoveToMode::kFollowLine) o["wp1"] = {{"x_m", l.wp1.x_m}, {"y_m", l.wp1.y_m}};
    if (l.params.arrival_heading_rad) {
      o["arrival_heading_deg"] = wrap360(radToDeg(*l.params.arrival_heading_rad));
      o["arrival_heading_tolerance_deg"] = radToDeg(l.params.arrival_heading_tolerance_rad);
    }
    if (l.status == MissionLeg::Status::kReached) o["t_reached_s"] = l.t_reached_s;
    legs.push_back(std::move(o));
  }
  json j{{"type", "mission"},
         {"vessel", r.vessel},
         {"t_s", r.t_s},
         {"source", r.source},
         {"active", r.active ? json(*r.active) : json(nullptr)},
         {"legs", std::move(legs)},
         {"reached_omitted", r.reached_omitted},
         {"pending_omitted", r.pending_omitted}};
  if (!r.client.empty()) j["client"] = r.client;
  return line(j);
}

std::optional<MissionReport> decodeMission(std::string_view text) {
  const json j = json::parse(text.begin(), text.end(), nullptr, false);
  if (!j.is_object() || j.value("type", "") != "mission") return std::nullopt;
  return missionFromJson(j);
}

namespace {
std::optional<MissionReport> missionFromJson(const json& j) {
  const auto num = [](const json& o, const char* k, double& out) {
    auto it = o.find(k);
    if (it == o.end() || !it->is_number()) return false;
    out = it->get<double>();
    return true;
  };
  const auto count = [](const json& o, const char* k, std::size_t& out) {
    auto it = o.find(k);
    if (it == o.end() || !it->is_number_unsigned()) return false;
    out = it->get<std::size_t>();
    return true;
  };
  const auto point = [&num](const json& o, const char* k, PointNed& out) {
    auto it = o.find(k);
    return it != o.end() && it->is_object() && num(*it, "x_m", out.x_m) && num(*it, "y_m", out.y_m);
  };
  MissionReport r;
  if (!count(j, "vessel", r.vessel) || !num(j, "t_s", r.t_s) || !j.contains("source") || !j["source"].is_string())
    return std::nullopt;
  r.source = j["source"].get<std::string>();
  if (auto it = j.find("client"); it != j.end() && it->is_string()) r.client = it->get<std::string>();
  count(j, "reached_omitted", r.reached_omitted);
  count(j, "pending_omitted", r.pending_omitted);
  if (auto it = j.find("active"); it != j.end() && it->is_number_unsigned()) r.active = it->get<std::size_t>();
  const auto legs = j.find("legs");
  if (legs == j.end() || !legs->is_array()) return std::nullopt;
  for (const json& o : *legs) {
    MissionLeg l;
    if (!o.is_object() || !count(o, "index", l.index) || !point(o, "wp2", l.wp2) || !num(o, "tolerance_m", l.params.tolerance_m))
      return std::nullopt;
    const std::string mode = o.value("mode", "waypoint"), status = o.value("status", "pending");
    l.mode = mode == "follow_line" ? MoveToMode::kFollowLine : MoveToMode::kWaypoint;
    if (l.mode == MoveToMode::kFollowLine && !point(o, "wp1", l.wp1)) return std::nullopt;
    l.status = status == "reached" ? MissionLeg::Status::kReached
               : status == "active" ? MissionLeg::Status::kActive
                                    : MissionLeg::Status::kPending;
    num(o, "cruise_speed_mps", l.params.cruise_speed_mps);
    num(o, "min_speed_mps", l.params.min_speed_mps);
    l.params.speed_reference = o.value("speed_reference", "water") == "ground" ? SpeedReference::kGround : SpeedReference::kWater;
    double d = 0.0;
    if (num(o, "max_yaw_rate_dps", d)) l.params.max_yaw_rate_radps = degToRad(d);
    if (num(o, "arrival_heading_deg", d)) l.params.arrival_heading_rad = degToRad(d);
    if (num(o, "arrival_heading_tolerance_deg", d)) l.params.arrival_heading_tolerance_rad = degToRad(d);
    num(o, "t_reached_s", l.t_reached_s);
    r.legs.push_back(l);
  }
  return r;
}
}  // namespace

std::string encodeEvent(const Event& e) {
  json j;
  j["type"] = "events";
  j["kind"] = e.kind;
  j["t_s"] = e.t_s;
  if (e.vessel) j["vessel"] = *e.vessel;
  if (!e.client.empty()) j["client"] = e.client;
  if (!e.source.empty()) j["source"] = e.source;
  if (!e.detail.empty()) j["detail"] = e.detail;
  if (e.x_m) j["x_m"] = *e.x_m;
  if (e.y_m) j["y_m"] = *e.y_m;
  if (!e.other.empty()) j["other"] = e.other;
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

std::string encodeAck(std::string_view in_reply_to, double t_s, std::optional<std::uint64_t> id,
                      std::string_view detail) {
  json j{{"type", "ack"}, {"in_reply_to", std::string(in_reply_to)}, {"t_s", t_s}};
  if (id) j["id"] = *id;
  if (!detail.empty()) j["detail"] = std::string(detail);
  return line(j);
}

}  // namespace asvsim::protocol

namespace asvsim::protocol {
namespace {

// the world's items are many (10 000 boats): written straight into the text, each number the
// shortest that reads back to the same double (as nlohmann's dump, without its allocations)
void putNumber(std::string& out, const char* key, double v) {
  out += key;
  if (!std::isfinite(v)) {
    out += "null";
    return;
  }
  appendNumber(out, v);
}

// {"id":ID,"key":value,...}: `fields` are the keys with their leading comma and quotes, in order
std::string item(std::uint64_t id, std::initializer_list<std::pair<const char*, double>> fields) {
  std::string s = "{\"id\":" + std::to_string(id);
  for (const auto& [key, v] : fields) putNumber(s, key, v);
  s.push_back('}');
  return s;
}

std::string boatItem(const WorldBoat& b) {
  const BoatDef& d = b.now;
  return item(b.id, {{",\"x_m\":", d.x_m},
                     {",\"y_m\":", d.y_m},
                     {",\"heading_deg\":", wrap360(radToDeg(d.heading_rad))},
                     {",\"speed_mps\":", d.speed_mps},
                     {",\"length_m\":", d.length_m},
                     {",\"width_m\":", d.width_m},
                     {",\"height_m\":", d.height_m},
                     {",\"draft_m\":", d.draft_m}});
}

std::string shallowItem(const WorldShallow& sh) {
  const ShallowDef& d = sh.def;
  return item(sh.id, {{",\"x_m\":", d.x_m},
                      {",\"y_m\":", d.y_m},
                      {",\"axis_deg\":", wrap360(radToDeg(d.axis_rad))},
                      {",\"length_m\":", d.length_m},
                      {",\"width_m\":", d.width_m},
                      {",\"depth_m\":", d.depth_m}});
}

}  // namespace

WorldReport worldReport(const World& world, double t_s, std::uint64_t seq) {
  WorldReport r;
  r.t_s = t_s;
  r.seq = seq;
  r.boats.reserve(world.boatCount());
  world.forEachBoat([&](const Boat& b, BoatId id) {
    BoatDef now = b.def;
    now.x_m = b.state.x_m;
    now.y_m = b.state.y_m;
    now.heading_rad = b.state.heading_rad;
    now.speed_mps = b.state.speed_mps;
    r.boats.push_back({boatWireId(id), now});
  });
  world.forEachShallow([&](const ShallowDef& d, ShallowId id) { r.shallows.push_back({shallowWireId(id), d}); });
  return r;
}

std::vector<std::string> encodeWorld(const WorldReport& r, std::size_t max_line_bytes) {
  // the header of a part with every number at its longest, so the items' budget is safe
  json head{{"type", "world"},
            {"t_s", r.t_s},
            {"seq", r.seq},
            {"part", std::numeric_limits<std::uint32_t>::max()},
            {"parts", std::numeric_limits<std::uint32_t>::max()},
            {"boat_count", r.boats.size()},
            {"shallow_count", r.shallows.size()},
            {"boats", json::array()},
            {"shallows", json::array()}};
  const std::size_t head_bytes = head.dump().size() + 8;
  if (max_line_bytes < head_bytes + 512) throw std::invalid_argument("encodeWorld: max_line_bytes too small");
  const std::size_t budget = max_line_bytes - head_bytes;
  // split the items into parts that fit: boats first, then shallows
  struct Part {
    std::string boats, shallows;
  };
  std::vector<Part> parts(1);
  std::size_t used = 0;
  const auto put = [&](std::string item, bool boat) {
    if (used + item.size() + 1 > budget) {
      parts.emplace_back();
      used = 0;
    }
    std::string& list = boat ? parts.back().boats : parts.back().shallows;
    if (!list.empty()) list.push_back(',');
    list += item;
    used += item.size() + 1;
  };
  for (const WorldBoat& b : r.boats) put(boatItem(b), true);
  for (const WorldShallow& s : r.shallows) put(shallowItem(s), false);
  std::vector<std::string> lines;
  lines.reserve(parts.size());
  for (std::size_t i = 0; i < parts.size(); ++i) {
    std::string l = "{\"type\":\"world\",\"t_s\":" + json(r.t_s).dump() + ",\"seq\":" + std::to_string(r.seq) +
                    ",\"part\":" + std::to_string(i) + ",\"parts\":" + std::to_string(parts.size()) +
                    ",\"boat_count\":" + std::to_string(r.boats.size()) +
                    ",\"shallow_count\":" + std::to_string(r.shallows.size()) + ",\"boats\":[" + parts[i].boats +
                    "],\"shallows\":[" + parts[i].shallows + "]}\n";
    lines.push_back(std::move(l));
  }
  return lines;
}

std::optional<WorldPart> decodeWorldPart(std::string_view text) {
  const json j = json::parse(text.begin(), text.end(), nullptr, false);
  if (!j.is_object() || j.value("type", "") != "world") return std::nullopt;
  const auto num = [](const json& o, const char* k, double& out) {
    auto it = o.find(k);
    if (it == o.end() || !it->is_number()) return false;
    out = it->get<double>();
    return true;
  };
  const auto count = [](const json& o, const char* k, auto& out) {
    auto it = o.find(k);
    if (it == o.end() || !it->is_number_unsigned()) return false;
    out = it->get<std::remove_reference_t<decltype(out)>>();
    return true;
  };
  WorldPart p;
  if (!num(j, "t_s", p.t_s) || !count(j, "seq", p.seq) || !count(j, "part", p.part) || !count(j, "parts", p.parts) ||
      !count(j, "boat_count", p.boat_count) || !count(j, "shallow_count", p.shallow_count) || p.part >= p.parts)
    return std::nullopt;
  const auto boats = j.find("boats"), shallows = j.find("shallows");
  if (boats == j.end() || !boats->is_array() || shallows == j.end() || !shallows->is_array()) return std::nullopt;
  for (const json& o : *boats) {
    WorldBoat b;
    double heading_deg = 0.0;
    if (!o.is_object() || !count(o, "id", b.id) || !num(o, "x_m", b.now.x_m) || !num(o, "y_m", b.now.y_m) ||
        !num(o, "heading_deg", heading_deg) || !num(o, "speed_mps", b.now.speed_mps) ||
        !num(o, "length_m", b.now.length_m) || !num(o, "width_m", b.now.width_m) || !num(o, "height_m", b.now.height_m) ||
        !num(o, "draft_m", b.now.draft_m))
      return std::nullopt;
    b.now.heading_rad = degToRad(heading_deg);
    p.boats.push_back(b);
  }
  for (const json& o : *shallows) {
    WorldShallow s;
    double axis_deg = 0.0;
    if (!o.is_object() || !count(o, "id", s.id) || !num(o, "x_m", s.def.x_m) || !num(o, "y_m", s.def.y_m) ||
        !num(o, "axis_deg", axis_deg) || !num(o, "length_m", s.def.length_m) || !num(o, "width_m", s.def.width_m) ||
        !num(o, "depth_m", s.def.depth_m))
      return std::nullopt;
    s.def.axis_rad = degToRad(axis_deg);
    p.shallows.push_back(s);
  }
  return p;
}

std::optional<WorldReport> WorldAssembler::feed(WorldPart p) {
  if (p.part == 0 || p.seq != pending_.seq || p.part != next_part_) {
    // a new update (or a part of one whose beginning was skipped: wait for the next whole one)
    pending_ = WorldReport{};
    next_part_ = 0;
    if (p.part != 0) return std::nullopt;
    pending_.seq = p.seq;
  }
  pending_.t_s = p.t_s;
  pending_.boats.insert(pending_.boats.end(), p.boats.begin(), p.boats.end());
  pending_.shallows.insert(pending_.shallows.end(), p.shallows.begin(), p.shallows.end());
  ++next_part_;
  if (next_part_ < p.parts) return std::nullopt;
  next_part_ = 0;
  if (pending_.boats.size() != p.boat_count || pending_.shallows.size() != p.shallow_count) {
    pending_ = WorldReport{};
    return std::nullopt;
  }
  WorldReport done = std::move(pending_);
  pending_ = WorldReport{};
  return done;
}

}  // namespace asvsim::protocol

// CAN layout codec (pure, no Qt): see include/asvsim/io/can/can_codec.hpp.

#include "asvsim/io/can/can_codec.hpp"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <sstream>

#include <yaml-cpp/yaml.h>

namespace asvsim::can {

const Signal* FrameLayout::find(std::string_view n) const {
  for (const Signal& s : signal_defs)
    if (s.name == n) return &s;
  return nullptr;
}

CanLayout defaultCanLayout() {
  CanLayout l;
  // in: what the navigation sends to the motor controllers
  l.command = {"asvsim_command", 0x100, false, 8,
               {{"rudder_deg", 0, 2, true, 0.01, 0.0, false, "deg"},
                {"nl_rpm", 2, 2, true, 1.0, 0.0, false, "rpm"},
                {"nr_rpm", 4, 2, true, 1.0, 0.0, false, "rpm"}}};
  // out: the vessel state for the Manager, every control period
  l.position = {"asvsim_position", 0x200, false, 8,
                {{"lat_deg", 0, 4, true, 1e-7, 0.0, false, "deg"}, {"lon_deg", 4, 4, true, 1e-7, 0.0, false, "deg"}}};
  l.motion = {"asvsim_motion", 0x201, false, 8,
              {{"heading_deg", 0, 2, false, 0.01, 0.0, false, "deg"},
               {"surge_mps", 2, 2, true, 0.001, 0.0, false, "m/s"},
               {"yaw_rate_dps", 4, 2, true, 0.01, 0.0, false, "deg/s"},
               {"flow_mps", 6, 2, true, 0.001, 0.0, false, "m/s"}}};
  l.attitude = {"asvsim_attitude", 0x202, false, 8,
                {{"pitch_deg", 0, 2, true, 0.01, 0.0, false, "deg"},
                 {"roll_deg", 2, 2, true, 0.01, 0.0, false, "deg"},
                 {"t_ms", 4, 4, false, 1.0, 0.0, false, "ms"}}};
  return l;
}

void validate(const CanLayout& l) {
  std::vector<std::uint32_t> ids;
  for (const FrameLayout* f : {&l.command, &l.position, &l.motion, &l.attitude}) {
    const std::uint32_t max_id = f->extended ? 0x1FFFFFFFu : 0x7FFu;
    if (f->id > max_id)
      throw CanConfigError("can: frame " + f->name + ": id " + std::to_string(f->id) + " exceeds " +
                           (f->extended ? "29" : "11") + " bits (set extended: true for 29-bit ids)");
    if (f->dlc < 0 || f->dlc > 8)
      throw CanConfigError("can: frame " + f->name + ": dlc must be in [0, 8], found " + std::to_string(f->dlc));
    if (std::find(ids.begin(), ids.end(), f->id) != ids.end())
      throw CanConfigError("can: frame " + f->name + ": id " + std::to_string(f->id) + " is used by another frame");
    ids.push_back(f->id);
    for (const Signal& s : f->signal_defs) {
      if (s.size_bytes != 1 && s.size_bytes != 2 && s.size_bytes != 4)
        throw CanConfigError("can: " + f->name + "." + s.name + ": size must be 1, 2 or 4 bytes");
      if (s.start_byte < 0 || s.start_byte + s.size_bytes > f->dlc)
        throw CanConfigError("can: " + f->name + "." + s.name + ": bytes " + std::to_string(s.start_byte) + ".." +
                             std::to_string(s.start_byte + s.size_bytes - 1) + " do not fit dlc " +
                             std::to_string(f->dlc));
      if (!(s.scale != 0.0) || !std::isfinite(s.scale))
        throw CanConfigError("can: " + f->name + "." + s.name + ": scale must be a non-zero number");
    }
  }
  if (!(l.command_timeout_s > 0.0))
    throw CanConfigError("can: command_timeout_s must be > 0");
  if (!(l.state_hz >= 0.0) || !std::isfinite(l.state_hz))
    throw CanConfigError("can: state_hz must be >= 0 (0: every control period)");
}

namespace {

std::uint64_t rawRead(const Signal& s, const Payload& p) {
  std::uint64_t raw = 0;
  for (int i = 0; i < s.size_bytes; ++i) {
    const int k = s.big_endian ? i : s.size_bytes - 1 - i;  // most significant first
    raw = (raw << 8) | p[static_cast<std::size_t>(s.start_byte + k)];
  }
  return raw;
}

void rawWrite(const Signal& s, std::uint64_t raw, Payload& p) {
  for (int i = 0; i < s.size_bytes; ++i) {
    const int k = s.big_endian ? s.size_bytes - 1 - i : i;  // k-th byte carries bits 8i..8i+7
    p[static_cast<std::size_t>(s.start_byte + k)] = static_cast<std::uint8_t>((raw >> (8 * i)) & 0xFFu);
  }
}

}  // namespace

void encodeSignal(const Signal& s, double value, Payload& payload) {
  const int bits = 8 * s.size_bytes;
  const double lo = s.is_signed ? -std::ldexp(1.0, bits - 1) : 0.0;
  const double hi = s.is_signed ? std::ldexp(1.0, bits - 1) - 1.0 : std::ldexp(1.0, bits) - 1.0;
  double r = std::round((value - s.offset) / s.scale);
  if (!std::isfinite(r)) r = 0.0;
  r = std::clamp(r, lo, hi);
  const auto raw = static_cast<std::int64_t>(r);
  const std::uint64_t mask = bits == 64 ? ~0ULL : ((1ULL << bits) - 1);
  if (payload.size() < static_cast<std::size_t>(s.start_byte + s.size_bytes))
    payload.resize(static_cast<std::size_t>(s.start_byte + s.size_bytes), 0);
  rawWrite(s, static_cast<std::uint64_t>(raw) & mask, payload);
}

double decodeSignal(const Signal& s, const Payload& payload) {
  const int bits = 8 * s.size_bytes;
  const std::uint64_t raw = rawRead(s, payload);
  double v = 0.0;
  if (s.is_signed && ((raw >> (bits - 1)) & 1U)) v = static_cast<double>(static_cast<std::int64_t>(raw) - (std::int64_t{1} << bits));
  else v = static_cast<double>(raw);
  return v * s.scale + s.offset;
}

Payload encodeFrame(const FrameLayout& f, const std::map<std::string, double>& values) {
  Payload p(static_cast<std::size_t>(f.dlc), 0);
  for (const Signal& s : f.signal_defs) {
    const auto it = values.find(s.name);
    encodeSignal(s, it == values.end() ? 0.0 : it->second, p);
  }
  return p;
}

std::optional<MotorCommand> decodeCommand(const CanLayout& l, std::uint32_t id, bool extended, const Payload& p,
                                          Reject* why) {
  if (why) *why = Reject::kNone;
  if (id != l.command.id || extended != l.command.extended) {
    if (why) *why = Reject::kWrongId;
    return std::nullopt;
  }
  if (p.size() != static_cast<std::size_t>(l.command.dlc)) {
    if (why) *why = Reject::kWrongLength;
    return std::nullopt;
  }
  MotorCommand c;
  if (const Signal* s = l.command.find("rudder_deg")) c.rudder_deg = decodeSignal(*s, p);
  if (const Signal* s = l.command.find("nl_rpm")) c.nl_rpm = decodeSignal(*s, p);
  if (const Signal* s = l.command.find("nr_rpm")) c.nr_rpm = decodeSignal(*s, p);
  return c;
}

std::vector<Frame> encodeState(const CanLayout& l, const VesselCanState& s) {
  std::vector<Frame> out;
  const std::map<std::string, double> v{{"lat_deg", s.lat_deg},         {"lon_deg", s.lon_deg},
                                        {"heading_deg", s.heading_deg}, {"surge_mps", s.surge_mps},
                                        {"yaw_rate_dps", s.yaw_rate_dps}, {"flow_mps", s.flow_mps},
                                        {"pitch_deg", s.pitch_deg},     {"roll_deg", s.roll_deg},
                                        {"t_ms", std::fmod(std::round(s.t_s * 1000.0), 4294967296.0)}};  // the nearest ms: 1/1200 s periods are whole ns
  for (const FrameLayout* f : l.outgoing()) out.push_back({f->id, f->extended, encodeFrame(*f, v)});
  return out;
}

// ---- the YAML override ------------------------------------------------------------

namespace {

std::string where(const YAML::Node& n, const std::string& src, const std::string& path) {
  const YAML::Mark m = n.Mark();
  return src + ":" + std::to_string(m.line + 1) + ":" + std::to_string(m.column + 1) + ": " + path;
}

template <class T>
T get(const YAML::Node& n, const std::string& src, const std::string& path, const char* expected) {
  try {
    return n.as<T>();
  } catch (const YAML::Exception&) {
    throw CanConfigError(where(n, src, path) + ": expected " + expected + ", found \"" +
                         (n.IsScalar() ? n.Scalar() : std::string("a ") + (n.IsMap() ? "map" : "list")) + "\"");
  }
}

void checkKeys(const YAML::Node& n, const std::string& src, const std::string& path,
               std::initializer_list<const char*> allowed) {
  if (!n.IsMap()) throw CanConfigError(where(n, src, path) + ": expected a map");
  for (const auto& kv : n) {
    const std::string k = kv.first.as<std::string>();
    if (std::none_of(allowed.begin(), allowed.end(), [&](const char* a) { return k == a; })) {
      std::string list;
      for (const char* a : allowed) list += std::string(list.empty() ? "" : ", ") + a;
      throw CanConfigError(where(kv.first, src, path + "." + k) + ": unknown key; expected one of " + list);
    }
  }
}

void applyFrame(const YAML::Node& n, const std::string& src, const std::string& path, FrameLayout& f) {
  checkKeys(n, src, path, {"id", "extended", "dlc", "signals"});
  if (n["id"]) f.id = get<std::uint32_t>(n["id"], src, path + ".id", "an integer id (0x100 or 256)");
  if (n["extended"]) f.extended = get<bool>(n["extended"], src, path + ".extended", "true or false");
  if (n["dlc"]) f.dlc = get<int>(n["dlc"], src, path + ".dlc", "an integer in [0, 8]");
}

void applySignals(const YAML::Node& sigs, const std::string& src, const std::string& path, FrameLayout& f) {
  if (!sigs.IsMap()) throw CanConfigError(where(sigs, src, path) + ": expected a map of signals");
  for (const auto& kv : sigs) {
    const std::string name = kv.first.as<std::string>();
    auto it = std::find_if(f.signal_defs.begin(), f.signal_defs.end(), [&](const Signal& s) { return s.name == name; });
    if (it == f.signal_defs.end()) {
      std::string list;
      for (const Signal& s : f.signal_defs) list += std::string(list.empty() ? "" : ", ") + s.name;
      throw CanConfigError(where(kv.first, src, path + "." + name) + ": unknown signal; expected one of " + list);
    }
    const YAML::Node& s = kv.second;
    const std::string p = path + "." + name;
    checkKeys(s, src, p, {"start_byte", "size_bytes", "signed", "scale", "offset", "endian"});
    if (s["start_byte"]) it->start_byte = get<int>(s["start_byte"], src, p + ".start_byte", "an integer");
    if (s["size_bytes"]) it->size_bytes = get<int>(s["size_bytes"], src, p + ".size_bytes", "1, 2 or 4");
    if (s["signed"]) it->is_signed = get<bool>(s["signed"], src, p + ".signed", "true or false");
    if (s["scale"]) it->scale = get<double>(s["scale"], src, p + ".scale", "a number");
    if (s["offset"]) it->offset = get<double>(s["offset"], src, p + ".offset", "a number");
    if (s["endian"]) {
      const std::string e = get<std::string>(s["endian"], src, p + ".endian", "little or big");
      if (e != "little" && e != "big")
        throw CanConfigError(where(s["endian"], src, p + ".endian") + ": expected little or big, found \"" + e + "\"");
      it->big_endian = e == "big";
    }
  }
}

}  // namespace

namespace {
void readLayout(const YAML::Node& root, const std::string& src, CanLayout& l) {
  checkKeys(root, src, "can", {"can"});
  const YAML::Node c = root["can"];
  checkKeys(c, src, "can", {"vessel", "command_timeout_s", "state_hz", "frames"});
  if (c["state_hz"]) l.state_hz = get<double>(c["state_hz"], src, "can.state_hz", "a rate in Hz (0: every control period)");
  if (c["vessel"]) l.vessel = get<std::size_t>(c["vessel"], src, "can.vessel", "a vessel index");
  if (c["command_timeout_s"])
    l.command_timeout_s = get<double>(c["command_timeout_s"], src, "can.command_timeout_s", "seconds");
  if (const YAML::Node fr = c["frames"]) {
    checkKeys(fr, src, "can.frames", {"command", "position", "motion", "attitude"});
    for (auto [key, frame] : {std::pair{"command", &l.command}, std::pair{"position", &l.position},
                              std::pair{"motion", &l.motion}, std::pair{"attitude", &l.attitude}}) {
      const YAML::Node n = fr[key];
      if (!n) continue;
      const std::string path = std::string("can.frames.") + key;
      applyFrame(n, src, path, *frame);
      if (n["signals"]) applySignals(n["signals"], src, path + ".signals", *frame);
    }
  }
}
}  // namespace

CanLayout parseCanLayout(std::string_view yaml_text, const std::string& src) {
  CanLayout l = defaultCanLayout();
  YAML::Node root;
  try {
    root = YAML::Load(std::string(yaml_text));
  } catch (const YAML::ParserException& e) {
    throw CanConfigError(src + ":" + std::to_string(e.mark.line + 1) + ":" + std::to_string(e.mark.column + 1) +
                         ": " + e.msg);
  }
  if (root.IsNull()) return l;
  // the reads below check types; a shape they do not expect (a null or complex
  // key, found by fuzzing) must still be a CanConfigError, never a yaml-cpp one
  try {
    readLayout(root, src, l);
  } catch (const YAML::Exception& e) {
    throw CanConfigError(src + ":" + std::to_string(e.mark.line + 1) + ":" + std::to_string(e.mark.column + 1) +
                         ": unexpected YAML structure: " + e.msg);
  }
  try {
    validate(l);
  } catch (const CanConfigError& e) {
    throw CanConfigError(src + ": " + e.what());
  }
  return l;
}

CanLayout loadCanLayout(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw CanConfigError(path + ": cannot read the file");
  std::stringstream ss;
  ss << in.rdbuf();
  return parseCanLayout(ss.str(), path);
}

}  // namespace asvsim::can

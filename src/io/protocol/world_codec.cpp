// The `world` topic: every boat and shallow as a report, split into parts
// that fit a line, decoded and put back together.

#include <charconv>
#include <cmath>
#include <initializer_list>
#include <limits>
#include <stdexcept>
#include <string>
#include <type_traits>
#include <utility>

#include "asvsim/core/format.hpp"
#include "asvsim/core/units.hpp"
#include "codec_detail.hpp"

namespace asvsim::protocol {

using detail::json;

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

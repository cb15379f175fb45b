// The `mission` topic: a navigation's mission as a report, its encoding and
// decoding (the decoder also reads a navigation program's `mission`).

#include <cstddef>
#include <string>

#include "asvsim/core/units.hpp"
#include "codec_detail.hpp"

namespace asvsim::protocol {

using namespace detail;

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


namespace detail {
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
}  // namespace detail

}  // namespace asvsim::protocol

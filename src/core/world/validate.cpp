#include "asvsim/world/validate.hpp"

#include <cmath>
#include <cstdio>
#include <utility>

#include "asvsim/core/units.hpp"

namespace asvsim {
namespace {

std::string fmt(double v) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.17g", v);
  return buf;
}

template <class Def>
std::optional<DefError> checkLimit(const DefLimit<Def>& l, const Def& d, DefRules rules) {
  const double x = d.*l.value;
  if (rules == DefRules::kShape) {
    if (!l.shape || (l.lo_open ? x > l.lo : x >= l.lo)) return std::nullopt;
    return DefError{l.field, std::string("expected a number ") + (l.lo_open ? "> " : ">= ") + fmt(l.lo) + ", found " + fmt(x)};
  }
  const bool ok = std::isfinite(x) && (l.lo_open ? x > l.lo : x >= l.lo) && x <= l.hi;
  if (ok) return std::nullopt;
  return DefError{l.field, std::string("expected a number in ") + (l.lo_open ? "(" : "[") + fmt(l.lo) + ", " + fmt(l.hi) +
                               "], found " + fmt(x)};
}

std::optional<DefError> checkAngle(const char* field, double v, DefRules rules) {
  if (rules == DefRules::kShape || std::isfinite(v)) return std::nullopt;
  return DefError{field, "expected a finite angle in degrees"};
}

template <class Def, std::size_t N>
const DefLimit<Def>* find(const DefLimit<Def> (&table)[N], std::string_view field) {
  for (const DefLimit<Def>& l : table)
    if (field == l.field) return &l;
  return nullptr;
}

std::string pointField(std::size_t i, const char* key) {
  return "route.points." + std::to_string(i) + "." + key;
}

std::optional<DefError> validateRoute(const BoatRoute& r, const LandMap* map, DefRules rules) {
  const std::size_t n = r.points.size();
  if (n < 2 || (rules == DefRules::kScenario && n > kMaxRoutePoints))
    return DefError{"route.points", "expected 2 to " + std::to_string(kMaxRoutePoints) + " points, found " + std::to_string(n)};
  for (std::size_t i = 0; i < n; ++i) {
    const RoutePoint& p = r.points[i];
    const bool sailed = i > 0 || r.loop;  // the first point's speed is the closing leg's of a loop
    if (rules == DefRules::kShape) {
      if (!(p.speed_mps >= 0.0)) return DefError{pointField(i, "speed_mps"), "expected a number >= 0, found " + fmt(p.speed_mps)};
      continue;
    }
    for (const auto& [key, v] : {std::pair{"x_m", p.x_m}, std::pair{"y_m", p.y_m}})
      if (!(std::isfinite(v) && std::abs(v) <= kMaxPositionM))
        return DefError{pointField(i, key), "expected a number in [" + fmt(-kMaxPositionM) + ", " + fmt(kMaxPositionM) +
                                                "], found " + fmt(v)};
    if (sailed && !(p.speed_mps > 0.0 && p.speed_mps <= kMaxBoatSpeedMps))
      return DefError{pointField(i, "speed_mps"), "expected the leg's speed in (0, " + fmt(kMaxBoatSpeedMps) + "], found " +
                                                      fmt(p.speed_mps)};
    if (map && map->isLand({p.x_m, p.y_m}))
      return DefError{pointField(i, "x_m"), "expected the route point on water, found a point on land of the map (x " +
                                                fmt(p.x_m) + " m, y " + fmt(p.y_m) + " m)"};
  }
  return std::nullopt;
}

}  // namespace

const DefLimit<BoatDef>* boatLimit(std::string_view field) { return find(kBoatLimits, field); }
const DefLimit<ShallowDef>* shallowLimit(std::string_view field) { return find(kShallowLimits, field); }

std::optional<DefError> validateBoatDef(const BoatDef& d, const LandMap* map, DefRules rules) {
  for (const DefLimit<BoatDef>& l : kBoatLimits) {
    if (auto err = checkLimit(l, d, rules)) return err;
    // the heading right after the position, as the wire lists them
    if (l.value == &BoatDef::y_m)
      if (auto err = checkAngle("heading_deg", d.heading_rad, rules)) return err;
  }
  if (rules == DefRules::kScenario && map && map->isLand({d.x_m, d.y_m}))
    return DefError{"x_m", "expected the boat on water, found a point on land of the map (x " + fmt(d.x_m) + " m, y " +
                               fmt(d.y_m) + " m)"};
  if (d.hasRoute()) return validateRoute(d.route, map, rules);
  return std::nullopt;
}

std::optional<DefError> validateShallowDef(const ShallowDef& d, DefRules rules) {
  for (const DefLimit<ShallowDef>& l : kShallowLimits) {
    if (auto err = checkLimit(l, d, rules)) return err;
    if (l.value == &ShallowDef::y_m)
      if (auto err = checkAngle("axis_deg", d.axis_rad, rules)) return err;
    // the length is the long axis (World draws any ellipse; the scenario and the edits keep to this)
    if (rules == DefRules::kScenario && l.value == &ShallowDef::width_m && d.width_m > d.length_m)
      return DefError{"width_m", "expected width_m <= length_m (the length is the long axis), found " + fmt(d.width_m) +
                                     " > " + fmt(d.length_m)};
  }
  return std::nullopt;
}

}  // namespace asvsim

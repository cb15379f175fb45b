#include "asvsim/navigation/mission.hpp"

#include <cmath>
#include <stdexcept>

#include "asvsim/core/format.hpp"
#include "asvsim/core/units.hpp"

namespace asvsim {
namespace {

std::string num(double v) { return formatSignificant(v); }

std::string field(const std::string& name, const std::string& expected, double found) {
  return "moveTo." + name + ": expected " + expected + ", found " + num(found);
}

// checks one waypoint's numbers and, when it can be placed in metres, the water predicate
std::string checkWaypoint(const std::string& name, const Waypoint& wp, const IsWater& is_water, const Georef* georef) {
  std::optional<PointNed> p;
  if (const auto* ned = std::get_if<PointNed>(&wp)) {
    if (!std::isfinite(ned->x_m)) return field(name + ".x_m", "a finite number", ned->x_m);
    if (!std::isfinite(ned->y_m)) return field(name + ".y_m", "a finite number", ned->y_m);
    p = *ned;
  } else {
    const LatLon& ll = std::get<LatLon>(wp);
    if (!(ll.lat_deg >= -90.0 && ll.lat_deg <= 90.0)) return field(name + ".lat_deg", "a latitude in [-90, 90]", ll.lat_deg);
    if (!(ll.lon_deg >= -180.0 && ll.lon_deg <= 180.0)) return field(name + ".lon_deg", "a longitude in [-180, 180]", ll.lon_deg);
    if (georef) p = georef->toNed(ll);
  }
  if (p && is_water && !is_water(p->x_m, p->y_m)) {
    return "moveTo." + name + ": expected a point on water, found land at x_m = " + num(p->x_m) + ", y_m = " + num(p->y_m);
  }
  return {};
}

std::string checkParams(const MoveToParams& p) {
  if (!std::isfinite(p.cruise_speed_mps) || p.cruise_speed_mps <= 0.0)
    return field("params.cruise_speed_mps", "a speed > 0", p.cruise_speed_mps);
  if (!std::isfinite(p.min_speed_mps) || p.min_speed_mps < 0.0)
    return field("params.min_speed_mps", "a speed >= 0", p.min_speed_mps);
  if (p.min_speed_mps > p.cruise_speed_mps)
    return field("params.min_speed_mps", "<= cruise_speed_mps (" + num(p.cruise_speed_mps) + ")", p.min_speed_mps);
  if (!std::isfinite(p.max_yaw_rate_radps) || p.max_yaw_rate_radps < 0.0)
    return field("params.max_yaw_rate_radps", "a rate >= 0 (0: the autopilot's limit)", p.max_yaw_rate_radps);
  if (!std::isfinite(p.tolerance_m) || p.tolerance_m < 0.0) return field("params.tolerance_m", "a radius >= 0", p.tolerance_m);
  if (p.arrival_heading_rad && !std::isfinite(*p.arrival_heading_rad))
    return field("params.arrival_heading_rad", "a finite angle", *p.arrival_heading_rad);
  if (!std::isfinite(p.arrival_heading_tolerance_rad) || p.arrival_heading_tolerance_rad < 0.0 ||
      p.arrival_heading_tolerance_rad > kPi)
    return field("params.arrival_heading_tolerance_rad", "an angle in [0, pi]", p.arrival_heading_tolerance_rad);
  return {};
}

}  // namespace

std::string validateMoveTo(const MoveTo& m, const IsWater& is_water, const Georef* georef) {
  if (m.params) {
    if (std::string e = checkParams(*m.params); !e.empty()) return e;
  }
  if (m.mode == MoveToMode::kFollowLine) {
    if (std::string e = checkWaypoint("wp1", m.wp1, is_water, georef); !e.empty()) return e;
  }
  if (std::string e = checkWaypoint("wp2", m.wp2, is_water, georef); !e.empty()) return e;
  if (m.mode == MoveToMode::kFollowLine && m.wp1.index() == m.wp2.index() && (georef || m.wp1.index() == 0)) {
    const PointNed a = resolveWaypoint(m.wp1, georef);
    const PointNed b = resolveWaypoint(m.wp2, georef);
    const double d = std::hypot(b.x_m - a.x_m, b.y_m - a.y_m);
    if (d < 1e-6) return field("wp2", "a point apart from wp1 in follow-line mode (distance > 0 m)", d);
  }
  return {};
}

void requireValidMoveTo(const MoveTo& m, const IsWater& is_water, const Georef* georef) {
  if (std::string e = validateMoveTo(m, is_water, georef); !e.empty()) throw std::invalid_argument(e);
}

PointNed resolveWaypoint(const Waypoint& wp, const Georef* georef) {
  if (const auto* ned = std::get_if<PointNed>(&wp)) return *ned;
  if (!georef) throw std::invalid_argument("moveTo: a latitude/longitude waypoint needs a georeference to convert it");
  return georef->toNed(std::get<LatLon>(wp));
}

}  // namespace asvsim

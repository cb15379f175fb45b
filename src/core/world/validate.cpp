#include "asvsim/world/validate.hpp"

#include <cmath>
#include <cstdio>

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

// A COLREGS boat's decision (rules 13-17): the situation as the encounter
// metrics classify it, the risk on the nominal course, a starboard alteration
// large enough to clear every target at risk.

#include "asvsim/traffic/colregs.hpp"

#include <algorithm>
#include <cmath>

#include "asvsim/core/units.hpp"

namespace asvsim {
namespace {

// the margin past the detection range before a situation is forgotten (the metrics' closing range)
constexpr double kForgetFactor = 1.1;
constexpr double kSearchStepDeg = 5.0;

bool givesWay(EncounterClass c) {
  return c == EncounterClass::kHeadOn || c == EncounterClass::kCrossingGiveWay || c == EncounterClass::kOvertaking;
}

EncounterParams classification(const ColregsParams& p) {
  EncounterParams e;
  e.detection_range_m = p.detection_range_m;
  e.risk_cpa_m = p.risk_cpa_m;
  e.head_on_course_deg = p.head_on_course_deg;
  e.head_on_bearing_deg = p.head_on_bearing_deg;
  return e;
}

bool atRisk(const EncounterGeometry& g, const ColregsParams& p) {
  return g.predicted_tcpa_s > 0.0 && g.predicted_cpa_m < p.risk_cpa_m;
}

// the situation with `key`, classified now when it is new
EncounterClass situation(ColregsMemory& memory, std::uint64_t key, const EncounterGeometry& first) {
  for (const ColregsMemory::Entry& e : memory.entries)
    if (e.key == key) return e.kind;
  memory.entries.push_back({key, first.kind});
  return first.kind;
}

void forget(ColregsMemory& memory, const TrackPoint& own, std::span<const ColregsTarget> targets, double range_m) {
  std::erase_if(memory.entries, [&](const ColregsMemory::Entry& e) {
    for (const ColregsTarget& t : targets)
      if (t.key == e.key) return std::hypot(t.point.x_m - own.x_m, t.point.y_m - own.y_m) > kForgetFactor * range_m;
    return true;  // gone from the world
  });
}

}  // namespace

ColregsDecision decideColregs(const TrackPoint& own, std::span<const ColregsTarget> targets, const ColregsParams& params,
                              ColregsMemory& memory) {
  forget(memory, own, targets, params.detection_range_m);
  const EncounterParams cls = classification(params);
  ColregsDecision d{own.heading_rad, own.speed_mps, ColregsAction::kNominal};
  std::vector<const ColregsTarget*> at_risk;
  bool give_way = false, last_moment = false;
  for (const ColregsTarget& t : targets) {
    const EncounterGeometry g = classifyEncounter(own, t.point, cls);
    if (g.range_m > params.detection_range_m) continue;
    const EncounterClass kind = situation(memory, t.key, g);
    if (!atRisk(g, params)) continue;
    at_risk.push_back(&t);
    if (givesWay(kind)) give_way = true;
    else if (g.range_m <= params.last_moment_range_m) last_moment = true;
  }
  if (!give_way && !last_moment) return d;

  // the smallest starboard alteration that clears every target at risk
  auto clears = [&](double heading_rad, double speed_mps) {
    const TrackPoint trial{own.x_m, own.y_m, heading_rad, speed_mps};
    return std::all_of(at_risk.begin(), at_risk.end(),
                       [&](const ColregsTarget* t) { return !atRisk(classifyEncounter(trial, t->point, cls), params); });
  };
  d.action = give_way ? ColregsAction::kGiveWay : ColregsAction::kLastMoment;
  for (double a = params.alteration_deg; a <= params.max_alteration_deg + 1e-9; a += kSearchStepDeg) {
    d.heading_rad = wrapTwoPi(own.heading_rad + degToRad(a));
    if (clears(d.heading_rad, own.speed_mps)) return d;
  }
  d.heading_rad = wrapTwoPi(own.heading_rad + degToRad(params.max_alteration_deg));
  d.speed_mps = own.speed_mps * params.slow_factor;
  return d;
}

}  // namespace asvsim

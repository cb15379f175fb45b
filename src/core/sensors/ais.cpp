#include "asvsim/sensors/ais.hpp"

#include <algorithm>
#include <cmath>

#include "asvsim/core/units.hpp"

namespace asvsim {
namespace {

// frac(k phi) in parts per 2^32: the golden-ratio sequence spreads any number of phases evenly
SimTimeNs phaseNs(std::uint32_t slot, SimTimeNs interval_ns) {
  const std::uint64_t frac = (static_cast<std::uint64_t>(slot) * 0x9E3779B9u) & 0xFFFFFFFFu;
  return static_cast<SimTimeNs>(std::floor(static_cast<double>(frac) / 4294967296.0 * static_cast<double>(interval_ns)));
}

// index of the latest report time <= t of a boat with this phase (floor division)
std::int64_t reportIndex(SimTimeNs t, SimTimeNs phase, SimTimeNs interval) {
  const SimTimeNs d = t - phase;
  return d >= 0 ? d / interval : -((-d + interval - 1) / interval);
}

constexpr double kKnotMps = 1852.0 / 3600.0;

}  // namespace

AisTarget aisReportOf(const Boat& boat, BoatId id, SimTimeNs now_ns) {
  AisTarget r;
  r.mmsi = kAisMmsiBase + id.index;
  r.stamp_ns = now_ns;
  r.x_m = boat.state.x_m;
  r.y_m = boat.state.y_m;
  // message 1's resolutions: COG 0.1 deg in [0, 3600), SOG 0.1 kn (102.2 kn at most)
  const double cog_tenths = std::fmod(std::round(radToDeg(wrapTwoPi(boat.state.heading_rad)) * 10.0), 3600.0);
  r.cog_rad = degToRad(cog_tenths / 10.0);
  r.sog_mps = std::min(std::round(std::abs(boat.state.speed_mps) / kKnotMps * 10.0), 1022.0) / 10.0 * kKnotMps;
  r.length_m = boat.def.length_m;
  r.width_m = boat.def.width_m;
  return r;
}

void applyAisReport(std::vector<AisTarget>& targets, const AisTarget& report) {
  const auto it = std::lower_bound(targets.begin(), targets.end(), report.mmsi,
                                   [](const AisTarget& t, std::uint32_t m) { return t.mmsi < m; });
  if (it != targets.end() && it->mmsi == report.mmsi)
    *it = report;
  else
    targets.insert(it, report);
}

void forgetLostAisTargets(const AisParams& p, std::vector<AisTarget>& targets, SimTimeNs now_ns) {
  const SimTimeNs lost_ns = secondsToNs(p.lost_after_s);
  std::erase_if(targets, [&](const AisTarget& t) { return now_ns - t.stamp_ns > lost_ns; });
}

void stepAis(const AisParams& p, AisReceiverState& s, const World& world, const VesselPose& own, SimTimeNs now_ns,
             std::vector<AisTarget>* received) {
  const SimTimeNs interval = std::max<SimTimeNs>(secondsToNs(p.interval_s), 1);
  const double range2 = p.range_m * p.range_m;
  world.forEachBoat([&](const Boat& b, BoatId id) {
    const SimTimeNs phase = phaseNs(id.index, interval);
    if (reportIndex(now_ns, phase, interval) == reportIndex(s.last_ns, phase, interval)) return;
    const double dx = b.state.x_m - own.x_m, dy = b.state.y_m - own.y_m;
    if (dx * dx + dy * dy > range2) return;
    const AisTarget r = aisReportOf(b, id, now_ns);
    applyAisReport(s.targets, r);
    ++s.reports;
    if (received) received->push_back(r);
  });
  s.last_ns = now_ns;
  forgetLostAisTargets(p, s.targets, now_ns);
}

}  // namespace asvsim

#include "asvsim/navigation/avoidance.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace asvsim {
namespace {

constexpr double kOvertakeSectorRad = degToRad(112.5);  // rule 13(b): 22.5 deg abaft the beam

enum class Role { kNone, kHeadOn, kGiveWay, kStandOn };

// a moving target's role for us, from the geometry now (docs/encounters.md's classes)
Role roleOf(const AvoidanceParams& p, const AvoidanceSituation& s, const AvoidanceHazard& h) {
  const double rn = h.x_m - s.x_m, re = h.y_m - s.y_m;
  const double target_course = std::atan2(h.ve_mps, h.vn_mps);
  const double beta = wrapPi(std::atan2(re, rn) - s.heading_rad);       // target from our bow, + starboard
  const double alpha = wrapPi(std::atan2(-re, -rn) - target_course);    // us from the target's bow
  const double diff = wrapPi(target_course - s.heading_rad);
  if (std::hypot(h.vn_mps, h.ve_mps) < 0.1) return Role::kNone;        // moored or drifting: an obstacle
  if (std::abs(alpha) > kOvertakeSectorRad) return Role::kNone;         // we overtake: either side
  if (std::abs(beta) > kOvertakeSectorRad) return Role::kStandOn;       // overtaken
  const double tol = degToRad(p.head_on_deg);
  if (std::abs(beta) <= tol && std::abs(std::abs(diff) - kPi) <= tol) return Role::kHeadOn;
  return beta > 0.0 ? Role::kGiveWay : Role::kStandOn;
}

struct Cpa {
  double d_m, t_s;
  double t_in_s;   // when the distance first falls below the radius (0: already inside) [s]
  double along_m;  // our position along the target's course at the CPA, relative to it (> 0: ahead of its bow)
};

Cpa cpaOf(const AvoidanceSituation& s, const AvoidanceHazard& h, double vn, double ve, double horizon_s) {
  const double rn = h.x_m - s.x_m, re = h.y_m - s.y_m;
  const double wn = h.vn_mps - vn, we = h.ve_mps - ve;
  const double w2 = wn * wn + we * we;
  const double rw = rn * wn + re * we;
  const double t = w2 > 1e-12 ? std::clamp(-rw / w2, 0.0, horizon_s) : 0.0;
  const double dn = rn + t * wn, de = re + t * we;
  const double speed = std::hypot(h.vn_mps, h.ve_mps);
  const double along = speed > 1e-9 ? -(dn * h.vn_mps + de * h.ve_mps) / speed : 0.0;
  // the first root of |r + t w|^2 = R^2 (only needed when the CPA is inside)
  const double c = rn * rn + re * re - h.radius_m * h.radius_m;
  double t_in = 0.0;
  if (c > 0.0 && w2 > 1e-12) t_in = std::max(0.0, (-rw - std::sqrt(std::max(0.0, rw * rw - w2 * c))) / w2);
  return {std::hypot(dn, de), t, t_in, along};
}

// a violation weighs by its depth, and by how soon it begins: T_u / (t_in + T_u)
double collisionCost(const AvoidanceParams& p, const Cpa& c, double radius_m) {
  if (c.d_m >= radius_m) return 0.0;
  return p.w_collision * (1.0 + (radius_m - c.d_m) / radius_m) * p.urgency_time_s / (c.t_in_s + p.urgency_time_s);
}

}  // namespace

AvoidanceDecision chooseManoeuvre(const AvoidanceParams& p, const AvoidanceSituation& s, double previous_course_rad) {
  // the situation as the nominal candidate (desired course and speed) meets it: roles and threats
  const double u = std::max(s.speed_d_mps, 0.0);
  const double vn0 = u * std::cos(s.course_d_rad), ve0 = u * std::sin(s.course_d_rad);
  std::vector<Role> roles(s.hazards.size(), Role::kNone);
  std::vector<char> risk(s.hazards.size(), 0);
  for (std::size_t i = 0; i < s.hazards.size(); ++i) {
    const AvoidanceHazard& h = s.hazards[i];
    risk[i] = cpaOf(s, h, vn0, ve0, p.horizon_s).d_m < h.radius_m;
    if (h.moving) roles[i] = roleOf(p, s, h);
  }
  AvoidanceDecision best;
  best.threats = static_cast<std::size_t>(std::count(risk.begin(), risk.end(), 1));
  // nothing the desired course would pass too close to: keep it (and its cost, zero)
  if (best.threats == 0) return best;

  const int steps = p.course_step_rad > 0.0 ? static_cast<int>(std::floor(p.max_course_change_rad / p.course_step_rad + 1e-9)) : 0;
  best.cost = std::numeric_limits<double>::infinity();
  const bool held = std::isfinite(previous_course_rad);
  for (int k = 0; k <= 2 * steps; ++k) {
    // 0, +1, -1, +2, -2, ...: ties go to the smaller change, starboard first
    const int j = (k + 1) / 2 * (k % 2 == 1 ? 1 : -1);
    const double delta = j * p.course_step_rad;
    const double chi = s.course_d_rad + delta;
    for (const double f : kAvoidanceSpeedFactors) {
      const double vn = f * u * std::cos(chi), ve = f * u * std::sin(chi);
      double hazard_cost = 0.0, rule_cost = 0.0;
      for (std::size_t i = 0; i < s.hazards.size(); ++i) {
        const AvoidanceHazard& h = s.hazards[i];
        const Cpa c = cpaOf(s, h, vn, ve, p.horizon_s);
        const double range = std::hypot(h.x_m - s.x_m, h.y_m - s.y_m);
        const bool stand_on_early = roles[i] == Role::kStandOn && range > p.rule17_range_m;
        // a stand-on vessel leaves the collision to the give-way vessel until the rule-17 range
        if (!stand_on_early) hazard_cost = std::max(hazard_cost, collisionCost(p, c, h.radius_m));
        if (!risk[i]) continue;
        switch (roles[i]) {
          case Role::kHeadOn:  // rule 14: alter to starboard
            if (delta < 0.0) rule_cost += p.w_rule;
            break;
          case Role::kGiveWay:  // rules 15, 16: to starboard, and not across her bow
            if (delta < 0.0) rule_cost += p.w_rule;
            if (c.along_m > 0.0 && c.d_m < 4.0 * h.radius_m) rule_cost += p.w_rule;
            break;
          case Role::kStandOn:  // rule 17: hold course and speed; at close range never to port
            if (stand_on_early && (delta != 0.0 || f != 1.0)) rule_cost += p.w_rule;
            if (!stand_on_early && delta < 0.0) rule_cost += p.w_rule;
            break;
          case Role::kNone:
            break;
        }
      }
      const double x = p.max_course_change_rad > 0.0 ? delta / p.max_course_change_rad : 0.0;
      const double change = held && p.max_course_change_rad > 0.0
                                ? std::abs(wrapPi(chi - previous_course_rad)) / p.max_course_change_rad
                                : 0.0;
      const double cost = hazard_cost + rule_cost + p.w_course * x * x + p.w_speed * (1.0 - f) + p.w_change * change;
      if (k == 0 && f == 1.0) best.nominal_cost = cost;
      if (cost < best.cost) {
        best.cost = cost;
        best.course_offset_rad = delta;
        best.speed_factor = f;
      }
    }
  }
  return best;
}

std::vector<AvoidanceHazard> hazardsFromSensors(const AvoidanceParams& p, const SensorView& view, double t_s,
                                                double x_m, double y_m, double heading_rad) {
  std::vector<AvoidanceHazard> out;
  if (view.ais) {
    for (const AisTarget& t : *view.ais) {
      const double age_s = t_s - nsToSeconds(t.stamp_ns);
      AvoidanceHazard h;
      h.vn_mps = t.sog_mps * std::cos(t.cog_rad);
      h.ve_mps = t.sog_mps * std::sin(t.cog_rad);
      h.x_m = t.x_m + h.vn_mps * age_s;
      h.y_m = t.y_m + h.ve_mps * age_s;
      h.radius_m = p.safety_radius_m + 0.5 * t.length_m;
      h.moving = true;
      out.push_back(h);
    }
  }
  if (view.laser && view.laser_params) {
    const LaserParams& lp = *view.laser_params;
    const LaserScan& scan = *view.laser;
    const double step_rad = lp.beam_count > 1 ? lp.fov_rad / (lp.beam_count - 1) : 1.0;
    const int stride = std::max(1, static_cast<int>(std::lround(degToRad(p.laser_beam_step_deg) / step_rad)));
    const auto max_mm = static_cast<std::uint32_t>(std::lround(lp.max_range_m * 1000.0));
    // the mount in the world frame
    const double c = std::cos(heading_rad), sn = std::sin(heading_rad);
    const double ox = x_m + lp.mount_x_m * c - lp.mount_y_m * sn, oy = y_m + lp.mount_x_m * sn + lp.mount_y_m * c;
    const int n = static_cast<int>(std::min<std::size_t>(scan.ranges_mm.size(), static_cast<std::size_t>(lp.beam_count)));
    for (int i = 0; i < n; i += stride) {
      const std::uint32_t mm = scan.ranges_mm[static_cast<std::size_t>(i)];
      if (mm + 1 >= max_mm) continue;  // no return
      const double r = mm * 1e-3;
      const double bearing = heading_rad - laserBeamAngle(lp, i);  // beams count counter-clockwise
      AvoidanceHazard h;
      h.x_m = ox + r * std::cos(bearing);
      h.y_m = oy + r * std::sin(bearing);
      h.radius_m = p.static_radius_m;
      out.push_back(h);
    }
  }
  return out;
}

}  // namespace asvsim

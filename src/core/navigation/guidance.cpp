#include "asvsim/navigation/guidance.hpp"

#include <algorithm>
#include <cmath>

#include "asvsim/core/units.hpp"

namespace asvsim {

PathErrors pathErrors(const PointNed& p1, const PointNed& p2, const PointNed& p) {
  PathErrors e;
  const double dx = p2.x_m - p1.x_m;
  const double dy = p2.y_m - p1.y_m;
  e.length_m = std::hypot(dx, dy);
  e.angle_rad = courseOf(dx, dy);
  const double c = std::cos(e.angle_rad);
  const double s = std::sin(e.angle_rad);
  const double rx = p.x_m - p1.x_m;
  const double ry = p.y_m - p1.y_m;
  e.along_m = rx * c + ry * s;
  e.cross_m = -rx * s + ry * c;
  return e;
}

double losCourse(double path_angle_rad, double cross_track_m, double lookahead_m) {
  return wrapTwoPi(path_angle_rad - std::atan(cross_track_m / lookahead_m));
}

CurrentEstimate estimateCurrent(double vn_mps, double ve_mps, double psi_rad, double u_mps, double v_mps) {
  const double c = std::cos(psi_rad);
  const double s = std::sin(psi_rad);
  return {vn_mps - (u_mps * c - v_mps * s), ve_mps - (u_mps * s + v_mps * c)};
}

CrabSolution crabForWaterSpeed(double course_rad, double water_speed_mps, const CurrentEstimate& c) {
  CrabSolution out;
  out.water_speed_mps = water_speed_mps;
  const double c_perp = -c.vn_mps * std::sin(course_rad) + c.ve_mps * std::cos(course_rad);
  double ratio = water_speed_mps > 0.0 ? c_perp / water_speed_mps : 0.0;
  if (std::abs(ratio) > 1.0) {
    out.feasible = false;
    ratio = std::clamp(ratio, -1.0, 1.0);
  }
  out.heading_rad = wrapTwoPi(course_rad - std::asin(ratio));
  return out;
}

CrabSolution crabForGroundSpeed(double course_rad, double ground_speed_mps, const CurrentEstimate& c) {
  CrabSolution out;
  const double wn = ground_speed_mps * std::cos(course_rad) - c.vn_mps;
  const double we = ground_speed_mps * std::sin(course_rad) - c.ve_mps;
  out.water_speed_mps = std::hypot(wn, we);
  // components of w along and across the course; a following current faster than
  // the wanted ground speed would turn w backwards: keep the bow forward instead
  const double along = wn * std::cos(course_rad) + we * std::sin(course_rad);
  const double across = -wn * std::sin(course_rad) + we * std::cos(course_rad);
  if (along <= 0.0) out.feasible = false;
  out.heading_rad = wrapTwoPi(course_rad + std::atan2(across, std::max(along, 0.1 * std::abs(across) + 1e-9)));
  return out;
}

}  // namespace asvsim

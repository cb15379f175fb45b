#include "asvsim/sensors/laser.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace asvsim {

LaserParams hokuyoUtm30lx() { return LaserParams{}; }

LaserParams seedLaser() {
  LaserParams p;
  p.max_range_m = 15.0;
  p.rate_hz = 4.0;
  return p;
}

double seaSurfaceRange(const WaveState& w, const double o[3], const double d[3], double s_max) {
  const bool wavy = w.period_s > 0.0 && w.length_m > 0.0 && w.amplitude_m != 0.0;
  if (!wavy) {
    // still water at z = 0
    if (o[2] <= 0.0) return 0.0;
    if (d[2] >= 0.0) return kNoHit;
    const double s = -o[2] / d[2];
    return s <= s_max ? s : kNoHit;
  }
  const double a = std::abs(w.amplitude_m);
  const double k = kTwoPi / w.length_m;
  // component of the beam along the wave's travel direction: the surface only
  // varies along it
  const double along = d[0] * std::cos(w.toward_rad) + d[1] * std::sin(w.toward_rad);
  const double lip = std::abs(d[2]) + a * k * std::abs(along);  // bound of |h'|
  const double curv = a * k * k * along * along;                // bound of |h''|
  auto h = [&](double s) { return o[2] + s * d[2] - waveElevation(w, o[0] + s * d[0], o[1] + s * d[1]); };
  if (h(0.0) <= 0.0) return 0.0;
  double s = 0.0;
  // the surface lies within [-A, A]: skip to where the beam enters that band
  if (o[2] > a) {
    if (d[2] >= 0.0) return kNoHit;
    s = (o[2] - a) / -d[2];
  }
  constexpr double kTolS = 2e-5;  // [m] range resolution of the root
  for (int iter = 0; iter < 200; ++iter) {
    if (s > s_max) return kNoHit;
    const double px = o[0] + s * d[0], py = o[1] + s * d[1];
    const double hs = o[2] + s * d[2] - waveElevation(w, px, py);
    if (hs <= 0.0) return s;
    double gx = 0.0, gy = 0.0;
    waveSlope(w, px, py, gx, gy);
    const double dh = d[2] - (gx * d[0] + gy * d[1]);
    double step = lip > 0.0 ? hs / lip : kNoHit;
    double step_curv;
    if (curv > 1e-15) {
      step_curv = (dh + std::sqrt(dh * dh + 2.0 * curv * hs)) / curv;
    } else {
      step_curv = dh < 0.0 ? hs / -dh : kNoHit;
    }
    step = std::max(step, step_curv);
    if (step == kNoHit) return kNoHit;
    if (step < kTolS) return s + step <= s_max ? s + step : kNoHit;
    s += step;
  }
  return kNoHit;  // a grazing beam that never settles: treat as passing over the crest
}

namespace {

struct BeamFrame {
  double o[3];      ///< origin, z up
  double r[3][3];   ///< body (x fwd, y stbd, z down) -> NED rotation
  bool origin_on_land;
};

BeamFrame makeFrame(const LaserParams& p, const World& world, const VesselPose& v) {
  BeamFrame f{};
  const double cf = std::cos(v.roll_rad), sf = std::sin(v.roll_rad);
  const double ct = std::cos(v.pitch_rad), st = std::sin(v.pitch_rad);
  const double cp = std::cos(v.psi_rad), sp = std::sin(v.psi_rad);
  // Fossen (2011) eq. 2.18, ZYX convention
  const double r[3][3] = {{cp * ct, -sp * cf + cp * st * sf, sp * sf + cp * cf * st},
                          {sp * ct, cp * cf + sf * st * sp, -cp * sf + st * sp * cf},
                          {-st, ct * sf, ct * cf}};
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) f.r[i][j] = r[i][j];
  const double m[3] = {p.mount_x_m, p.mount_y_m, -p.mount_height_m};  // body, z down
  const double mx = r[0][0] * m[0] + r[0][1] * m[1] + r[0][2] * m[2];
  const double my = r[1][0] * m[0] + r[1][1] * m[1] + r[1][2] * m[2];
  const double mz = r[2][0] * m[0] + r[2][1] * m[1] + r[2][2] * m[2];
  f.o[0] = v.x_m + mx;
  f.o[1] = v.y_m + my;
  f.o[2] = v.heave_m - mz;  // up
  f.origin_on_land = world.map().isLand({f.o[0], f.o[1]});
  return f;
}

LaserReturn beam(const LaserParams& p, const World& world, const WaveState& waves, const BeamFrame& f, double angle_rad) {
  // body direction: bearing -angle (clockwise positive) in the deck plane
  const double bx = std::cos(angle_rad), by = -std::sin(angle_rad);
  double d[3] = {f.r[0][0] * bx + f.r[0][1] * by, f.r[1][0] * bx + f.r[1][1] * by, -(f.r[2][0] * bx + f.r[2][1] * by)};
  LaserReturn best{p.max_range_m, LaserHit::kNone};
  const double ch = std::hypot(d[0], d[1]);  // horizontal part per metre of range
  if (ch > 1e-9) {
    const Vec2 o2{f.o[0], f.o[1]};
    const Vec2 u{d[0] / ch, d[1] / ch};
    const double slope = d[2] / ch;  // rise per horizontal metre
    const double z0 = f.o[2];
    double r_best = p.max_range_m * ch;  // horizontal distance of the best return so far

    // coast: walls of coast height along the edges, flat top over the land
    const double hc = world.map().coast_height_m;
    bool on_land = f.origin_on_land;
    double r_land = 0.0;  // where the beam went over land
    auto topHit = [&](double r_from, double r_to) {
      if (slope >= 0.0) return kNoHit;
      const double r_top = (hc - z0) / slope;
      return r_top >= r_from && r_top <= r_to ? r_top : kNoHit;
    };
    double r_coast = kNoHit;
    world.map().coast.forEachCrossing(o2, u, r_best, [&](double r, std::uint32_t) {
      if (!on_land) {
        if (z0 + slope * r <= hc) {
          r_coast = r;
          return true;
        }
        on_land = true;
        r_land = r;
      } else {
        const double t = topHit(r_land, r);
        if (t != kNoHit) {
          r_coast = t;
          return true;
        }
        on_land = false;
      }
      return false;
    });
    if (r_coast == kNoHit && on_land) r_coast = topHit(r_land, r_best);
    if (r_coast < r_best) {
      r_best = r_coast;
      best.hit = LaserHit::kCoast;
    }

    // boats: prisms from the waterline to heave + height
    double r_limit = r_best;
    world.forEachBoatAlongRay(o2, u, r_limit, [&](const Boat& b, BoatId) {
      double t_in, t_out;
      if (!lineConvexPolygon(o2, u, b.hull, t_in, t_out)) return;
      if (t_out < 0.0 || t_in > r_limit || t_in < 0.0) return;  // behind, beyond, or the laser is inside it
      const double top = b.topElevation();
      double r_hit = kNoHit;
      if (z0 + slope * t_in <= top) {
        r_hit = t_in;
      } else if (slope < 0.0) {
        const double r_top = (top - z0) / slope;
        if (r_top <= t_out) r_hit = r_top;
      }
      if (r_hit < r_limit) {
        r_limit = r_hit;
        best.hit = LaserHit::kBoat;
      }
    });
    r_best = r_limit;
    best.range_m = best.hit == LaserHit::kNone ? p.max_range_m : r_best / ch;
  }
  // the sea surface, up to the nearest return so far
  const double s_sea = seaSurfaceRange(waves, f.o, d, best.range_m);
  if (s_sea < best.range_m || (s_sea == best.range_m && best.hit == LaserHit::kNone)) {
    best.range_m = s_sea;
    best.hit = LaserHit::kSea;
  }
  return best;
}

std::uint32_t toMm(double range_m, double max_m) {
  const double r = std::clamp(range_m, 0.0, max_m);
  return static_cast<std::uint32_t>(std::llround(r * 1000.0));
}

}  // namespace

LaserReturn castLaserBeam(const LaserParams& p, const World& world, const WaveState& waves, const VesselPose& pose, double angle_rad) {
  const BeamFrame f = makeFrame(p, world, pose);
  return beam(p, world, waves, f, angle_rad);
}

void scanLaser(const LaserParams& p, const World& world, const WaveState& waves, const VesselPose& pose, LaserScan& out, Rng* noise) {
  if (p.range_noise_std_m > 0.0 && noise == nullptr) throw std::invalid_argument("scanLaser: range noise needs an Rng");
  const BeamFrame f = makeFrame(p, world, pose);
  const std::size_t n = static_cast<std::size_t>(std::max(p.beam_count, 0));
  out.ranges_mm.resize(n);
  out.hits.resize(n);
  for (std::size_t i = 0; i < n; ++i) {
    LaserReturn r = beam(p, world, waves, f, laserBeamAngle(p, static_cast<int>(i)));
    if (r.hit != LaserHit::kNone && p.range_noise_std_m > 0.0) r.range_m += noise->normal(0.0, p.range_noise_std_m);
    out.ranges_mm[i] = toMm(r.range_m, p.max_range_m);
    out.hits[i] = r.hit;
  }
}

}  // namespace asvsim

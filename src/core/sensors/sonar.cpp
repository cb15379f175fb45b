#include "asvsim/sensors/sonar.hpp"

#include <algorithm>
#include <cmath>

namespace asvsim {

SonarState makeSonarState(const SonarParams& p) {
  SonarState s;
  s.matrix.assign(static_cast<std::size_t>(std::max(p.scanlines, 0)) * static_cast<std::size_t>(std::max(p.bins, 0)), 0);
  return s;
}

void sonarScanline(const SonarParams& p, const World& world, double x_m, double y_m, double bearing_rad, double range_m,
                   std::uint8_t* bins) {
  const int n = p.bins;
  std::fill(bins, bins + n, std::uint8_t{0});
  if (n <= 0 || !(range_m > 0.0)) return;
  const Vec2 o{x_m, y_m};
  const Vec2 u{std::cos(bearing_rad), std::sin(bearing_rad)};
  const double per_bin = static_cast<double>(n) / range_m;
  // mark the bins overlapped by [a, b] along the line
  auto mark = [&](double a, double b) {
    a = std::max(a, 0.0);
    b = std::min(b, range_m);
    if (a > b) return;
    const int i0 = std::clamp(static_cast<int>(a * per_bin), 0, n - 1);
    const int i1 = std::clamp(static_cast<int>(b * per_bin), 0, n - 1);
    for (int i = i0; i <= i1; ++i) bins[i] = kSonarEcho;
  };
  // land: stretches between crossings, starting from the vessel's side
  bool on_land = world.map().isLand(o);
  double from = 0.0;
  world.map().coast.forEachCrossing(o, u, range_m, [&](double t, std::uint32_t) {
    if (on_land) mark(from, t);
    on_land = !on_land;
    from = t;
    return false;
  });
  if (on_land) mark(from, range_m);
  // boat hulls
  double limit = range_m;
  world.forEachBoatAlongRay(o, u, limit, [&](const Boat& b, BoatId) {
    double t0, t1;
    if (lineConvexPolygon(o, u, b.hull, t0, t1) && t1 >= 0.0 && t0 <= range_m) mark(t0, t1);
  });
  // shallows
  world.forEachShallow([&](const ShallowDef& s, ShallowId) {
    const Ellipse e = s.ellipse();
    // bounding circle first
    const Vec2 w = e.centre - o;
    const double along = dot(w, u);
    const double r = e.semi_long_m;
    if (along < -r || along > range_m + r || std::abs(cross(u, w)) > r) return;
    double t0, t1;
    if (lineEllipse(o, u, e, t0, t1) && t1 >= 0.0 && t0 <= range_m) mark(t0, t1);
  });
}

SonarPing pingSonar(const SonarParams& p, const World& world, const VesselPose& pose, SonarState& state) {
  if (state.matrix.size() != static_cast<std::size_t>(p.scanlines) * static_cast<std::size_t>(p.bins)) state = makeSonarState(p);
  SonarPing ping;
  ping.line = std::clamp(state.line, 0, std::max(p.scanlines - 1, 0));
  ping.bearing_rad = sonarLineBearing(p, ping.line);
  ping.range_m = sonarRange(p, std::hypot(pose.vn_mps, pose.ve_mps));
  ping.duration_ns = sonarPingNs(p, ping.range_m);
  ping.bins.resize(static_cast<std::size_t>(p.bins));
  sonarScanline(p, world, pose.x_m, pose.y_m, pose.psi_rad + ping.bearing_rad, ping.range_m, ping.bins.data());
  std::copy(ping.bins.begin(), ping.bins.end(), state.matrix.begin() + static_cast<std::ptrdiff_t>(ping.line) * p.bins);
  // back and forth across the sector
  if (p.scanlines > 1) {
    int next = ping.line + state.direction;
    if (next < 0 || next >= p.scanlines) {
      state.direction = -state.direction;
      next = ping.line + state.direction;
    }
    state.line = next;
  }
  return ping;
}

SimTimeNs sweepSonar(const SonarParams& p, const World& world, const VesselPose& pose, SonarState& state) {
  if (state.matrix.size() != static_cast<std::size_t>(p.scanlines) * static_cast<std::size_t>(p.bins)) state = makeSonarState(p);
  const double range = sonarRange(p, std::hypot(pose.vn_mps, pose.ve_mps));
  for (int i = 0; i < p.scanlines; ++i)
    sonarScanline(p, world, pose.x_m, pose.y_m, pose.psi_rad + sonarLineBearing(p, i), range,
                  state.matrix.data() + static_cast<std::ptrdiff_t>(i) * p.bins);
  return sonarPingNs(p, range) * p.scanlines;
}

}  // namespace asvsim

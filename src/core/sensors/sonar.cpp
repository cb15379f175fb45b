#include "asvsim/sensors/sonar.hpp"

#include <algorithm>
#include <cmath>

namespace asvsim {

SonarState makeSonarState(const SonarParams& p) {
  SonarState s;
  s.matrix.assign(static_cast<std::size_t>(std::max(p.scanlines, 0)) * static_cast<std::size_t>(std::max(p.bins, 0)), 0);
  return s;
}

namespace {

/// Marks the bins of a scanline overlapped by [a, b] along it.
struct BinMarker {
  std::uint8_t* bins;
  int n;
  double range_m;
  double per_bin;  ///< bins per metre
  void operator()(double a, double b) const {
    a = std::max(a, 0.0);
    b = std::min(b, range_m);
    if (a > b) return;
    const int i0 = std::clamp(static_cast<int>(a * per_bin), 0, n - 1);
    const int i1 = std::clamp(static_cast<int>(b * per_bin), 0, n - 1);
    for (int i = i0; i <= i1; ++i) bins[i] = kSonarEcho;
  }
};

BinMarker makeMarker(const SonarParams& p, std::uint8_t* bins, double range_m) {
  return {bins, p.bins, range_m, static_cast<double>(p.bins) / range_m};
}

/// Land along one line: stretches between the coast crossings, walked through
/// the index, starting from the vessel's side.
void markLandAlong(const World& world, Vec2 o, Vec2 u, double range_m, bool on_land, const BinMarker& mark) {
  double from = 0.0;
  world.map().coast.forEachCrossing(o, u, range_m, [&](double t, std::uint32_t) {
    if (on_land) mark(from, t);
    on_land = !on_land;
    from = t;
    return false;
  });
  if (on_land) mark(from, range_m);
}

/// Boat hulls (they all reach below the waterline) along one line.
void markBoat(const Boat& b, Vec2 o, Vec2 u, double range_m, const BinMarker& mark) {
  double t0, t1;
  if (lineConvexPolygon(o, u, b.hull, t0, t1) && t1 >= 0.0 && t0 <= range_m) mark(t0, t1);
}

/// A shallow along one line: bounding circle first, then the exact ellipse.
void markShallow(const Ellipse& e, const EllipseView& view, Vec2 o, Vec2 u, double range_m, const BinMarker& mark) {
  const Vec2 w = e.centre - o;
  const double along = dot(w, u);
  const double r = e.semi_long_m;
  if (along < -r || along > range_m + r || std::abs(cross(u, w)) > r) return;
  double t0, t1;
  if (lineEllipse(view, u, t0, t1) && t1 >= 0.0 && t0 <= range_m) mark(t0, t1);
}

/// One scanline along the unit direction u, each source walked on its own.
void scanlineAlong(const SonarParams& p, const World& world, Vec2 o, Vec2 u, double range_m, std::uint8_t* bins) {
  const int n = p.bins;
  std::fill(bins, bins + n, std::uint8_t{0});
  if (n <= 0 || !(range_m > 0.0)) return;
  const BinMarker mark = makeMarker(p, bins, range_m);
  markLandAlong(world, o, u, range_m, world.map().isLand(o), mark);
  double limit = range_m;
  world.forEachBoatAlongRay(o, u, limit, [&](const Boat& b, BoatId) { markBoat(b, o, u, range_m, mark); });
  world.forEachShallow([&](const ShallowDef& s, ShallowId) {
    const Ellipse e = s.ellipse();
    markShallow(e, ellipseView(o, e), o, u, range_m, mark);
  });
}

/// Directions of the scanlines from the bow, cached per sector.
struct LineTable {
  int n = -1;
  double sector = 0.0;
  std::vector<double> cb, sb;  ///< cos and sin of sonarLineBearing
  void build(const SonarParams& p) {
    if (n == p.scanlines && sector == p.sector_rad) return;
    n = p.scanlines;
    sector = p.sector_rad;
    cb.resize(static_cast<std::size_t>(std::max(n, 0)));
    sb.resize(cb.size());
    for (int i = 0; i < n; ++i) {
      cb[static_cast<std::size_t>(i)] = std::cos(sonarLineBearing(p, i));
      sb[static_cast<std::size_t>(i)] = std::sin(sonarLineBearing(p, i));
    }
  }
};

/// Scratch of a sweep, reused between sweeps of a thread.
struct SweepScratch {
  static constexpr int kMaxCrossings = 8;
  std::vector<Vec2> u;              ///< direction of each line (world frame)
  std::vector<double> cross;        ///< kMaxCrossings coast crossings per line, unsorted
  std::vector<int> n_cross;         ///< crossings found per line (may exceed kMaxCrossings)
  std::vector<std::uint32_t> edges;
};

/// Calls f(i) once for each scanline whose bearing from the bow may lie in
/// [lo, hi] modulo 2 pi (lo in [-pi, pi), hi - lo <= 2 pi), with one line of
/// margin each side.
template <class F>
void forLinesInInterval(const SonarParams& p, double lo, double hi, F&& f) {
  const int n = p.scanlines;
  const double step = n > 1 ? p.sector_rad / (n - 1) : 1.0;
  const double start = n > 1 ? -0.5 * p.sector_rad : 0.0;
  const double end = n > 1 ? 0.5 * p.sector_rad : 0.0;
  int done_to = -1;  // the shifted intervals come in increasing order: no line twice
  for (double shift : {-kTwoPi, 0.0, kTwoPi}) {
    const double l = lo + shift, h = hi + shift;
    if (h < start - step || l > end + step) continue;
    const int i0 = std::max({0, static_cast<int>(std::ceil((l - start) / step)) - 1, done_to + 1});
    const int i1 = std::min(n - 1, static_cast<int>(std::floor((h - start) / step)) + 1);
    for (int i = i0; i <= i1; ++i) f(i);
    done_to = std::max(done_to, i1);
  }
}

}  // namespace

void sonarScanline(const SonarParams& p, const World& world, double x_m, double y_m, double bearing_rad, double range_m,
                   std::uint8_t* bins) {
  scanlineAlong(p, world, {x_m, y_m}, {std::cos(bearing_rad), std::sin(bearing_rad)}, range_m, bins);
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
  const SimTimeNs duration = sonarPingNs(p, range) * p.scanlines;
  std::fill(state.matrix.begin(), state.matrix.end(), std::uint8_t{0});
  const int n = std::max(p.scanlines, 0);
  if (n == 0 || p.bins <= 0 || !(range > 0.0)) return duration;
  const std::size_t nz = static_cast<std::size_t>(n);
  auto row = [&](int i) { return state.matrix.data() + static_cast<std::ptrdiff_t>(i) * p.bins; };

  // the lines: the sector's fan turned by the heading
  thread_local LineTable table;
  table.build(p);
  thread_local SweepScratch sc;
  constexpr int K = SweepScratch::kMaxCrossings;
  sc.u.resize(nz);
  sc.cross.resize(K * nz);
  sc.n_cross.assign(nz, 0);
  const double cp = std::cos(pose.psi_rad), sp = std::sin(pose.psi_rad);
  for (std::size_t i = 0; i < nz; ++i) sc.u[i] = {cp * table.cb[i] - sp * table.sb[i], sp * table.cb[i] + cp * table.sb[i]};
  const Vec2 o{pose.x_m, pose.y_m};
  // bearing from the bow of a point, as the line numbering counts it
  auto bowAngle = [&](Vec2 pt) {
    const double qx = pt.x - o.x, qy = pt.y - o.y;
    return std::atan2(-sp * qx + cp * qy, cp * qx + sp * qy);
  };
  Box2 reach;
  reach.add({o.x - range, o.y - range});
  reach.add({o.x + range, o.y + range});

  // land: the coast edges within range, each crossed only with the lines it spans
  world.map().coast.edgesInBox(reach, sc.edges);
  const auto& edges = world.map().coast.edges();
  for (const std::uint32_t e : sc.edges) {
    const Segment& seg = edges[e];
    const double dist = norm(closestOnSegment(o, seg.a, seg.b) - o);
    if (dist > range + 1e-9) continue;
    auto crossLine = [&](int i) {
      const double t = raySegment(o, sc.u[static_cast<std::size_t>(i)], seg);
      if (t > range) return;
      int& cnt = sc.n_cross[static_cast<std::size_t>(i)];
      if (cnt < K) sc.cross[K * static_cast<std::size_t>(i) + static_cast<std::size_t>(cnt)] = t;
      ++cnt;
    };
    if (dist < 1e-6) {
      for (int i = 0; i < n; ++i) crossLine(i);  // an edge through the vessel: its angles mean nothing
      continue;
    }
    const double aa = bowAngle(seg.a);
    const double delta = wrapPi(bowAngle(seg.b) - aa);
    const double lo = wrapPi(delta >= 0.0 ? aa : aa + delta);
    forLinesInInterval(p, lo, lo + std::abs(delta), crossLine);
  }
  const bool land_here = world.map().isLand(o);
  for (int i = 0; i < n; ++i) {
    const BinMarker mark = makeMarker(p, row(i), range);
    const int cnt = sc.n_cross[static_cast<std::size_t>(i)];
    if (cnt > K) {
      markLandAlong(world, o, sc.u[static_cast<std::size_t>(i)], range, land_here, mark);  // more than kept: walk the index
      continue;
    }
    double* c = &sc.cross[K * static_cast<std::size_t>(i)];
    std::sort(c, c + cnt);
    bool on_land = land_here;
    double from = 0.0;
    for (int j = 0; j < cnt; ++j) {
      if (on_land) mark(from, c[j]);
      on_land = !on_land;
      from = c[j];
    }
    if (on_land) mark(from, range);
  }

  // boats within range, likewise
  world.forEachBoatInBox(reach, [&](const Boat& b, BoatId) {
    auto markLine = [&](int i) { markBoat(b, o, sc.u[static_cast<std::size_t>(i)], range, makeMarker(p, row(i), range)); };
    if (insideConvexPolygon(o, b.hull)) {
      for (int i = 0; i < n; ++i) markLine(i);  // the vessel is in it: every line starts in it
      return;
    }
    const double a0 = bowAngle(b.hull[0]);
    double lo_d = 0.0, hi_d = 0.0;
    for (std::size_t j = 1; j < b.hull.size(); ++j) {
      const double dl = wrapPi(bowAngle(b.hull[j]) - a0);
      lo_d = std::min(lo_d, dl);
      hi_d = std::max(hi_d, dl);
    }
    const double lo = wrapPi(a0 + lo_d);
    forLinesInInterval(p, lo, lo + (hi_d - lo_d), markLine);
  });

  // shallows: the lines within the angle of their bounding circle
  world.forEachShallow([&](const ShallowDef& s, ShallowId) {
    const Ellipse e = s.ellipse();
    const double radius = std::max(e.semi_long_m, e.semi_short_m);  // "long" may be the shorter one
    const double dist = norm(e.centre - o);
    if (dist > range + radius) return;
    const EllipseView view = ellipseView(o, e);
    auto markLine = [&](int i) { markShallow(e, view, o, sc.u[static_cast<std::size_t>(i)], range, makeMarker(p, row(i), range)); };
    if (dist <= radius * (1.0 + 1e-9)) {
      for (int i = 0; i < n; ++i) markLine(i);
      return;
    }
    const double half = std::asin(radius / dist);
    const double lo = wrapPi(bowAngle(e.centre) - half);
    forLinesInInterval(p, lo, lo + 2.0 * half, markLine);
  });
  return duration;
}

}  // namespace asvsim

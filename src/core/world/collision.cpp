#include "asvsim/world/collision.hpp"

#include <cmath>

namespace asvsim {

namespace {

/// Separating-axis test of two convex polygons.
bool convexOverlap(std::span<const Vec2> a, std::span<const Vec2> b) {
  auto separated = [](std::span<const Vec2> p, std::span<const Vec2> q) {
    for (std::size_t i = 0; i < p.size(); ++i) {
      const Vec2 e = p[(i + 1) % p.size()] - p[i];
      const Vec2 n{-e.y, e.x};
      double pmin = 1e300, pmax = -1e300, qmin = 1e300, qmax = -1e300;
      for (const Vec2 v : p) {
        pmin = std::min(pmin, dot(n, v));
        pmax = std::max(pmax, dot(n, v));
      }
      for (const Vec2 v : q) {
        qmin = std::min(qmin, dot(n, v));
        qmax = std::max(qmax, dot(n, v));
      }
      if (pmax < qmin || qmax < pmin) return true;
    }
    return false;
  };
  return !separated(a, b) && !separated(b, a);
}

}  // namespace

std::array<Vec2, 4> hullCorners(const HullFootprint& hull, double x_m, double y_m, double psi_rad) {
  const double c = std::cos(psi_rad), s = std::sin(psi_rad);
  const double hl = 0.5 * hull.length_m, hb = 0.5 * hull.beam_m;
  const Vec2 body[4] = {{hl, hb}, {hl, -hb}, {-hl, -hb}, {-hl, hb}};
  std::array<Vec2, 4> out;
  for (int i = 0; i < 4; ++i) out[static_cast<std::size_t>(i)] = {x_m + c * body[i].x - s * body[i].y, y_m + s * body[i].x + c * body[i].y};
  return out;
}

std::vector<Contact> hullContacts(const World& world, const HullFootprint& hull, double x_m, double y_m, double psi_rad) {
  std::vector<Contact> contacts;
  const auto rect = hullCorners(hull, x_m, y_m, psi_rad);
  Box2 box;
  for (const Vec2 p : rect) box.add(p);

  // land: a hull edge crossing a coast edge, or the whole hull on land
  bool land = false;
  const bool near_coast = world.map().coast.mayHaveEdgesIn(box);
  for (std::size_t i = 0; i < 4 && !land && near_coast; ++i) {
    const Vec2 a = rect[i], b = rect[(i + 1) % 4];
    const double len = norm(b - a);
    if (len == 0.0) continue;
    const Vec2 u = (1.0 / len) * (b - a);
    world.map().coast.forEachCrossing(a, u, len, [&](double t, std::uint32_t) {
      contacts.push_back({ContactKind::kLand, {}, {}, a + t * u});
      land = true;
      return true;
    });
  }
  if (!land && world.map().isLand({x_m, y_m})) contacts.push_back({ContactKind::kLand, {}, {}, {x_m, y_m}});

  // boats
  world.forEachBoatInBox(box, [&](const Boat& b, BoatId id) {
    if (!convexOverlap(rect, b.hull)) return;
    // a point of the overlap: a vertex of one inside the other, else between the centres
    Vec2 at{0.5 * (x_m + b.state.x_m), 0.5 * (y_m + b.state.y_m)};
    for (const Vec2 p : rect)
      if (insideConvexPolygon(p, b.hull)) at = p;
    for (const Vec2 p : b.hull)
      if (insideConvexPolygon(p, rect)) at = p;
    contacts.push_back({ContactKind::kBoat, id, {}, at});
  });

  // shallows whose top is within the draft: map the hull into the frame where
  // the ellipse is the unit circle; overlap iff the parallelogram holds the
  // origin or comes within distance 1 of it
  world.forEachShallow([&](const ShallowDef& s, ShallowId id) {
    if (!(s.depth_m < hull.draft_m)) return;
    const Ellipse e = s.ellipse();
    const double c = std::cos(e.axis_rad), sn = std::sin(e.axis_rad);
    std::array<Vec2, 4> q;
    for (std::size_t i = 0; i < 4; ++i) {
      const Vec2 w = rect[i] - e.centre;
      q[i] = {(w.x * c + w.y * sn) / e.semi_long_m, (-w.x * sn + w.y * c) / e.semi_short_m};
    }
    Vec2 best{0, 0};
    bool hit = insideConvexPolygon({0, 0}, q);
    if (!hit) {
      double d2 = 1e300;
      for (std::size_t i = 0; i < 4; ++i) {
        const Vec2 p = closestOnSegment({0, 0}, q[i], q[(i + 1) % 4]);
        if (dot(p, p) < d2) {
          d2 = dot(p, p);
          best = p;
        }
      }
      hit = d2 <= 1.0;
    }
    if (!hit) return;
    // back to the world frame
    const double u = best.x * e.semi_long_m, v = best.y * e.semi_short_m;
    contacts.push_back({ContactKind::kShallow, {}, id, {e.centre.x + u * c - v * sn, e.centre.y + u * sn + v * c}});
  });
  return contacts;
}

}  // namespace asvsim

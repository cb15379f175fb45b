#pragma once
/// \file
/// Small 2-D geometry in the horizontal plane of the world frame (x north,
/// y east, metres): segments, rays, convex polygons and ellipses. Everything
/// here is inline and allocation-free; it is the inner loop of the laser, the
/// sonar and the collision test.

#include <algorithm>
#include <cmath>
#include <limits>
#include <span>

namespace asvsim {

/// A point or vector in the horizontal plane [m] (x north, y east).
struct Vec2 {
  double x = 0.0;
  double y = 0.0;
  friend constexpr Vec2 operator+(Vec2 a, Vec2 b) { return {a.x + b.x, a.y + b.y}; }
  friend constexpr Vec2 operator-(Vec2 a, Vec2 b) { return {a.x - b.x, a.y - b.y}; }
  friend constexpr Vec2 operator*(double s, Vec2 a) { return {s * a.x, s * a.y}; }
  friend constexpr bool operator==(Vec2, Vec2) = default;
};

inline constexpr double dot(Vec2 a, Vec2 b) { return a.x * b.x + a.y * b.y; }
/// z component of the cross product a x b.
inline constexpr double cross(Vec2 a, Vec2 b) { return a.x * b.y - a.y * b.x; }
inline double norm(Vec2 a) { return std::hypot(a.x, a.y); }

/// The point of the segment a-b nearest to p.
inline Vec2 closestOnSegment(Vec2 p, Vec2 a, Vec2 b) {
  const Vec2 e = b - a;
  const double l2 = dot(e, e);
  const double t = l2 > 0.0 ? std::clamp(dot(p - a, e) / l2, 0.0, 1.0) : 0.0;
  return a + t * e;
}

/// A straight edge between two points.
struct Segment {
  Vec2 a;
  Vec2 b;
};

/// Axis-aligned box in the horizontal plane.
struct Box2 {
  double min_x = std::numeric_limits<double>::infinity();
  double min_y = std::numeric_limits<double>::infinity();
  double max_x = -std::numeric_limits<double>::infinity();
  double max_y = -std::numeric_limits<double>::infinity();
  void add(Vec2 p) {
    min_x = std::min(min_x, p.x);
    min_y = std::min(min_y, p.y);
    max_x = std::max(max_x, p.x);
    max_y = std::max(max_y, p.y);
  }
  bool contains(Vec2 p) const { return p.x >= min_x && p.x <= max_x && p.y >= min_y && p.y <= max_y; }
  bool empty() const { return !(min_x <= max_x && min_y <= max_y); }
};

inline constexpr double kNoHit = std::numeric_limits<double>::infinity();

/// Ray o + t d (d need not be unit length) against the segment s: the ray
/// parameter t >= 0 of the crossing, or kNoHit. Parallel (collinear) edges
/// do not count as crossings. The segment includes its start point and
/// excludes its end point, so a ray through a shared vertex of a closed ring
/// counts one crossing, not two.
inline double raySegment(Vec2 o, Vec2 d, const Segment& s) {
  const Vec2 e = s.b - s.a;
  const double den = cross(d, e);
  if (den == 0.0) return kNoHit;
  const Vec2 w = s.a - o;
  const double t = cross(w, e) / den;
  const double u = cross(w, d) / den;
  if (t < 0.0 || u < 0.0 || u >= 1.0) return kNoHit;
  return t;
}

/// Ray o + t d against a convex polygon (vertices in order, either winding):
/// the interval [t_in, t_out] of the infinite line inside the polygon, or
/// false when the line misses it (Cyrus-Beck slab clipping).
inline bool lineConvexPolygon(Vec2 o, Vec2 d, std::span<const Vec2> poly, double& t_in, double& t_out) {
  const std::size_t n = poly.size();
  if (n < 3) return false;
  // orientation of the polygon, so that the inward normal is known
  double area2 = 0.0;
  for (std::size_t i = 0; i < n; ++i) area2 += cross(poly[i], poly[(i + 1) % n]);
  const double sign = area2 >= 0.0 ? 1.0 : -1.0;
  t_in = -std::numeric_limits<double>::infinity();
  t_out = std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i < n; ++i) {
    const Vec2 a = poly[i];
    const Vec2 e = poly[(i + 1) % n] - a;
    // inside means sign * cross(e, p - a) >= 0
    const double num = sign * cross(e, o - a);   // value at t = 0
    const double den = sign * cross(e, d);       // change per unit t
    if (den == 0.0) {
      if (num < 0.0) return false;
      continue;
    }
    const double t = -num / den;
    if (den > 0.0) {
      t_in = std::max(t_in, t);
    } else {
      t_out = std::min(t_out, t);
    }
    if (t_in > t_out) return false;
  }
  return true;
}

/// True when p lies inside (or on) the convex polygon.
inline bool insideConvexPolygon(Vec2 p, std::span<const Vec2> poly) {
  const std::size_t n = poly.size();
  double area2 = 0.0;
  for (std::size_t i = 0; i < n; ++i) area2 += cross(poly[i], poly[(i + 1) % n]);
  const double sign = area2 >= 0.0 ? 1.0 : -1.0;
  for (std::size_t i = 0; i < n; ++i) {
    if (sign * cross(poly[(i + 1) % n] - poly[i], p - poly[i]) < 0.0) return false;
  }
  return true;
}

/// An ellipse: centre, long-axis direction from north (clockwise, toward east),
/// semi-axes along and across that direction [m].
struct Ellipse {
  Vec2 centre;
  double axis_rad = 0.0;
  double semi_long_m = 0.0;
  double semi_short_m = 0.0;
};

/// A line origin o seen from an ellipse: the part of the line-ellipse
/// intersection that does not depend on the direction, for callers that cast
/// many lines from one point (the sonar's sweep).
struct EllipseView {
  double c = 1.0, s = 0.0;   ///< cos and sin of the long axis' direction
  double ou = 0.0, ov = 0.0; ///< o in the ellipse frame, scaled to the unit circle
  double qc = 0.0;           ///< |(ou, ov)|^2 - 1
  double semi_long_m = 1.0, semi_short_m = 1.0;
};

inline EllipseView ellipseView(Vec2 o, const Ellipse& e) {
  EllipseView v;
  v.c = std::cos(e.axis_rad);
  v.s = std::sin(e.axis_rad);
  v.semi_long_m = e.semi_long_m;
  v.semi_short_m = e.semi_short_m;
  // into the ellipse frame: u along the long axis, v across, scaled to the unit circle
  const Vec2 w = o - e.centre;
  v.ou = (w.x * v.c + w.y * v.s) / e.semi_long_m;
  v.ov = (-w.x * v.s + w.y * v.c) / e.semi_short_m;
  v.qc = v.ou * v.ou + v.ov * v.ov - 1.0;
  return v;
}

/// Exact line-ellipse intersection from the view of the line's origin: the
/// interval [t0, t1] of o + t d inside the ellipse, or false.
inline bool lineEllipse(const EllipseView& v, Vec2 d, double& t0, double& t1) {
  const double du = (d.x * v.c + d.y * v.s) / v.semi_long_m;
  const double dv = (-d.x * v.s + d.y * v.c) / v.semi_short_m;
  const double qa = du * du + dv * dv;
  const double qb = v.ou * du + v.ov * dv;  // half of the linear coefficient
  if (qa == 0.0) return false;
  const double disc = qb * qb - qa * v.qc;
  if (disc < 0.0) return false;
  const double root = std::sqrt(disc);
  // numerically stable pair of roots
  const double q = qb >= 0.0 ? -(qb + root) : -(qb - root);
  double ta = q / qa;
  double tb = q != 0.0 ? v.qc / q : -ta;
  if (ta > tb) std::swap(ta, tb);
  t0 = ta;
  t1 = tb;
  return true;
}

/// Exact line-ellipse intersection: the interval [t0, t1] of o + t d inside
/// the ellipse, or false. Works wherever o lies (inside or outside): the
/// caller clips the interval to its beam, which handles beams that start or
/// end inside the shape (thesis 3.3.2.4).
inline bool lineEllipse(Vec2 o, Vec2 d, const Ellipse& e, double& t0, double& t1) {
  return lineEllipse(ellipseView(o, e), d, t0, t1);
}

/// True when p lies inside (or on) the ellipse.
inline bool insideEllipse(Vec2 p, const Ellipse& e) {
  const double c = std::cos(e.axis_rad), s = std::sin(e.axis_rad);
  const Vec2 w = p - e.centre;
  const double u = (w.x * c + w.y * s) / e.semi_long_m;
  const double v = (-w.x * s + w.y * c) / e.semi_short_m;
  return u * u + v * v <= 1.0;
}

}  // namespace asvsim

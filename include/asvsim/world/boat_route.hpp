#pragma once
/// \file
/// A traffic boat's route (issue 17 item 1): waypoints, each with the speed
/// of the leg that ends at it, followed straight from one to the next; at the
/// last one the boat stops or starts again at the first.
///
///     BoatRoute route{{{0, 0, 0}, {100, 0, 2.0}, {100, 50, 1.0}}, false};
///     RouteProgress progress;           // heading for point 1
///     followRoute(route, progress, pose, 10.0);
///
/// Pure geometry: the world's traffic stage calls it for the boats that have
/// a route (BoatDef::route; docs/world.md, "Traffic").

#include <cstddef>
#include <vector>

namespace asvsim {

/// Most waypoints of one route (scenario `world.boats[i].route.points`, add_boat's `route`).
inline constexpr std::size_t kMaxRoutePoints = 1000;

/// One waypoint of a route.
struct RoutePoint {
  double x_m = 0.0;        ///< north [m]
  double y_m = 0.0;        ///< east [m]
  double speed_mps = 0.0;  ///< speed over ground on the leg that ends here [m/s] (unused for the first point)
};

struct BoatRoute {
  std::vector<RoutePoint> points;  ///< at least two; the boat starts at the first
  bool loop = false;               ///< after the last point sail to the first again (its speed: the first point's)
};

/// Where a boat is on its route.
struct RouteProgress {
  std::size_t next = 1;   ///< index of the point the boat is heading for
  bool finished = false;  ///< reached the last point of a route that does not loop
};

/// The pose a route moves.
struct RoutePose {
  double x_m = 0.0, y_m = 0.0;
  double heading_rad = 0.0;  ///< from north, clockwise [rad]: along the current leg
  double speed_mps = 0.0;    ///< the current leg's speed; 0 once finished
};

/// Moves `pose` along `route` for dt_s: toward points[next] at its leg's
/// speed; a waypoint reached within the step is passed and the rest of the
/// step is sailed on the next leg (so arrivals happen at distance / speed,
/// independent of the step; a point within 1e-9 m counts as reached). A finished route holds the pose at the last
/// point with speed 0. A leg of zero length is passed at once; a leg of
/// speed 0 holds the boat where it is.
void followRoute(const BoatRoute& route, RouteProgress& progress, RoutePose& pose, double dt_s);

}  // namespace asvsim

#pragma once
/// \file
/// Missions of the reference navigation: the `moveTo` message of the thesis's
/// moveTo popup (thesis 3.3.2.2) and its validation. docs/navigation.md
/// lists every field with its unit.
///
/// A moveTo commands either waypoint navigation (from the vessel's position
/// when the leg starts to WP2) or follow-line navigation (the line WP1 -> WP2).
/// Its flag says whether it is appended to the waypoint buffer (ADD_WP) or
/// clears the buffer and becomes the current leg (NEW_WP).

#include <functional>
#include <optional>
#include <string>
#include <variant>

#include "asvsim/geo/georef.hpp"

namespace asvsim {

/// How a leg's path is built.
enum class MoveToMode {
  kWaypoint,    ///< from the vessel's position when the leg starts to WP2 (WP1 ignored)
  kFollowLine,  ///< the line WP1 -> WP2
};

/// What happens to the waypoint buffer when a moveTo arrives.
enum class MoveToFlag {
  kAddWp,  ///< ADD_WP: append to the buffer
  kNewWp,  ///< NEW_WP: clear the buffer (and abort the current leg), start this one
};

/// Which velocity the cruise and minimum speeds refer to.
enum class SpeedReference {
  kWater,   ///< surge speed through the water (speed log)
  kGround,  ///< speed over ground (GPS)
};

/// A waypoint: world-frame metres (NED, x north, y east) or WGS84 latitude and
/// longitude. Latitude/longitude is converted to metres once, at the edge,
/// with the scenario's Georef (resolveWaypoint).
using Waypoint = std::variant<PointNed, LatLon>;

/// The navigation parameters of a moveTo (the popup's "user defined values").
struct MoveToParams {
  double cruise_speed_mps = 1.5;  ///< speed along the path [m/s]
  double min_speed_mps = 1.0;     ///< the commanded speed never drops below this before arrival [m/s]
  SpeedReference speed_reference = SpeedReference::kWater;
  /// Maximum commanded yaw rate [rad/s]; 0 keeps the autopilot's own limit
  /// (the thesis chapter 4.3/4.4 runs set "maximum heading speed 0 deg/s").
  double max_yaw_rate_radps = 0.0;
  double tolerance_m = 3.0;  ///< the waypoint is reached inside this radius [m]
  /// Heading the vessel must have when it reaches WP2 [rad]; none: any heading.
  std::optional<double> arrival_heading_rad;
  double arrival_heading_tolerance_rad = 0.17453292519943295;  ///< [rad] (10 deg)
};

/// The accepted ranges of the moveTo parameters where they enter the
/// simulator (scenario files, the native protocol): both use these.
inline constexpr double kMoveToMaxSpeedMps = 10.0;              ///< cruise in (0, max], min in [0, max]
inline constexpr double kMoveToMaxYawRateDps = 180.0;           ///< [0, max]
inline constexpr double kMoveToMaxToleranceM = 1e4;             ///< (0, max]
inline constexpr double kMoveToMaxHeadingToleranceDeg = 180.0;  ///< [0, max]

/// The moveTo message.
struct MoveTo {
  MoveToMode mode = MoveToMode::kWaypoint;
  MoveToFlag flag = MoveToFlag::kAddWp;
  Waypoint wp1 = PointNed{};  ///< start of the line (kFollowLine only)
  Waypoint wp2 = PointNed{};  ///< the goal
  /// User-defined parameters; none: the navigation's defaults
  /// (NavigationParams::defaults), the popup's "default values" button.
  std::optional<MoveToParams> params;
};

/// A predicate that tells water from land at a world-frame point [m]:
/// true where a vessel may go. The core has no land model of its own; the
/// world (map, shallows) provides one. An empty function accepts every point.
using IsWater = std::function<bool(double x_m, double y_m)>;

/// Checks a moveTo. Returns an empty string when it is valid, else a message
/// naming the field, what was expected and what was found, e.g.
/// "moveTo.params.min_speed_mps: expected <= cruise_speed_mps (1.5), found 2".
/// Checks: finite numbers; cruise speed > 0; 0 <= min speed <= cruise speed;
/// max yaw rate >= 0; tolerance >= 0; heading tolerance in [0, pi];
/// latitude in [-90, 90] and longitude in [-180, 180]; for follow-line, WP1 and
/// WP2 apart; the waypoints used (WP2, and WP1 in follow-line mode) on water
/// according to `is_water`. Latitude/longitude waypoints are checked against
/// `is_water` only when `georef` is given (to convert them).
std::string validateMoveTo(const MoveTo& m, const IsWater& is_water = {}, const Georef* georef = nullptr);

/// As validateMoveTo, but throws std::invalid_argument with the message.
void requireValidMoveTo(const MoveTo& m, const IsWater& is_water = {}, const Georef* georef = nullptr);

/// A waypoint in world-frame metres; latitude/longitude needs `georef`
/// (std::invalid_argument without it).
PointNed resolveWaypoint(const Waypoint& wp, const Georef* georef);

}  // namespace asvsim

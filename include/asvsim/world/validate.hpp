#pragma once
/// \file
/// The one validator of boat and shallow definitions, used by the scenario
/// loader (`world.boats`, `world.shallows`), the run-time world edits
/// (add_boat, move_boat, add_shallow, ...) and World itself. The limits are
/// one table per kind (kBoatLimits, kShallowLimits); an error names the field
/// as scenario files and the protocol spell it, what was expected and what
/// was found.

#include <optional>
#include <string>
#include <string_view>

#include "asvsim/world/land_map.hpp"
#include "asvsim/world/world.hpp"

namespace asvsim {

// boats and shallows (scenario `world.boats` / `world.shallows`, service add_boat / add_shallow)
inline constexpr double kMaxPositionM = 1e7;          ///< |x_m|, |y_m| limit of a position [m]
inline constexpr double kMaxBoatSpeedMps = 30.0;      ///< boat speed over ground [0, 30] [m/s]
inline constexpr double kMaxBoatLengthM = 400.0;      ///< boat length (0, 400] [m]
inline constexpr double kMaxBoatWidthM = 100.0;       ///< boat width (0, 100] [m]
inline constexpr double kMaxBoatHeightM = 100.0;      ///< boat freeboard [0, 100] [m]
inline constexpr double kMaxBoatDraftM = 30.0;        ///< boat draft [0, 30] [m]
inline constexpr double kMaxShallowSizeM = 1e4;       ///< shallow length and width (0, 1e4] [m]
inline constexpr double kMaxShallowDepthM = 11000.0;  ///< shallow top depth [0, 11000] [m]

/// The range of one number of a definition: [lo, hi], or (lo, hi] when lo_open.
template <class Def>
struct DefLimit {
  const char* field;  ///< as in scenario files and on the wire
  double Def::*value;
  double lo, hi;
  bool lo_open = false;
  /// The lower bound is what the geometry needs (World checks it); the rest
  /// are the scenario's ranges.
  bool shape = false;
};

/// A boat's numbers, in the order they are checked (after x_m, y_m and the heading).
inline constexpr DefLimit<BoatDef> kBoatLimits[] = {
    {"x_m", &BoatDef::x_m, -kMaxPositionM, kMaxPositionM},
    {"y_m", &BoatDef::y_m, -kMaxPositionM, kMaxPositionM},
    {"speed_mps", &BoatDef::speed_mps, 0.0, kMaxBoatSpeedMps},
    {"length_m", &BoatDef::length_m, 0.0, kMaxBoatLengthM, true, true},
    {"width_m", &BoatDef::width_m, 0.0, kMaxBoatWidthM, true, true},
    {"height_m", &BoatDef::height_m, 0.0, kMaxBoatHeightM, false, true},
    {"draft_m", &BoatDef::draft_m, 0.0, kMaxBoatDraftM, false, true},
};
/// A shallow's numbers, in the order they are checked (width_m <= length_m after width_m).
inline constexpr DefLimit<ShallowDef> kShallowLimits[] = {
    {"x_m", &ShallowDef::x_m, -kMaxPositionM, kMaxPositionM},
    {"y_m", &ShallowDef::y_m, -kMaxPositionM, kMaxPositionM},
    {"length_m", &ShallowDef::length_m, 0.0, kMaxShallowSizeM, true, true},
    {"width_m", &ShallowDef::width_m, 0.0, kMaxShallowSizeM, true, true},
    {"depth_m", &ShallowDef::depth_m, 0.0, kMaxShallowDepthM, false, true},
};

/// The row of `field`; nullptr when there is none.
const DefLimit<BoatDef>* boatLimit(std::string_view field);
const DefLimit<ShallowDef>* shallowLimit(std::string_view field);

/// What is wrong with a definition: the field and a message with what was
/// expected and what was found.
struct DefError {
  std::string field;
  std::string message;
};

/// How much a validation checks.
enum class DefRules {
  kScenario,  ///< every range of the tables, width_m <= length_m for a shallow, a boat not on land
  kShape,     ///< only what the geometry needs (the shape rows' lower bounds): World's own check
};

/// Checks a boat definition. `map`: when given (kScenario), the boat (and
/// each point of its route) must not be on its land. A route needs 2 to
/// kMaxRoutePoints points (kShape: at least 2, speeds >= 0), positions in
/// range and the speed of every leg sailed in (0, kMaxBoatSpeedMps]: each
/// point's after the first, and the first's too when the route loops. Route
/// fields are named as the scenario spells them (`route.points.2.speed_mps`).
std::optional<DefError> validateBoatDef(const BoatDef& d, const LandMap* map, DefRules rules = DefRules::kScenario);
inline std::optional<DefError> validateBoatDef(const BoatDef& d, const LandMap& map) { return validateBoatDef(d, &map); }
/// Checks a shallow definition.
std::optional<DefError> validateShallowDef(const ShallowDef& d, DefRules rules = DefRules::kScenario);

}  // namespace asvsim

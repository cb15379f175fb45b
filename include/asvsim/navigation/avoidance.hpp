#pragma once
/// \file
/// The reference collision avoidance of the navigation (docs/navigation.md,
/// "Avoidance"): a pure, deterministic choice among sampled course and speed
/// candidates, each scored by its predicted closest approach to every hazard
/// against a safety radius, its deviation from the desired course and speed,
/// and COLREGS rule costs (rules 13-17: head-on and give-way alter to
/// starboard and do not cross ahead; stand-on holds course and speed until
/// the rule-17 range, then never turns to port for a vessel on its port
/// side). In the manner of simulation-based MPC (Johansen, Perez and
/// Cristofaro 2016, docs/references.md) with straight-line predictions.
///
/// Hazards come only from the vessel's own sensors: moving ones from the AIS
/// targets (dead-reckoned from their report), static ones from the laser's
/// returns (coast, shallows' and boats' hulls seen as points). The
/// simulator's ground truth is never read.

#include <cstddef>
#include <limits>
#include <vector>

#include "asvsim/core/units.hpp"
#include "asvsim/sensors/sensor_view.hpp"

namespace asvsim {

/// Parameters (scenario `control.navigation.avoidance`, docs/scenarios.md).
struct AvoidanceParams {
  bool enabled = false;                          ///< off: the navigation ignores its sensors (the seed's behaviour)
  double safety_radius_m = 15.0;                 ///< least CPA to a moving target, plus half its length [m]
  double static_radius_m = 6.0;                  ///< least distance to a laser return [m]
  double horizon_s = 60.0;                       ///< prediction horizon [s]
  double urgency_time_s = 10.0;                  ///< a violation that begins t ahead weighs T_u / (t + T_u) [s]
  double max_course_change_rad = degToRad(90.0); ///< candidates chi_d +- this [rad]
  double course_step_rad = degToRad(5.0);        ///< between candidates [rad]
  double rule17_range_m = 50.0;                  ///< a stand-on vessel holds course and speed beyond this range [m]
  double head_on_deg = 15.0;                     ///< head-on: target within this of the bow, courses within this of reciprocal [deg]
  double laser_beam_step_deg = 1.0;              ///< laser returns used every this many degrees [deg]
  // cost weights (dimensionless)
  double w_collision = 10.0;  ///< a candidate whose CPA is inside the radius
  double w_course = 1.0;      ///< (delta / max_course_change)^2
  double w_speed = 0.6;       ///< 1 - speed factor
  double w_rule = 5.0;        ///< a port turn when rule 14/15/17(c) wants starboard; crossing ahead of a stand-on vessel; a stand-on vessel that manoeuvres early
  double w_change = 0.2;      ///< |course - previous course| / max_course_change while avoiding (against chattering)
};

/// A hazard in the world frame, now.
struct AvoidanceHazard {
  double x_m = 0.0, y_m = 0.0;      ///< position now [m]
  double vn_mps = 0.0, ve_mps = 0.0;///< velocity over ground [m/s] (0 for a static point)
  double radius_m = 0.0;            ///< least allowed distance [m]
  bool moving = false;              ///< a vessel (rules apply), else a static point
};

/// What the avoidance decides on.
struct AvoidanceSituation {
  double x_m = 0.0, y_m = 0.0;      ///< own position [m]
  double heading_rad = 0.0;         ///< own heading [rad]
  double course_d_rad = 0.0;        ///< desired course from the guidance [rad]
  double speed_d_mps = 0.0;         ///< desired speed from the guidance [m/s]
  std::vector<AvoidanceHazard> hazards;
};

/// The chosen manoeuvre.
struct AvoidanceDecision {
  double course_offset_rad = 0.0;  ///< delta: add to the desired course (and heading) [rad], > 0 to starboard
  double speed_factor = 1.0;       ///< multiply the desired speed by this
  double cost = 0.0;               ///< of the chosen candidate
  double nominal_cost = 0.0;       ///< of holding the desired course and speed
  std::size_t threats = 0;         ///< hazards the nominal candidate passes inside their radius
};

/// Speed factors tried with every course: full, half, quarter.
inline constexpr double kAvoidanceSpeedFactors[] = {1.0, 0.5, 0.25};

/// Picks the candidate of least cost (ties: the first in the order delta =
/// 0, +step, -step, +2 step, ..., speed factors in their order). When the
/// desired course and speed pass every hazard outside its radius (no
/// threat), that is the choice and nothing else is scored.
/// `previous_course_rad` is the course chosen in the previous period while
/// avoiding (NaN: none), against which w_change counts.
AvoidanceDecision chooseManoeuvre(const AvoidanceParams& p, const AvoidanceSituation& s,
                                  double previous_course_rad = std::numeric_limits<double>::quiet_NaN());

/// The hazards the vessel's sensors show at t_s: each AIS target
/// dead-reckoned from its report to t_s (radius safety_radius_m + length/2),
/// and the laser's returns (beams with a range below the maximum, one every
/// laser_beam_step_deg), placed from the vessel's pose now.
std::vector<AvoidanceHazard> hazardsFromSensors(const AvoidanceParams& p, const SensorView& view, double t_s,
                                                double x_m, double y_m, double heading_rad);

}  // namespace asvsim

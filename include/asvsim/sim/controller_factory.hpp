#pragma once
/// \file
/// The one place a vessel's controller is made: from its scenario
/// `control:` block (ControlConfig), and the reference navigation that takes
/// a vessel over at run time when the scenario steers it another way (a
/// GUI's or a client's moveTo, the service's --nav internal) or runs in its
/// own process (asvsim-nav). Every caller (the runner, the service, the GUI,
/// asvsim-nav) gets the same construction, so the same numbers, and the same
/// land check: a run-time moveTo's waypoint must
/// lie on water of the model's map, as the scenario loader requires of a
/// mission (docs/navigation.md).
///
/// It sits in sim/ rather than navigation/ because it reads the scenario's
/// ControlConfig, and the scenario already includes navigation.

#include <memory>
#include <vector>

#include "asvsim/control/autopilot.hpp"
#include "asvsim/navigation/mission.hpp"
#include "asvsim/navigation/navigation_controller.hpp"
#include "asvsim/scenario/scenario.hpp"
#include "asvsim/sim/simulation.hpp"

namespace asvsim {

/// The land check of a model: true where its map has water. Holds the map,
/// so a controller that keeps it outlives nothing it points at.
IsWater waterOf(const SimModel& model);

/// The controller a vessel's ControlConfig asks for: the autopilot, the
/// reference navigation (its mission, the model's georeference and land
/// check) or direct commands.
std::unique_ptr<Controller> makeController(const ControlConfig& config, const SimModel& model);

/// The reference navigation of a vessel: its configured navigation
/// parameters and gains, `mission` applied at t = 0, the model's
/// georeference and land check. With no mission it is the navigation that
/// takes a vessel over at run time (moveTos arrive with send()). Throws
/// std::invalid_argument for a moveTo of the mission that is invalid (a
/// waypoint on land).
std::unique_ptr<NavigationController> makeNavigation(const ControlConfig& config, const SimModel& model,
                                                     const std::vector<MoveTo>& mission = {});

}  // namespace asvsim

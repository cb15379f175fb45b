#include "asvsim/sim/controller_factory.hpp"

#include <utility>
#include <vector>

namespace asvsim {

IsWater waterOf(const SimModel& model) {
  // the shared map by value: a cloned controller keeps it alive
  return [map = model.map](double x_m, double y_m) { return !map->isLand({x_m, y_m}); };
}

std::unique_ptr<Controller> makeController(const ControlConfig& config, const SimModel& model) {
  switch (config.mode) {
    case ControlConfig::Mode::kAutopilot:
      return std::make_unique<AutopilotController>(config.gains, config.setpoints);
    case ControlConfig::Mode::kNavigation:
      return makeNavigation(config, model, config.mission);
    case ControlConfig::Mode::kDirect:
      break;
  }
  return std::make_unique<DirectController>(config.direct);
}

std::unique_ptr<NavigationController> makeNavigation(const ControlConfig& config, const SimModel& model,
                                                     const std::vector<MoveTo>& mission) {
  return std::make_unique<NavigationController>(config.navigation, config.gains, mission, model.georef, waterOf(model));
}

}  // namespace asvsim

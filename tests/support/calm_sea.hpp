#pragma once
// Test scenarios built as structs: a calm sea (manual zero current and wind,
// no waves) with one default vessel, which each test then adjusts.

#include "asvsim/scenario/scenario.hpp"

namespace asvsim::test {

inline Scenario calmSea(double duration_s, const char* name = "test") {
  Scenario sc;
  sc.name = name;
  sc.duration_s = duration_s;
  sc.environment.current.manual = true;
  sc.environment.wind.manual = true;
  sc.environment.waves.mode = WaveParams::Mode::kOff;
  sc.vessels.emplace_back();
  return sc;
}

/// Makes the vessel the Otter (fossen3dof) with its published rpm limits,
/// propeller lag and differential steering, as the scenario loader's otter preset.
inline void useOtter(VesselConfig& v) {
  v.params.dynamics = Fossen3DofParams{};
  v.params.actuators.rpm_max = kOtterRpmMax;
  v.params.actuators.rpm_min = kOtterRpmMin;
  v.params.actuators.dynamic = true;
  v.control.gains.steering = SteeringMode::kDifferential;
}

}  // namespace asvsim::test

#pragma once
/// \file
/// World edits at run time: a user (GUI, service client) switches the current,
/// the wind or the waves between automatic and manual and sets the manual
/// values. An edit changes the model's environment parameters (the one
/// documented exception to "parameters are fixed for a run") and, where the
/// automatic field has no arrows yet, seeds them in the state.
///
/// The limits below are the scenario's ranges (DESIGN.md section 10, the
/// seed's Simulink integrator limits: wind 0..30 kn); the scenario loader and
/// every wire codec check against the same constants, so a value that loads
/// from a file is accepted as an edit and the reverse.

#include <optional>
#include <string>

#include "asvsim/sim/simulation.hpp"

namespace asvsim {

inline constexpr double kMaxCurrentSpeedKn = 10.0;  ///< manual current speed limit [kn]
inline constexpr double kMaxWindSpeedKn = 30.0;     ///< manual wind speed limit [kn] (seed 3.2.2)
inline constexpr double kMaxWaveAmplitudeM = 10.0;  ///< manual wave amplitude limit [m]
inline constexpr double kMaxWavePeriodS = 30.0;     ///< manual wave period limit [s]
inline constexpr double kMaxWaveLengthM = 1000.0;   ///< manual wave length limit [m]

/// Edit of a current or wind field. Unset values keep the field's present
/// manual value. Directions are the scenario's: currents toward, winds from.
struct FieldEdit {
  bool manual = true;                    ///< false: back to the automatic (random-walk) field
  std::optional<double> speed_kn;        ///< manual speed [kn]
  std::optional<double> direction_deg;   ///< current: toward [deg]; wind: from [deg]
};

/// Edit of the wave system.
struct WaveEdit {
  WaveParams::Mode mode = WaveParams::Mode::kManual;
  std::optional<double> amplitude_m;
  std::optional<double> period_s;
  std::optional<double> length_m;       ///< unset with a period: from the dispersion relation (Hunt)
  std::optional<double> toward_deg;
};

/// What is wrong with an edit: the field (as spelled in scenario files and on
/// the wire) and a message with the expected range and the value found.
struct WorldEditError {
  std::string field;
  std::string message;
};

/// Checks an edit against the scenario's ranges; nothing is changed.
std::optional<WorldEditError> validateCurrentEdit(const FieldEdit& e);
std::optional<WorldEditError> validateWindEdit(const FieldEdit& e);
std::optional<WorldEditError> validateWaveEdit(const WaveEdit& e);

/// Validates and applies an edit; on error nothing is changed.
std::optional<WorldEditError> applyCurrentEdit(SimModel& model, SimState& state, const FieldEdit& e);
std::optional<WorldEditError> applyWindEdit(SimModel& model, SimState& state, const FieldEdit& e);
std::optional<WorldEditError> applyWaveEdit(SimModel& model, SimState& state, const WaveEdit& e);

}  // namespace asvsim

#pragma once
/// \file
/// The ranges of the environment's manual values: the scenario file's
/// (docs/scenarios.md) and the run-time edits' (sim/world_edit.hpp) read the
/// same constants, so a value that loads from a file is accepted as an edit
/// and the reverse.

namespace asvsim {

inline constexpr double kMaxCurrentSpeedKn = 4.0;   ///< current speed limit [kn]
inline constexpr double kMaxWindSpeedKn = 30.0;     ///< wind speed limit [kn] (the thesis's integrator limit, 3.2.2)
inline constexpr double kMaxWaveAmplitudeM = 20.0;  ///< wave amplitude limit [m]
inline constexpr double kMaxWavePeriodS = 60.0;     ///< wave period limit [s]
inline constexpr double kMaxWaveLengthM = 5000.0;   ///< wave length limit [m]

}  // namespace asvsim

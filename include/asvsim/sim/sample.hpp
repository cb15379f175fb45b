#pragma once
/// \file
/// What a run reports for each vessel each control period: the Sample (the
/// thesis's Properties panel plus the environment at the vessel), computed
/// from the model and state by makeSample(), and the steady-state means over
/// a window of samples.

#include <cstdint>
#include <string>
#include <vector>

#include "asvsim/sim/simulation.hpp"

namespace asvsim {

/// One row of the time series: what the thesis's Properties panel shows, plus
/// the environment at the vessel. Units at the edge: degrees, rpm.
struct Sample {
  double t_s = 0.0;
  double x_m = 0.0, y_m = 0.0;
  double lat_deg = 0.0, lon_deg = 0.0;
  double heading_deg = 0.0;   ///< [0, 360)
  double course_deg = 0.0;    ///< course over ground [0, 360)
  double sog_mps = 0.0;       ///< speed over ground
  double u_mps = 0.0, v_mps = 0.0;  ///< through the water
  double r_dps = 0.0, rdot_dps2 = 0.0;
  double nl_rpm = 0.0, nr_rpm = 0.0;
  double rudder_deg = 0.0;
  double uflow_mps = 0.0;
  double pitch_deg = 0.0, roll_deg = 0.0;
  double current_speed_mps = 0.0, current_toward_deg = 0.0;
  double wind_speed_mps = 0.0, wind_from_deg = 0.0;
  double wave_amplitude_m = 0.0, wave_period_s = 0.0, wave_length_m = 0.0;
};

/// Column names of Sample, in order (the CSV header).
const std::vector<std::string>& sampleColumns();
/// The Sample's values in the order of sampleColumns().
std::vector<double> sampleValues(const Sample& s);

/// Means over a window of samples; angles are circular means in [0, 360).
struct SteadyStats {
  double heading_deg = 0.0, course_deg = 0.0, sog_mps = 0.0, u_mps = 0.0, v_mps = 0.0, r_dps = 0.0;
  double x_m = 0.0, y_m = 0.0;
  double rudder_deg = 0.0, nl_rpm = 0.0, nr_rpm = 0.0;
  double pitch_deg = 0.0, roll_deg = 0.0;
  double wave_amplitude_m = 0.0, wave_period_s = 0.0, wave_length_m = 0.0;
  double from_s = 0.0, to_s = 0.0;  ///< the window
  std::uint64_t samples = 0;
};

/// The sample of one vessel at the state's time: positions and velocities
/// from the state, lat/lon through the model's georeference, the current and
/// wind fields interpolated at the vessel.
Sample makeSample(const SimModel& model, const SimState& state, std::size_t vessel);

/// Incremental window statistics over samples (for `steady`).
class SteadyAccumulator {
 public:
  void add(const Sample& s);
  SteadyStats result() const;

 private:
  struct Circ {
    double s = 0.0, c = 0.0;
  };
  std::uint64_t n_ = 0;
  Circ heading_, course_;
  double sum_[14] = {};
  double from_s_ = 0.0, to_s_ = 0.0;
};

}  // namespace asvsim

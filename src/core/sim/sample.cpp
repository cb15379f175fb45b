#include "asvsim/sim/sample.hpp"

#include <cmath>

#include "asvsim/core/units.hpp"

namespace asvsim {
namespace {

double circularMeanDeg(double s, double c) {
  if (s == 0.0 && c == 0.0) return 0.0;
  return wrap360(radToDeg(std::atan2(s, c)));
}

}  // namespace

const std::vector<std::string>& sampleColumns() {
  static const std::vector<std::string> columns = {
      "t_s",          "x_m",          "y_m",        "lat_deg",           "lon_deg",
      "heading_deg",  "course_deg",   "sog_mps",    "u_mps",             "v_mps",
      "r_dps",        "rdot_dps2",    "nl_rpm",     "nr_rpm",            "rudder_deg",
      "uflow_mps",    "pitch_deg",    "roll_deg",   "current_speed_mps", "current_toward_deg",
      "wind_speed_mps", "wind_from_deg", "wave_amplitude_m", "wave_period_s", "wave_length_m"};
  return columns;
}

std::vector<double> sampleValues(const Sample& s) {
  return {s.t_s,          s.x_m,          s.y_m,        s.lat_deg,           s.lon_deg,
          s.heading_deg,  s.course_deg,   s.sog_mps,    s.u_mps,             s.v_mps,
          s.r_dps,        s.rdot_dps2,    s.nl_rpm,     s.nr_rpm,            s.rudder_deg,
          s.uflow_mps,    s.pitch_deg,    s.roll_deg,   s.current_speed_mps, s.current_toward_deg,
          s.wind_speed_mps, s.wind_from_deg, s.wave_amplitude_m, s.wave_period_s, s.wave_length_m};
}

Sample makeSample(const SimModel& model, const SimState& state, std::size_t vessel) {
  const VesselState& s = state.vessels[vessel];
  Sample o;
  o.t_s = nsToSeconds(state.t_ns);
  o.x_m = s.x_m;
  o.y_m = s.y_m;
  const LatLon ll = model.georef.toLatLon({s.x_m, s.y_m});
  o.lat_deg = ll.lat_deg;
  o.lon_deg = ll.lon_deg;
  o.heading_deg = wrap360(radToDeg(s.psi_rad));
  o.sog_mps = std::hypot(s.vn_mps, s.ve_mps);
  o.course_deg = radToDeg(courseOf(s.vn_mps, s.ve_mps));
  o.u_mps = s.nu_r.u;
  o.v_mps = s.nu_r.v;
  o.r_dps = radToDeg(s.nu_r.r);
  o.rdot_dps2 = radToDeg(s.nu_r_dot.r);
  o.nl_rpm = s.actuators.nL_rpm;
  o.nr_rpm = s.actuators.nR_rpm;
  o.rudder_deg = radToDeg(s.actuators.rudder_rad);
  o.uflow_mps = s.uflow_mps;
  o.pitch_deg = radToDeg(s.pitch_rad);
  o.roll_deg = radToDeg(s.roll_rad);
  const VelocityNed c = currentAt(model, state, s.x_m, s.y_m);
  o.current_speed_mps = std::hypot(c.vn_mps, c.ve_mps);
  o.current_toward_deg = radToDeg(courseOf(c.vn_mps, c.ve_mps));
  const VelocityNed w = windAt(model, state, s.x_m, s.y_m);
  o.wind_speed_mps = std::hypot(w.vn_mps, w.ve_mps);
  o.wind_from_deg = o.wind_speed_mps > 0.0 ? wrap360(radToDeg(courseOf(w.vn_mps, w.ve_mps)) + 180.0) : 0.0;
  const WaveState& wv = state.environment.waves;
  o.wave_amplitude_m = wv.amplitude_m;
  o.wave_period_s = wv.period_s;
  o.wave_length_m = wv.length_m;
  return o;
}

void SteadyAccumulator::add(const Sample& s) {
  if (n_ == 0) from_s_ = s.t_s;
  to_s_ = s.t_s;
  ++n_;
  heading_.s += std::sin(degToRad(s.heading_deg));
  heading_.c += std::cos(degToRad(s.heading_deg));
  course_.s += std::sin(degToRad(s.course_deg));
  course_.c += std::cos(degToRad(s.course_deg));
  const double v[14] = {s.sog_mps,    s.u_mps,  s.v_mps,     s.r_dps,     s.x_m,       s.y_m,           s.rudder_deg,
                        s.nl_rpm,     s.nr_rpm, s.pitch_deg, s.roll_deg, s.wave_amplitude_m, s.wave_period_s, s.wave_length_m};
  for (int i = 0; i < 14; ++i) sum_[i] += v[i];
}

SteadyStats SteadyAccumulator::result() const {
  SteadyStats r;
  r.samples = n_;
  r.from_s = from_s_;
  r.to_s = to_s_;
  if (n_ == 0) return r;
  const double k = 1.0 / static_cast<double>(n_);
  r.heading_deg = circularMeanDeg(heading_.s, heading_.c);
  r.course_deg = circularMeanDeg(course_.s, course_.c);
  double* out[14] = {&r.sog_mps,    &r.u_mps,  &r.v_mps,     &r.r_dps,     &r.x_m,       &r.y_m,           &r.rudder_deg,
                     &r.nl_rpm,     &r.nr_rpm, &r.pitch_deg, &r.roll_deg, &r.wave_amplitude_m, &r.wave_period_s, &r.wave_length_m};
  for (int i = 0; i < 14; ++i) *out[i] = sum_[i] * k;
  return r;
}

}  // namespace asvsim

#include "asvsim/control/autopilot.hpp"

#include <algorithm>
#include <cmath>

#include "asvsim/core/units.hpp"

namespace asvsim {
namespace {

// integrate only while the output is inside its limits, or when the error
// drives it back inside (conditional integration: no wind-up)
void integrateConditionally(double& integral, double error, double dt, double output, double lo, double hi) {
  const bool saturated_high = output >= hi && error > 0.0;
  const bool saturated_low = output <= lo && error < 0.0;
  if (!saturated_high && !saturated_low) integral += error * dt;
}

}  // namespace

ActuatorCommand autopilotStep(const AutopilotParams& g, const AutopilotSetpoint& sp, const ControllerInput& in,
                              AutopilotState& st) {
  const VesselParams& p = *in.params;
  const VesselState& s = *in.state;
  const ActuatorParams& lim = p.actuators;

  // speed: feed-forward from the model's steady map, cached per set-point (a bisection is not cheap)
  if (!st.feedforward_valid || st.feedforward_speed_mps != sp.speed_mps) {
    st.feedforward_rpm = sp.speed_mps == 0.0 ? 0.0 : rpmForSurgeSpeed(p.dynamics, lim, sp.speed_mps);
    st.feedforward_speed_mps = sp.speed_mps;
    st.feedforward_valid = true;
  }
  const double measured = sp.speed_over_ground ? std::hypot(s.vn_mps, s.ve_mps) : s.nu_r.u;
  const double e_u = sp.speed_mps - measured;
  double n = st.feedforward_rpm + g.speed_kp * e_u + g.speed_ki * st.speed_integral;
  const double n_sat = std::clamp(n, lim.rpm_min, lim.rpm_max);
  integrateConditionally(st.speed_integral, e_u, in.dt_s, n, lim.rpm_min, lim.rpm_max);
  n = n_sat;
  if (sp.speed_mps == 0.0) {  // stop means stop: no integral creep at rest
    n = 0.0;
    st.speed_integral = 0.0;
  }

  // heading: outer P loop to a yaw-rate demand, inner PI loop to a steering demand in [-1, 1]
  const double e_psi = wrapPi(sp.heading_rad - s.psi_rad);
  const double r_d = std::clamp(g.heading_k * e_psi, -g.max_yaw_rate_radps, g.max_yaw_rate_radps);
  const double e_r = r_d - s.nu_r.r;
  const double steer_raw = g.yaw_rate_kp * e_r + g.yaw_rate_ki * st.yaw_rate_integral;
  integrateConditionally(st.yaw_rate_integral, e_r, in.dt_s, steer_raw, -1.0, 1.0);
  const double steer = std::clamp(steer_raw, -1.0, 1.0);

  ActuatorCommand cmd;
  cmd.nL_rpm = n;
  cmd.nR_rpm = n;
  if (g.steering == SteeringMode::kRudder || g.steering == SteeringMode::kBoth) cmd.rudder_rad = steer * lim.rudder_max_rad;
  if (g.steering == SteeringMode::kDifferential || g.steering == SteeringMode::kBoth) {
    // a stronger left propeller turns to starboard
    cmd.nL_rpm = n + steer * g.differential_rpm;
    cmd.nR_rpm = n - steer * g.differential_rpm;
  }
  return clampCommand(lim, cmd);
}

AutopilotController::AutopilotController(AutopilotParams gains, std::vector<TimedSetpoint> schedule)
    : gains_(gains), schedule_(std::move(schedule)) {
  if (!schedule_.empty() && schedule_.front().t_s <= 0.0) {
    current_ = schedule_.front().setpoint;
    next_ = 1;
  }
}

ActuatorCommand AutopilotController::update(const ControllerInput& in) {
  while (next_ < schedule_.size() && schedule_[next_].t_s <= in.t_s + 1e-9) current_ = schedule_[next_++].setpoint;
  return autopilotStep(gains_, current_, in, state_);
}

std::unique_ptr<Controller> AutopilotController::clone() const { return std::make_unique<AutopilotController>(*this); }

DirectController::DirectController(std::vector<TimedCommand> schedule) : schedule_(std::move(schedule)) {}

ActuatorCommand DirectController::update(const ControllerInput& in) {
  while (next_ < schedule_.size() && schedule_[next_].t_s <= in.t_s + 1e-9) current_ = schedule_[next_++].command;
  return clampCommand(in.params->actuators, current_);
}

std::unique_ptr<Controller> DirectController::clone() const { return std::make_unique<DirectController>(*this); }

}  // namespace asvsim

#pragma once
/// \file
/// Vessel-side controllers: the interface any controller implements, direct
/// actuator commands, and the speed and heading autopilots (seed chapter
/// 4.1/4.2). The waypoint navigation (navigation/) plugs in through the same
/// Controller interface.

#include <memory>
#include <vector>

#include "asvsim/environment/environment.hpp"
#include "asvsim/vessel/vessel.hpp"

namespace asvsim {

struct SensorView;  // sensors/sensor_view.hpp

/// What a controller sees each control period: the vessel's state estimate
/// and, optionally, its own sensors' latest readings (plain data, so a
/// controller in another process receives the same thing).
struct ControllerInput {
  double t_s = 0.0;              ///< simulated time [s]
  double dt_s = 0.05;            ///< control period [s]
  const VesselParams* params = nullptr;  ///< the vessel's limits and model (never null when called)
  const VesselState* state = nullptr;    ///< the vessel's state (never null when called)
  const SensorView* sensors = nullptr;   ///< laser scan and AIS targets; null: none given
};

/// A controller turns the vessel state into actuator commands once per control period.
class Controller {
 public:
  virtual ~Controller() = default;
  virtual ActuatorCommand update(const ControllerInput& in) = 0;
  /// A fresh copy with the same internal state (batch runs, resets).
  virtual std::unique_ptr<Controller> clone() const = 0;
};

/// Where the heading autopilot's turning moment comes from.
enum class SteeringMode {
  kRudder,        ///< rudder only (the thesis's HydroNet: two rudders on one motor)
  kDifferential,  ///< differential propeller thrust only (Otter-style)
  kBoth,          ///< rudder and differential thrust together
};

/// Gains of the decoupled speed and heading autopilots.
///
/// Speed: PI on the surge-speed error with feed-forward from the model's steady
/// speed/rpm map, n = n_ff(u_d) + kp e + ki int(e).
/// Heading: a cascade. The outer loop turns the heading error into a desired
/// yaw rate r_d = sat(k_heading * e_psi, max_yaw_rate); the inner PI loop turns
/// the yaw-rate error into a normalised steering demand s in [-1, 1], which
/// becomes rudder = s * rudder_max and/or dn = s * differential_rpm.
/// Both integrators use conditional integration (no wind-up at saturation).
struct AutopilotParams {
  double speed_kp = 300.0;            ///< [rpm/(m/s)]
  double speed_ki = 150.0;            ///< [rpm/(m s^-1 s)]
  double heading_k = 0.8;             ///< outer loop [1/s]: r_d = k * e_psi
  double max_yaw_rate_radps = 0.2618; ///< |r_d| limit [rad/s] (15 deg/s)
  double yaw_rate_kp = 4.0;           ///< inner loop [1/(rad/s)]
  double yaw_rate_ki = 2.0;           ///< inner loop [1/rad]
  SteeringMode steering = SteeringMode::kRudder;
  double differential_rpm = 300.0;    ///< dn at |s| = 1 [rpm] (kDifferential / kBoth)
};

/// Set-points of the autopilots.
struct AutopilotSetpoint {
  double heading_rad = 0.0;       ///< desired heading [rad]
  double speed_mps = 0.0;         ///< desired surge speed [m/s]
  bool speed_over_ground = false; ///< true: hold speed over ground, else through the water
};

/// Internal state of the autopilots (integrators).
struct AutopilotState {
  double speed_integral = 0.0;        ///< integral of the speed error [m]
  double yaw_rate_integral = 0.0;     ///< integral of the yaw-rate error [rad]
  bool feedforward_valid = false;     ///< the cached feed-forward matches feedforward_speed_mps
  double feedforward_speed_mps = 0.0; ///< set-point the cached feed-forward was computed for [m/s]
  double feedforward_rpm = 0.0;       ///< steady rpm for that set-point [rpm]
};

/// One control period of the speed and heading autopilots.
ActuatorCommand autopilotStep(const AutopilotParams& gains, const AutopilotSetpoint& sp,
                              const ControllerInput& in, AutopilotState& s);

/// A set-point that takes effect at a time (a scenario's schedule).
struct TimedSetpoint {
  double t_s = 0.0;
  AutopilotSetpoint setpoint;
};

/// Heading/speed autopilot following a time schedule of set-points.
class AutopilotController final : public Controller {
 public:
  AutopilotController(AutopilotParams gains, std::vector<TimedSetpoint> schedule);
  ActuatorCommand update(const ControllerInput& in) override;
  std::unique_ptr<Controller> clone() const override;
  const AutopilotSetpoint& setpoint() const { return current_; }
  void setSetpoint(const AutopilotSetpoint& sp) { current_ = sp; }

 private:
  AutopilotParams gains_;
  std::vector<TimedSetpoint> schedule_;
  std::size_t next_ = 0;
  AutopilotSetpoint current_;
  AutopilotState state_;
};

/// A command that takes effect at a time.
struct TimedCommand {
  double t_s = 0.0;
  ActuatorCommand command;
};

/// Direct mode: rudder and rpm straight from the scenario's schedule.
class DirectController final : public Controller {
 public:
  explicit DirectController(std::vector<TimedCommand> schedule);
  ActuatorCommand update(const ControllerInput& in) override;
  std::unique_ptr<Controller> clone() const override;

 private:
  std::vector<TimedCommand> schedule_;
  std::size_t next_ = 0;
  ActuatorCommand current_;
};

}  // namespace asvsim

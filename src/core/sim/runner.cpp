#include "asvsim/sim/runner.hpp"

#include <chrono>
#include <cmath>
#include <stdexcept>
#include <string>

#include "asvsim/core/units.hpp"

namespace asvsim {
namespace {

std::unique_ptr<Controller> makeController(const ControlConfig& c, const Georef& georef) {
  switch (c.mode) {
    case ControlConfig::Mode::kAutopilot:
      return std::make_unique<AutopilotController>(c.gains, c.setpoints);
    case ControlConfig::Mode::kNavigation:
      return std::make_unique<NavigationController>(c.navigation, c.gains, c.mission, georef);
    case ControlConfig::Mode::kDirect:
      break;
  }
  return std::make_unique<DirectController>(c.direct);
}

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

ScenarioRun::ScenarioRun(const Scenario& scenario)
    : model_(makeModel(scenario)),
      state_(makeInitialState(model_, scenario)),
      end_ns_(secondsToNs(scenario.duration_s)) {
  for (const VesselConfig& v : scenario.vessels) controllers_.push_back(makeController(v.control, model_.georef));
  overrides_.resize(controllers_.size());
}

ScenarioRun::ScenarioRun(const ScenarioRun& other)
    : model_(other.model_), state_(other.state_), end_ns_(other.end_ns_), control_periods_(other.control_periods_),
      overrides_(other.overrides_) {
  for (const auto& c : other.controllers_) controllers_.push_back(c->clone());
}

void ScenarioRun::resetTo(const ScenarioRun& initial) {
  model_ = initial.model_;
  state_ = initial.state_;
  controllers_.clear();
  for (const auto& c : initial.controllers_) controllers_.push_back(c->clone());
  end_ns_ = initial.end_ns_;
  control_periods_ = initial.control_periods_;
  overrides_ = initial.overrides_;
}

void ScenarioRun::stepControlPeriod() {
  const double dt = nsToSeconds(model_.control_period_ns);
  for (std::size_t i = 0; i < controllers_.size(); ++i) {
    if (overrides_[i]) {
      state_.commands[i] = *overrides_[i];
      state_.command_sources[i] = "override";
      continue;
    }
    ControllerInput in{nsToSeconds(state_.t_ns), dt, &model_.vessels[i], &state_.vessels[i]};
    state_.commands[i] = controllers_[i]->update(in);
    state_.command_sources[i] = "controller";
  }
  const SimTimeNs period_end = state_.t_ns + model_.control_period_ns;
  while (state_.t_ns < period_end) step(model_, state_);
  ++control_periods_;
}

void ScenarioRun::addFault(const FaultDef& fault) {
  if (fault.vessel >= model_.vessels.size()) throw std::invalid_argument("the fault names a vessel the run does not have");
  if (model_.faults.size() >= kMaxFaults)
    throw std::invalid_argument("the run holds " + std::to_string(kMaxFaults) + " faults, the most allowed");
  model_.faults.push_back(fault);
  state_.faults.resize(model_.faults.size());
}

void ScenarioRun::setCommandOverride(std::size_t vessel, std::optional<ActuatorCommand> command) {
  overrides_.at(vessel) = command;
}

Sample ScenarioRun::sample(std::size_t vessel) const {
  const VesselState& s = state_.vessels[vessel];
  Sample o;
  o.t_s = nsToSeconds(state_.t_ns);
  o.x_m = s.x_m;
  o.y_m = s.y_m;
  const LatLon ll = model_.georef.toLatLon({s.x_m, s.y_m});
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
  const VelocityNed c = currentAt(model_, state_, s.x_m, s.y_m);
  o.current_speed_mps = std::hypot(c.vn_mps, c.ve_mps);
  o.current_toward_deg = radToDeg(courseOf(c.vn_mps, c.ve_mps));
  const VelocityNed w = windAt(model_, state_, s.x_m, s.y_m);
  o.wind_speed_mps = std::hypot(w.vn_mps, w.ve_mps);
  o.wind_from_deg = o.wind_speed_mps > 0.0 ? wrap360(radToDeg(courseOf(w.vn_mps, w.ve_mps)) + 180.0) : 0.0;
  const WaveState& wv = state_.environment.waves;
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

RunSummary runScenario(const Scenario& scenario, const RunCallbacks& callbacks) {
  const auto wall_start = std::chrono::steady_clock::now();
  ScenarioRun run(scenario);
  const double steady_from_s = scenario.duration_s * (1.0 - scenario.outputs.steady_fraction);
  std::vector<SteadyAccumulator> steady(run.state().vessels.size());

  auto emit = [&] {
    for (std::size_t i = 0; i < run.state().vessels.size(); ++i) {
      const Sample s = run.sample(i);
      if (callbacks.on_sample) callbacks.on_sample(i, s);
      if (s.t_s >= steady_from_s - 1e-9) steady[i].add(s);
    }
  };
  // recorded sensor readings are queued in the state during the steps; hand them on and clear
  auto drain = [&] {
    for (std::size_t i = 0; i < run.state().sensors.size(); ++i) {
      SensorSuiteState& ss = run.mutableState().sensors[i];
      if (callbacks.on_laser) for (const LaserScan& scan : ss.laser_pending) callbacks.on_laser(i, scan);
      if (callbacks.on_sonar_ping) {
        for (const auto& p : ss.sonar_pending) callbacks.on_sonar_ping(i, nsToSeconds(p.t_ns), p.ping);
      }
      if (callbacks.on_sonar_sweep) {
        for (const auto& w : ss.sweeps_pending) callbacks.on_sonar_sweep(i, nsToSeconds(w.t_ns), w.matrix);
      }
      ss.laser_pending.clear();
      ss.sonar_pending.clear();
      ss.sweeps_pending.clear();
    }
  };
  emit();
  drain();
  bool interrupted = false;
  while (!run.done()) {
    if (callbacks.should_stop && callbacks.should_stop()) {
      interrupted = true;
      break;
    }
    run.stepControlPeriod();
    emit();
    drain();
    if (callbacks.on_period) callbacks.on_period(run);
    if (callbacks.on_progress && run.controlPeriods() % 2000 == 0) callbacks.on_progress(run.timeSeconds(), scenario.duration_s);
  }

  RunSummary summary;
  summary.scenario = scenario.name;
  summary.seed = scenario.seed;
  summary.duration_s = run.timeSeconds();
  summary.physics_step_s = nsToSeconds(run.model().physics_step_ns);
  summary.control_period_s = nsToSeconds(run.model().control_period_ns);
  summary.physics_steps = run.state().steps;
  summary.control_periods = run.controlPeriods();
  summary.state_hash = stateHash(run.state());
  summary.events = run.state().events;
  summary.interrupted = interrupted;
  for (std::size_t i = 0; i < run.state().vessels.size(); ++i) {
    VesselSummary v;
    v.name = run.model().vessels[i].name;
    v.model = modelName(run.model().vessels[i].dynamics);
    v.final = run.sample(i);
    v.steady = steady[i].result();
    v.laser_scans = run.state().sensors[i].laser_scans;
    v.sonar_pings = run.state().sensors[i].sonar_pings;
    if (const auto* nav = dynamic_cast<const NavigationController*>(run.controller(i))) v.navigation = NavigationSummary{nav->legResults()};
    summary.vessels.push_back(std::move(v));
  }
  if (callbacks.on_finish) callbacks.on_finish(run);
  summary.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_start).count();
  summary.realtime_factor = summary.wall_s > 0.0 ? summary.duration_s / summary.wall_s : 0.0;
  return summary;
}

}  // namespace asvsim

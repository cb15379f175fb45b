#include "asvsim/sim/runner.hpp"

#include <chrono>
#include <cmath>
#include <stdexcept>
#include <string>

#include "asvsim/core/units.hpp"
#include "asvsim/sim/controller_factory.hpp"

namespace asvsim {

ScenarioRun::ScenarioRun(const Scenario& scenario)
    : model_(makeModel(scenario)),
      state_(makeInitialState(model_, scenario)),
      end_ns_(secondsToNs(scenario.duration_s)) {
  for (const VesselConfig& v : scenario.vessels) controllers_.push_back(makeController(v.control, model_));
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

Sample ScenarioRun::sample(std::size_t vessel) const { return makeSample(model_, state_, vessel); }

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

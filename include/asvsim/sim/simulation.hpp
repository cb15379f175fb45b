#pragma once
/// \file
/// The simulation: an immutable model (SimModel) and a plain, copyable state
/// (SimState); `step(model, state)` advances one physics step (the MuJoCo
/// mjModel/mjData split). Step order each tick (DESIGN.md section 2):
/// environment -> actuators -> vessel dynamics (RK4) -> wave response ->
/// flowmeter. Everything is a deterministic function of (scenario, seed,
/// commands).

#include <cstdint>
#include <vector>

#include "asvsim/core/time.hpp"
#include "asvsim/environment/environment.hpp"
#include "asvsim/geo/georef.hpp"
#include "asvsim/vessel/vessel.hpp"

namespace asvsim {

struct Scenario;

/// Everything fixed for the run.
struct SimModel {
  SimTimeNs physics_step_ns = 10'000'000;   ///< 10 ms
  SimTimeNs control_period_ns = 50'000'000; ///< 50 ms (20 Hz)
  Georef georef;
  EnvironmentParams environment;
  std::vector<VesselParams> vessels;
};

/// Everything that changes during the run.
struct SimState {
  SimTimeNs t_ns = 0;                     ///< simulated time, written by step
  EnvironmentState environment;           ///< written by the environment stage
  std::vector<VesselState> vessels;       ///< one per model vessel, written by dynamics
  std::vector<ActuatorCommand> commands;  ///< held commands, written by controllers between steps
  std::uint64_t steps = 0;                ///< physics steps taken
};

SimModel makeModel(const Scenario& scenario);
SimState makeInitialState(const SimModel& model, const Scenario& scenario);

/// Advances the state by one physics step.
void step(const SimModel& model, SimState& state);

/// Environment seen by a vessel at its position: current and wind velocities.
VelocityNed currentAt(const SimModel& model, const SimState& state, double x_m, double y_m);
VelocityNed windAt(const SimModel& model, const SimState& state, double x_m, double y_m);

/// Time derivative of (x, y, psi, nu_r) for one vessel at a given state; exposed
/// for tests (RK4 order) and tools.
struct VesselDerivative {
  double dx = 0.0, dy = 0.0, dpsi = 0.0;
  BodyVelocity dnu;
};
VesselDerivative vesselDerivative(const VesselParams& p, const VesselState& s, const VelocityNed& current);

/// Integrates one vessel over dt with classic RK4, the current held at the
/// value given by `current_at` for each stage position.
template <class CurrentFn>
void integrateVesselRk4(const VesselParams& p, VesselState& s, double dt_s, CurrentFn&& current_at);

/// FNV-1a hash over the bytes of every number in the state: equal states
/// (bit for bit) hash equal. For determinism tests.
std::uint64_t stateHash(const SimState& state);

}  // namespace asvsim

#include "asvsim/sim/simulation_impl.hpp"

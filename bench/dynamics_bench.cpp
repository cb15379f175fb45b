// Physics throughput: single steps of each vessel model, and a whole 1-hour
// run of the thesis's case 4.2 (autopilot 1.5 m/s, heading 0, current 2 kn toward 90 deg).
//
//   build/release/bench/dynamics_bench

#include <benchmark/benchmark.h>

#include <cstdio>
#include <filesystem>

#include "asvsim/core/units.hpp"
#include "asvsim/io/recorder.hpp"
#include "asvsim/sim/runner.hpp"

namespace asvsim {
namespace {

Scenario case42(DynamicsParams dynamics, double duration_s) {
  Scenario sc;
  sc.name = "4.2-autopilot-current";
  sc.duration_s = duration_s;
  sc.environment.current.manual = true;
  sc.environment.current.manual_speed_mps = knotsToMps(2.0);
  sc.environment.current.manual_toward_rad = degToRad(90.0);
  sc.environment.wind.manual = true;
  sc.environment.waves.mode = WaveParams::Mode::kFromWind;
  VesselConfig v;
  v.params.dynamics = dynamics;
  v.control.mode = ControlConfig::Mode::kAutopilot;
  v.control.setpoints.push_back({0.0, AutopilotSetpoint{0.0, 1.5, false}});
  if (std::holds_alternative<Fossen3DofParams>(dynamics)) {
    v.control.gains.steering = SteeringMode::kDifferential;
    v.params.actuators.dynamic = true;
  }
  sc.vessels.push_back(v);
  return sc;
}

void physicsStep(benchmark::State& st, DynamicsParams dynamics) {
  const Scenario sc = case42(dynamics, 1e9);
  const SimModel model = makeModel(sc);
  SimState state = makeInitialState(model, sc);
  state.commands[0] = {degToRad(5.0), 700.0, 650.0};
  for (auto _ : st) {
    step(model, state);
    benchmark::DoNotOptimize(state.vessels[0].x_m);
  }
  st.SetItemsProcessed(st.iterations());
  st.counters["steps_per_s"] = benchmark::Counter(static_cast<double>(st.iterations()), benchmark::Counter::kIsRate);
}
BENCHMARK_CAPTURE(physicsStep, surge_yaw, DynamicsParams{SurgeYawParams{}});
BENCHMARK_CAPTURE(physicsStep, fossen3dof, DynamicsParams{Fossen3DofParams{}});

void hourOf42(benchmark::State& st, DynamicsParams dynamics) {
  const Scenario sc = case42(dynamics, 3600.0);
  double sim_s = 0.0;
  for (auto _ : st) {
    const RunSummary r = runScenario(sc);
    benchmark::DoNotOptimize(r.state_hash);
    sim_s += r.duration_s;
  }
  st.counters["realtime_factor"] = benchmark::Counter(sim_s, benchmark::Counter::kIsRate);
}
BENCHMARK_CAPTURE(hourOf42, surge_yaw, DynamicsParams{SurgeYawParams{}})->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(hourOf42, fossen3dof, DynamicsParams{Fossen3DofParams{}})->Unit(benchmark::kMillisecond);

// the same hour with the 20 Hz time series written to CSV, as `asvsim run` does
void hourOf42WithCsv(benchmark::State& st) {
  const Scenario sc = case42(SurgeYawParams{}, 3600.0);
  const std::string path = (std::filesystem::temp_directory_path() / "asvsim_bench_timeseries.csv").string();
  for (auto _ : st) {
    CsvTimeseriesWriter writer(path);
    FunctionObserver cb([&](const ScenarioRun&, const StepOutputs& out) {
      for (const Sample& s : out.samples) writer.write(s);
    });
    const RunSummary r = runScenario(sc, {&cb});
    writer.flush();
    benchmark::DoNotOptimize(r.state_hash);
  }
  std::remove(path.c_str());
}
BENCHMARK(hourOf42WithCsv)->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace asvsim

BENCHMARK_MAIN();

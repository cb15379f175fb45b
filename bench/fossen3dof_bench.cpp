// Cost of the fossen3dof right-hand side and of an RK4 hour at 10 ms.

#include <benchmark/benchmark.h>

#include "asvsim/vessel/fossen3dof.hpp"

namespace {

void BM_Fossen3DofAccelerations(benchmark::State& state) {
  const asvsim::Fossen3DofParams p{};
  asvsim::BodyVelocity nu{1.2, 0.1, 0.05};
  const asvsim::ActuatorState act{0.0, 700.0, 650.0};
  for (auto _ : state) {
    benchmark::DoNotOptimize(nu);
    benchmark::DoNotOptimize(asvsim::fossen3dofAccelerations(p, nu, act));
  }
}
BENCHMARK(BM_Fossen3DofAccelerations);

// one simulated hour: 360000 RK4 steps, 1.44 M evaluations
void BM_Fossen3DofRk4Hour(benchmark::State& state) {
  const asvsim::Fossen3DofParams p{};
  const asvsim::ActuatorState act{0.0, 700.0, 650.0};
  const double dt = 0.01;
  for (auto _ : state) {
    asvsim::BodyVelocity nu{};
    for (int i = 0; i < 360000; ++i) {
      auto f = [&](const asvsim::BodyVelocity& x) { return asvsim::fossen3dofAccelerations(p, x, act); };
      const auto k1 = f(nu);
      const auto k2 = f({nu.u + 0.5 * dt * k1.u, nu.v + 0.5 * dt * k1.v, nu.r + 0.5 * dt * k1.r});
      const auto k3 = f({nu.u + 0.5 * dt * k2.u, nu.v + 0.5 * dt * k2.v, nu.r + 0.5 * dt * k2.r});
      const auto k4 = f({nu.u + dt * k3.u, nu.v + dt * k3.v, nu.r + dt * k3.r});
      nu.u += dt / 6.0 * (k1.u + 2.0 * k2.u + 2.0 * k3.u + k4.u);
      nu.v += dt / 6.0 * (k1.v + 2.0 * k2.v + 2.0 * k3.v + k4.v);
      nu.r += dt / 6.0 * (k1.r + 2.0 * k2.r + 2.0 * k3.r + k4.r);
    }
    benchmark::DoNotOptimize(nu);
  }
  state.SetLabel("1.44 M evaluations");
}
BENCHMARK(BM_Fossen3DofRk4Hour)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();

// The traffic stage (World::stepTraffic) per boat and step: straight boats
// (the thesis's traffic, whose cost routes and COLREGS boats must not raise),
// boats on routes, and COLREGS boats (a decision a second).
//
//     ./build/ci/bench/traffic_bench

#include <benchmark/benchmark.h>

#include <memory>

#include "asvsim/world/world.hpp"

namespace asvsim {
namespace {

enum class Kind { kStraight, kRoute, kColregs };

World traffic(Kind kind, int boats) {
  Box2 b;
  b.add({-2000, -2000});
  b.add({2000, 2000});
  World w(std::make_shared<const LandMap>(makeMapFromRings({}, b)));
  unsigned s = 12345;
  auto rnd = [&] {
    s = s * 1103515245u + 12345u;
    return static_cast<double>(s >> 8) / static_cast<double>(1u << 24);
  };
  for (int i = 0; i < boats; ++i) {
    BoatDef d;
    d.x_m = -1800 + 3600 * rnd();
    d.y_m = -1800 + 3600 * rnd();
    d.heading_rad = 6.283 * rnd();
    d.speed_mps = 1 + 3 * rnd();
    if (kind == Kind::kRoute) d.route = {{{d.x_m, d.y_m, 0.0}, {-d.x_m, -d.y_m, d.speed_mps}}, true};
    if (kind == Kind::kRoute) d.route.points[0].speed_mps = d.speed_mps;
    if (kind == Kind::kColregs) d.conduct = BoatConduct::kColregs;
    w.addBoat(d);
  }
  return w;
}

void BM_StepTraffic(benchmark::State& state) {
  const int boats = static_cast<int>(state.range(1));
  World w = traffic(static_cast<Kind>(state.range(0)), boats);
  const WaveState calm{};
  for (auto _ : state) w.stepTraffic(calm, 0.01);
  state.SetItemsProcessed(state.iterations() * boats);  // boat-steps
}
BENCHMARK(BM_StepTraffic)
    ->ArgNames({"kind", "boats"})
    ->Args({0, 1000})
    ->Args({1, 1000})
    ->Args({2, 100})
    ->Args({2, 1000});

}  // namespace
}  // namespace asvsim

BENCHMARK_MAIN();

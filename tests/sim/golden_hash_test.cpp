// Golden state hashes: three scenarios, run for a fixed simulated time, must
// end in exactly the state (stateHash) pinned below, Box2D-style. Any change
// to the physics, the sensors, the random streams, the traffic or the fault
// schedule changes these numbers.
//
// A changed hash is a deliberate act: when a change of behaviour is meant,
// update the constant and name the change in the commit that does it
// (docs/reliability.md, Determinism). Each scenario also checks its physics
// in a line or two, so that a broken scenario cannot pin a meaningless hash.

#include <gtest/gtest.h>

#include <cinttypes>
#include <cmath>
#include <cstdio>
#include <string>

#include "asvsim/core/units.hpp"
#include "asvsim/scenario/scenario.hpp"
#include "asvsim/sim/runner.hpp"
#include "asvsim/sim/simulation.hpp"

namespace asvsim {
namespace {

// one vessel on an autopilot off Livorno harbour with every sensor (noisy),
// traffic crossing and turning at the coast, a shallow, the random fields and waves
constexpr const char* kSensorsAndTraffic = R"(
name: golden-sensors-traffic
duration_s: 20
seed: 101
world:
  map: livorno
  boats:
    - {x_m: 430, y_m: 1180, heading_deg: 200, speed_mps: 1.0, length_m: 8, width_m: 2.5}
    - {x_m: 700, y_m: 1200, heading_deg: 300, speed_mps: 2.0, length_m: 14, width_m: 4, height_m: 2.0}
    - {x_m: 300, y_m: 900, heading_deg: 45, speed_mps: 3.0, length_m: 20, width_m: 6, height_m: 3.0}
  shallows:
    - {x_m: 650, y_m: 1420, axis_deg: 120, length_m: 60, width_m: 25, depth_m: 0.8}
vessel:
  name: hydronet
  initial: {x_m: 400, y_m: 1150, heading_deg: 30, speed_mps: 0.5}
  control: {mode: autopilot, heading_deg: 40, speed_mps: 1.2}
  sensors:
    laser: {preset: utm30lx, range_noise_std_m: 0.02}
    sonar: {sector_deg: 180, scanlines: 50, bins: 50}
    gps: {rate_hz: 5, position_std_m: 0.5, sog_std_mps: 0.05, cog_std_deg: 1}
    compass: {heading_std_deg: 0.5}
    depth: {std_m: 0.05}
environment:
  current: {mode: auto}
  wind: {mode: auto}
  waves: {mode: from_wind}
outputs: {timeseries: false, summary: false, track_plot: false}
)";

// three vessels of both models on open sea: autopilot, waypoint navigation, direct commands
constexpr const char* kMultiVessel = R"(
name: golden-multi-vessel
duration_s: 30
seed: 202
world: {map: none}
vessels:
  - name: hydronet
    initial: {x_m: 0, y_m: 0, heading_deg: 0, speed_mps: 1}
    control: {mode: autopilot, heading_deg: 45, speed_mps: 1.5}
  - name: otter
    model: fossen3dof
    initial: {x_m: 0, y_m: 100, heading_deg: 90, speed_mps: 0.5}
    control:
      mode: navigation
      mission:
        - {mode: waypoint, wp2: {x_m: 60, y_m: 140}, cruise_speed_mps: 1.0}
  - name: drifter
    initial: {x_m: -80, y_m: -20, heading_deg: 180, speed_mps: 0}
    control: {mode: direct, rudder_deg: 10, nL_rpm: 500, nR_rpm: 500}
environment:
  current: {mode: manual, speed_kn: 0.6, toward_deg: 120}
  wind: {mode: auto}
  waves: {mode: from_wind}
outputs: {timeseries: false, summary: false, track_plot: false}
)";

// a vessel heading north whose rudder jams, whose left propeller is lost
// and whose GPS drops out, then is frozen, then gets a noise burst
constexpr const char* kFaults = R"(
name: golden-faults
duration_s: 30
seed: 303
world: {map: none}
vessel:
  name: hydronet
  initial: {x_m: 0, y_m: 0, heading_deg: 0, speed_mps: 1}
  control: {mode: autopilot, heading_deg: 0, speed_mps: 1.5}
  sensors:
    gps: {rate_hz: 2, position_std_m: 0.3}
    compass: {}
environment:
  current: {mode: manual, speed_kn: 0}
  wind: {mode: manual, speed_kn: 0}
  waves: {mode: off}
outputs: {timeseries: false, summary: false, track_plot: false}
faults:
  - {kind: rudder_jammed, t_s: 5, duration_s: 5, angle_deg: 15}
  - {kind: propeller_lost, t_s: 12, duration_s: 4, propeller: left}
  - {kind: sensor_dropout, t_s: 18, duration_s: 3, sensor: gps}
  - {kind: sensor_frozen, t_s: 22, duration_s: 2, sensor: gps}
  - {kind: gps_noise_burst, t_s: 25, duration_s: 2, std_m: 5}
)";

// the pinned hashes (see the top of the file before changing one)
constexpr std::uint64_t kSensorsAndTrafficHash = 0x16dd4e64f340a884ull;
constexpr std::uint64_t kMultiVesselHash = 0x964ad6cd70d4b7eeull;
constexpr std::uint64_t kFaultsHash = 0x17bd02e984847a40ull;

ScenarioRun runToEnd(const char* yaml, const char* name) {
  ScenarioRun run(parseScenario(yaml, name));
  while (!run.done()) run.stepControlPeriod();
  return run;
}

std::string hex(std::uint64_t h) {
  char b[32];
  std::snprintf(b, sizeof b, "0x%016" PRIx64, h);
  return b;
}

void expectPinned(const char* scenario, std::uint64_t actual, std::uint64_t pinned) {
  EXPECT_EQ(actual, pinned) << "the final state of " << scenario << " changed: stateHash " << hex(actual)
                            << ", pinned " << hex(pinned) << ".\n"
                            << "If the change of behaviour is intended, set the constant to " << hex(actual)
                            << " and name the change in the commit (a changed hash is a deliberate act).";
}

std::size_t countEvents(const SimState& s, const std::string& kind) {
  std::size_t n = 0;
  for (const SimEvent& e : s.events) n += e.kind == kind ? 1 : 0;
  return n;
}

TEST(GoldenHash, SensorsAndTraffic) {
  const ScenarioRun run = runToEnd(kSensorsAndTraffic, "golden-sensors-traffic");
  const SimState& s = run.state();
  // the autopilot holds 1.2 m/s through the water on 40 deg (the random
  // current, about 1 m/s to the west here, sets it off over the ground)
  EXPECT_NEAR(s.vessels[0].nu_r.u, 1.2, 0.1);
  EXPECT_NEAR(radToDeg(s.vessels[0].psi_rad), 40.0, 5.0);
  EXPECT_EQ(s.sensors[0].laser_scans, 20u * 40u + 1u);  // 40 Hz, the first at t = 0
  EXPECT_GT(s.sensors[0].sonar_pings, 20u);
  EXPECT_EQ(s.sensors[0].gps_fixes, 20u * 5u + 1u);
  // the 3 m/s boat sailed about 60 m
  const Boat& fast = s.world.boat(s.world.boatIds()[2]);
  EXPECT_NEAR(std::hypot(fast.state.x_m - 300.0, fast.state.y_m - 900.0), 60.0, 1.0);
  expectPinned("golden-sensors-traffic", stateHash(s), kSensorsAndTrafficHash);
}

TEST(GoldenHash, MultiVessel) {
  const ScenarioRun run = runToEnd(kMultiVessel, "golden-multi-vessel");
  const SimState& s = run.state();
  ASSERT_EQ(s.vessels.size(), 3u);
  // each vessel moved, none stopped (open sea, apart)
  for (const VesselState& v : s.vessels) {
    EXPECT_FALSE(v.stopped);
    EXPECT_GT(std::hypot(v.vn_mps, v.ve_mps), 0.2);
  }
  // the autopilot holds 45 deg
  EXPECT_NEAR(radToDeg(s.vessels[0].psi_rad), 45.0, 5.0);
  expectPinned("golden-multi-vessel", stateHash(s), kMultiVesselHash);
}

TEST(GoldenHash, Faults) {
  const ScenarioRun run = runToEnd(kFaults, "golden-faults");
  const SimState& s = run.state();
  EXPECT_EQ(countEvents(s, "fault_start"), 5u);
  EXPECT_EQ(countEvents(s, "fault_end"), 5u);
  // the 3 s dropout took no fixes: 30 s at 2 Hz, the first at t = 0, less 6
  EXPECT_EQ(s.sensors[0].gps_fixes, 30u * 2u + 1u - 6u);
  // the jammed rudder turned it off north; the autopilot brought it back
  EXPECT_NEAR(radToDeg(wrapPi(s.vessels[0].psi_rad)), 0.0, 5.0);
  for (const FaultState& f : s.faults) EXPECT_TRUE(f.ended);
  expectPinned("golden-faults", stateHash(s), kFaultsHash);
}

}  // namespace
}  // namespace asvsim

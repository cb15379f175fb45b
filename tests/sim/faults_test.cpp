// Hardware-failure injection (faults/faults.hpp): each fault kind changes the run
// the way the failure would, only between its start and end, and both ends
// are in the event log.

#include <gtest/gtest.h>

#include <cmath>
#include <ostream>
#include <string>

#include <nlohmann/json.hpp>

#include "asvsim/core/units.hpp"
#include "asvsim/io/recorder.hpp"
#include "asvsim/sim/runner.hpp"
#include "support/calm_sea.hpp"

namespace asvsim {
namespace {

std::vector<SimEvent> faultEvents(const std::vector<SimEvent>& events) {
  std::vector<SimEvent> out;
  for (const SimEvent& e : events) {
    if (e.kind == "fault_start" || e.kind == "fault_end") out.push_back(e);
  }
  return out;
}

FaultDef fault(FaultKind kind, double t_s, double duration_s) {
  FaultDef f;
  f.kind = kind;
  f.t_s = t_s;
  f.duration_s = duration_s;
  return f;
}

Scenario autopilotNorth(double duration_s) {
  Scenario sc = test::calmSea(duration_s);
  ControlConfig& c = sc.vessels[0].control;
  c.mode = ControlConfig::Mode::kAutopilot;
  c.setpoints.push_back({0.0, AutopilotSetpoint{0.0, 1.5, false}});
  return sc;
}

double headingErrorDeg(const Sample& s) { return std::abs(radToDeg(wrapPi(degToRad(s.heading_deg)))); }

TEST(Faults, RudderJammedAt10DegTurnsTheVesselWhileTheAutopilotCommandsStraight) {
  Scenario sc = autopilotNorth(80.0);
  FaultDef f = fault(FaultKind::kRudderJammed, 10.0, 30.0);
  f.angle_rad = degToRad(10.0);
  sc.faults.push_back(f);
  double max_err_during = 0.0, rudder_min = 90.0, rudder_max = -90.0, err_end = 0.0;
  FunctionObserver cb([&](const ScenarioRun&, const StepOutputs& out) {
    for (const Sample& s : out.samples) {
      if (s.t_s > 10.1 && s.t_s < 39.9) {
        max_err_during = std::max(max_err_during, headingErrorDeg(s));
        rudder_min = std::min(rudder_min, s.rudder_deg);
        rudder_max = std::max(rudder_max, s.rudder_deg);
      }
      err_end = headingErrorDeg(s);
    }
  });
  const RunSummary r = runScenario(sc, {&cb});
  // the rudder stayed at 10 deg: the vessel turned to starboard, far off the set heading
  EXPECT_NEAR(rudder_min, 10.0, 1e-9);
  EXPECT_NEAR(rudder_max, 10.0, 1e-9);
  EXPECT_GT(max_err_during, 90.0);
  // free again, the autopilot brought it back to north
  EXPECT_LT(err_end, 3.0);
  const std::vector<SimEvent> ev = faultEvents(r.events);
  ASSERT_EQ(ev.size(), 2u);
  EXPECT_EQ(ev[0].kind, "fault_start");
  EXPECT_NEAR(ev[0].t_s, 10.0, 1e-9);
  EXPECT_EQ(ev[0].other, "rudder_jammed at 10 deg");
  EXPECT_EQ(ev[1].kind, "fault_end");
  EXPECT_NEAR(ev[1].t_s, 40.0, 1e-9);
  // and the events reach summary.json
  const nlohmann::json j = nlohmann::json::parse(summaryToJson(r));
  ASSERT_EQ(j["events"].size(), 2u);
  EXPECT_EQ(j["events"][0]["kind"], "fault_start");
  EXPECT_EQ(j["events"][1]["kind"], "fault_end");
}

TEST(Faults, RudderJammedWithoutAnAngleStaysWhereItWas) {
  Scenario sc = test::calmSea(20.0);
  sc.vessels[0].control.direct = {{0.0, {degToRad(5.0), 500.0, 500.0}}, {8.0, {degToRad(-20.0), 500.0, 500.0}}};
  sc.faults.push_back(fault(FaultKind::kRudderJammed, 5.0, 10.0));
  double rudder_at_10 = 0.0, rudder_at_19 = 0.0;
  FunctionObserver cb([&](const ScenarioRun&, const StepOutputs& out) {
    for (const Sample& s : out.samples) {
      if (std::abs(s.t_s - 10.0) < 1e-6) rudder_at_10 = s.rudder_deg;
      if (std::abs(s.t_s - 19.0) < 1e-6) rudder_at_19 = s.rudder_deg;
    }
  });
  const RunSummary r = runScenario(sc, {&cb});
  EXPECT_NEAR(rudder_at_10, 5.0, 1e-9);   // jammed at 5 though -20 is commanded
  EXPECT_NEAR(rudder_at_19, -20.0, 1e-9);  // free at 15 s
  EXPECT_EQ(faultEvents(r.events).front().other, "rudder_jammed at 5 deg");
}

TEST(Faults, PropellerLostGivesNoThrustAndTheVesselTurnsTowardIt) {
  Scenario sc = test::calmSea(30.0);
  sc.vessels[0].control.direct = {{0.0, {0.0, 600.0, 600.0}}};
  FaultDef f = fault(FaultKind::kPropellerLost, 10.0, 10.0);
  f.propeller = FaultPropeller::kLeft;
  sc.faults.push_back(f);
  Sample at9, at19, at29;
  FunctionObserver cb([&](const ScenarioRun&, const StepOutputs& out) {
    for (const Sample& s : out.samples) {
      if (std::abs(s.t_s - 9.0) < 1e-6) at9 = s;
      if (std::abs(s.t_s - 19.0) < 1e-6) at19 = s;
      if (std::abs(s.t_s - 29.0) < 1e-6) at29 = s;
    }
  });
  const RunSummary r = runScenario(sc, {&cb});
  EXPECT_NEAR(at9.heading_deg, 0.0, 1e-9);
  EXPECT_EQ(at19.nl_rpm, 0.0);
  EXPECT_DOUBLE_EQ(at19.nr_rpm, 600.0);
  EXPECT_LT(at19.u_mps, at9.u_mps);  // half the thrust
  EXPECT_LT(at19.r_dps, -0.5);        // only the right propeller pushes: it turns to port
  EXPECT_DOUBLE_EQ(at29.nl_rpm, 600.0);
  const std::vector<SimEvent> ev = faultEvents(r.events);
  ASSERT_EQ(ev.size(), 2u);
  EXPECT_EQ(ev[0].other, "propeller_lost left");
}

TEST(Faults, PropellerStuckKeepsItsRpmWhateverIsCommanded) {
  Scenario sc = test::calmSea(20.0);
  sc.vessels[0].control.direct = {{0.0, {0.0, 500.0, 500.0}}, {5.0, {0.0, 0.0, 0.0}}};
  FaultDef f = fault(FaultKind::kPropellerStuck, 3.0, std::numeric_limits<double>::infinity());
  f.propeller = FaultPropeller::kRight;
  sc.faults.push_back(f);
  FaultDef g = fault(FaultKind::kPropellerStuck, 3.0, 4.0);
  g.propeller = FaultPropeller::kLeft;
  g.rpm = -200.0;
  sc.faults.push_back(g);
  const RunSummary r = runScenario(sc);
  EXPECT_DOUBLE_EQ(r.vessels[0].final.nr_rpm, 500.0);  // stuck to the end
  EXPECT_DOUBLE_EQ(r.vessels[0].final.nl_rpm, 0.0);    // free from 7 s, following the command
  const std::vector<SimEvent> ev = faultEvents(r.events);
  ASSERT_EQ(ev.size(), 3u);  // the first never ends
  EXPECT_EQ(ev[0].other, "propeller_stuck right at 500 rpm");
  EXPECT_EQ(ev[1].other, "propeller_stuck left at -200 rpm");
  EXPECT_EQ(ev[2].kind, "fault_end");
  EXPECT_NEAR(ev[2].t_s, 7.0, 1e-9);
}

Scenario movingWithSensors(double duration_s) {
  Scenario sc = test::calmSea(duration_s);
  sc.vessels[0].control.direct = {{0.0, {0.0, 600.0, 600.0}}};
  sc.vessels[0].initial.u_mps = 1.5;
  sc.vessels[0].sensors.gps = GpsParams{};
  sc.vessels[0].sensors.compass = CompassParams{};
  sc.vessels[0].sensors.depth = DepthSounderParams{};
  return sc;
}

// steps the run to t_s (a whole number of control periods)
void runTo(ScenarioRun& run, double t_s) {
  while (run.timeSeconds() < t_s - 1e-9) run.stepControlPeriod();
}

// sensor_dropout and sensor_frozen of the GPS, the compass and the depth
// sounder, one table: the vessel turns at 1.5 m/s, the fault lasts from 2 s
// to 7 s. A dropout takes no readings (count and value stay); a frozen
// sensor keeps reporting at its rate, every reading the same; after the
// fault the readings follow the vessel again.
struct SensorFaultCase {
  const char* name;
  FaultKind kind;
  FaultSensor sensor;
  std::uint64_t (*count)(const SensorSuiteState&);
  double (*value)(const SensorSuiteState&);  ///< a reading that changes as the vessel turns; null: none does
  std::uint64_t min_frozen_readings;         ///< readings from 2.5 s to 6.5 s while frozen (4 s at the rate)
};

// the case's name in test listings (ctest), not its bytes
void PrintTo(const SensorFaultCase& c, std::ostream* os) { *os << c.name; }

std::uint64_t gpsCount(const SensorSuiteState& s) { return s.gps_fixes; }
double gpsLat(const SensorSuiteState& s) { return s.gps.position.lat_deg; }
std::uint64_t compassCount(const SensorSuiteState& s) { return s.compass_readings; }
double compassRad(const SensorSuiteState& s) { return s.compass_rad; }
std::uint64_t depthCount(const SensorSuiteState& s) { return s.depth_readings; }

const SensorFaultCase kSensorFaultCases[] = {
    {"gps_dropout", FaultKind::kSensorDropout, FaultSensor::kGps, gpsCount, gpsLat, 0},
    {"gps_frozen", FaultKind::kSensorFrozen, FaultSensor::kGps, gpsCount, gpsLat, 4},             // 1 Hz
    {"compass_dropout", FaultKind::kSensorDropout, FaultSensor::kCompass, compassCount, compassRad, 0},
    {"compass_frozen", FaultKind::kSensorFrozen, FaultSensor::kCompass, compassCount, compassRad, 30},  // 10 Hz
    {"depth_dropout", FaultKind::kSensorDropout, FaultSensor::kDepth, depthCount, nullptr, 0},
    {"depth_frozen", FaultKind::kSensorFrozen, FaultSensor::kDepth, depthCount, nullptr, 10},          // 5 Hz (and more)
};

class SensorFaults : public ::testing::TestWithParam<SensorFaultCase> {};

TEST_P(SensorFaults, DropoutTakesNoReadingsFrozenRepeatsTheLastAndBothEnd) {
  const SensorFaultCase& c = GetParam();
  Scenario sc = movingWithSensors(20.0);
  sc.vessels[0].control.direct = {{0.0, {degToRad(15.0), 600.0, 600.0}}};  // turning
  FaultDef f = fault(c.kind, 2.0, 5.0);
  f.sensor = c.sensor;
  sc.faults.push_back(f);
  ScenarioRun run(sc);
  runTo(run, 2.5);
  const SensorSuiteState before = run.state().sensors[0];
  runTo(run, 6.5);
  const SensorSuiteState during = run.state().sensors[0];
  if (c.kind == FaultKind::kSensorDropout) {
    EXPECT_EQ(c.count(during), c.count(before));
  } else {
    EXPECT_GE(c.count(during), c.count(before) + c.min_frozen_readings);
  }
  if (c.value) {
    EXPECT_EQ(c.value(during), c.value(before));
  }
  runTo(run, 9.5);
  const SensorSuiteState& after = run.state().sensors[0];
  EXPECT_GT(c.count(after), c.count(during));
  if (c.value) {
    EXPECT_NE(c.value(after), c.value(before));
  }
  // the vessel went on meanwhile
  EXPECT_GT(std::hypot(run.state().vessels[0].x_m, run.state().vessels[0].y_m), 5.0);
}

INSTANTIATE_TEST_SUITE_P(Faults, SensorFaults, ::testing::ValuesIn(kSensorFaultCases),
                         [](const ::testing::TestParamInfo<SensorFaultCase>& i) { return std::string(i.param.name); });

TEST(Faults, GpsNoiseBurstAddsPositionNoiseOnlyDuringTheBurst) {
  Scenario sc = movingWithSensors(40.0);
  sc.vessels[0].sensors.gps->rate_hz = 10.0;
  FaultDef f = fault(FaultKind::kGpsNoiseBurst, 10.0, 20.0);
  f.extra_std_m = 5.0;
  sc.faults.push_back(f);
  ScenarioRun run(sc);
  double sum_sq = 0.0, max_after = 0.0;
  int n = 0;
  while (!run.done()) {
    run.stepControlPeriod();
    const double t = run.timeSeconds();
    // error of the latest fix against the true position (taken at this step: 10 Hz, 50 ms control)
    if (std::abs(std::fmod(t, 0.1)) > 1e-6 && std::abs(std::fmod(t, 0.1) - 0.1) > 1e-6) continue;
    const PointNed p = run.model().georef.toNed(run.state().sensors[0].gps.position);
    const double err = std::hypot(p.x_m - run.state().vessels[0].x_m, p.y_m - run.state().vessels[0].y_m);
    if (t > 10.05 && t < 29.95) {
      sum_sq += err * err;
      ++n;
    } else if (t > 30.05) {
      max_after = std::max(max_after, err);
    }
  }
  ASSERT_GT(n, 100);
  // two axes of 5 m each: rms radial error 5 sqrt(2)
  EXPECT_NEAR(std::sqrt(sum_sq / n), 5.0 * std::sqrt(2.0), 1.0);
  EXPECT_LT(max_after, 1e-6);
}

Scenario laserTowardABoat(double duration_s) {
  Scenario sc = test::calmSea(duration_s);
  sc.vessels[0].control.direct = {{0.0, {0.0, 300.0, 300.0}}};
  sc.vessels[0].sensors.laser = LaserParams{};
  BoatDef b;
  b.x_m = 20.0;
  b.heading_rad = degToRad(90.0);
  sc.world.boats.push_back(b);
  return sc;
}

std::uint32_t minRange(const LaserScan& s) {
  std::uint32_t m = UINT32_MAX;
  for (std::uint32_t r : s.ranges_mm) m = std::min(m, r);
  return m;
}

TEST(Faults, LaserNoDataReadsMaximumRangeOnEveryBeam) {
  Scenario sc = laserTowardABoat(10.0);
  sc.faults.push_back(fault(FaultKind::kLaserNoData, 2.0, 3.0));
  ScenarioRun run(sc);
  runTo(run, 1.0);
  EXPECT_LT(minRange(run.state().sensors[0].laser), 20000u);  // it sees the boat
  runTo(run, 3.0);
  const LaserScan& s = run.state().sensors[0].laser;
  ASSERT_EQ(s.ranges_mm.size(), 1081u);
  EXPECT_EQ(minRange(s), 30000u);
  for (LaserHit h : s.hits) EXPECT_EQ(h, LaserHit::kNone);
  EXPECT_EQ(s.stamp_ns, run.state().t_ns - run.state().t_ns % 25'000'000);  // still scanning at 40 Hz
  runTo(run, 6.0);
  EXPECT_LT(minRange(run.state().sensors[0].laser), 20000u);
}

TEST(Faults, LaserFrozenRepeatsItsLastScanAndLaserDropoutStopsScanning) {
  Scenario sc = laserTowardABoat(10.0);
  FaultDef f = fault(FaultKind::kSensorFrozen, 2.0, 4.0);
  f.sensor = FaultSensor::kLaser;
  sc.faults.push_back(f);
  ScenarioRun run(sc);
  runTo(run, 2.5);
  const LaserScan frozen = run.state().sensors[0].laser;
  const std::uint64_t scans = run.state().sensors[0].laser_scans;
  runTo(run, 5.5);
  EXPECT_EQ(run.state().sensors[0].laser.ranges_mm, frozen.ranges_mm);  // the boat came nearer, unseen
  EXPECT_GT(run.state().sensors[0].laser.stamp_ns, frozen.stamp_ns);
  EXPECT_EQ(run.state().sensors[0].laser_scans, scans + 120);

  Scenario sd = laserTowardABoat(10.0);
  f.kind = FaultKind::kSensorDropout;
  sd.faults.push_back(f);
  ScenarioRun dropped(sd);
  runTo(dropped, 2.5);
  const std::uint64_t n = dropped.state().sensors[0].laser_scans;
  runTo(dropped, 5.5);
  EXPECT_EQ(dropped.state().sensors[0].laser_scans, n);
  runTo(dropped, 7.0);
  EXPECT_GT(dropped.state().sensors[0].laser_scans, n);
  EXPECT_LT(minRange(dropped.state().sensors[0].laser), minRange(frozen));
}

TEST(Faults, TheRunIsDeterministicWithFaults) {
  Scenario sc = movingWithSensors(30.0);
  sc.vessels[0].sensors.gps->position_std_m = 1.0;
  FaultDef f = fault(FaultKind::kGpsNoiseBurst, 5.0, 10.0);
  f.extra_std_m = 3.0;
  sc.faults.push_back(f);
  sc.faults.push_back(fault(FaultKind::kRudderJammed, 3.0, 2.0));
  EXPECT_EQ(runScenario(sc).state_hash, runScenario(sc).state_hash);
}

}  // namespace
}  // namespace asvsim

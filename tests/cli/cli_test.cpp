// The `asvsim run` program as a user runs it: the validation scenarios shipped
// in scenarios/validation/ give the thesis chapter 4 numbers in summary.json,
// and bad input gives one clear error line and exit code 2.

#include <gtest/gtest.h>

#include <sys/wait.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include <nlohmann/json.hpp>

#include "support/process_support.hpp"

namespace {

namespace fs = std::filesystem;
using asvsim::testing::CliResult;
using asvsim::testing::runCli;
using asvsim::testing::slurp;

fs::path freshDirPath(const std::string& name) {
  return fs::temp_directory_path() / ("asvsim_cli_test_" + std::to_string(::getpid())) / name;
}

fs::path freshDir(const std::string& name) { return asvsim::testing::freshTestDir("cli_test", name); }

std::string scenarioPath(const std::string& rel) { return std::string(ASVSIM_SOURCE_DIR) + "/scenarios/" + rel; }

nlohmann::json runValidation(const std::string& file, const std::string& name) {
  const fs::path out = freshDir(name);
  const CliResult r = runCli("run " + scenarioPath(file) + " --quiet --out " + out.string(), out);
  EXPECT_EQ(r.exit_code, 0) << r.err;
  return nlohmann::json::parse(slurp(out / "summary.json"));
}

double angleDiffDeg(double a, double b) { return std::remainder(a - b, 360.0); }

TEST(Validation, Seed41Autopilot) {
  const auto j = runValidation("validation/4.1-autopilot.yaml", "41");
  const auto& s = j["steady"];
  EXPECT_NEAR(angleDiffDeg(s["heading_deg"], 0.0), 0.0, 0.5);
  EXPECT_NEAR(angleDiffDeg(s["course_deg"], 0.0), 0.0, 0.5);
  EXPECT_NEAR(s["u_mps"].get<double>(), 1.5, 0.02);
}

TEST(Validation, Seed42AutopilotWithCurrent) {
  const auto j = runValidation("validation/4.2-autopilot-current.yaml", "42");
  const auto& s = j["steady"];
  EXPECT_NEAR(angleDiffDeg(s["heading_deg"], 0.0), 0.0, 0.5);
  EXPECT_NEAR(s["course_deg"].get<double>(), 34.45, 0.5);
  EXPECT_NEAR(s["sog_mps"].get<double>(), 1.82, 0.03);
}

TEST(Validation, Seed46WindWaves) {
  const auto j = runValidation("validation/4.6-wind-waves.yaml", "46");
  const auto& s = j["steady"];
  EXPECT_NEAR(s["wave_amplitude_m"].get<double>(), 0.92, 0.01);
  EXPECT_NEAR(s["wave_period_s"].get<double>(), 6.74, 0.01);
  EXPECT_NEAR(s["wave_length_m"].get<double>(), 67.64, 0.05);
  // a wave under a still hull pitches it: the slope is k A = 2 pi 0.92 / 67.64 -> up to 4.9 deg
  EXPECT_NEAR(std::abs(j["final"]["pitch_deg"].get<double>()), 0.0, std::atan(2 * M_PI * 0.92 / 67.64) * 180 / M_PI + 1e-9);
}

TEST(Outputs, TimeSeriesHasEveryColumnAndOneRowPerControlPeriod) {
  const fs::path out = freshDir("columns");
  const CliResult r = runCli("run " + scenarioPath("validation/4.1-autopilot.yaml") +
                                 " --quiet --set duration_s=10 --out " + out.string(),
                             out);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  std::ifstream in(out / "timeseries.csv");
  std::string header;
  std::getline(in, header);
  EXPECT_EQ(header,
            "t_s,x_m,y_m,lat_deg,lon_deg,heading_deg,course_deg,sog_mps,u_mps,v_mps,r_dps,rdot_dps2,nl_rpm,nr_rpm,"
            "rudder_deg,uflow_mps,pitch_deg,roll_deg,current_speed_mps,current_toward_deg,wind_speed_mps,"
            "wind_from_deg,wave_amplitude_m,wave_period_s,wave_length_m");
  int rows = 0;
  std::string line, last;
  while (std::getline(in, line)) {
    ++rows;
    last = line;
  }
  EXPECT_EQ(rows, 201);  // t = 0 and 200 control periods of 50 ms
  EXPECT_EQ(last.substr(0, 3), "10,");
  const auto j = nlohmann::json::parse(slurp(out / "summary.json"));
  EXPECT_EQ(j["duration_s"].get<double>(), 10.0);
  EXPECT_GT(j["wall_s"].get<double>(), 0.0);
  EXPECT_GT(j["realtime_factor"].get<double>(), 1.0);
  for (const char* key : {"heading_deg", "course_deg", "sog_mps", "u_mps", "x_m", "y_m", "wave_amplitude_m",
                          "wave_period_s", "wave_length_m"}) {
    EXPECT_TRUE(j["final"].contains(key)) << key;
    EXPECT_TRUE(j["steady"].contains(key)) << key;
  }
}

TEST(Outputs, SameSeedSameResultsDifferentSeedDifferentResults) {
  auto hash = [](const std::string& seed, const std::string& name) {
    const fs::path out = freshDir(name);
    const CliResult r = runCli("run " + scenarioPath("default.yaml") + " --quiet --set duration_s=60 --set seed=" +
                                   seed + " --out " + out.string(),
                               out);
    EXPECT_EQ(r.exit_code, 0) << r.err;
    return nlohmann::json::parse(slurp(out / "summary.json"))["state_hash"].get<std::string>();
  };
  EXPECT_EQ(hash("7", "seed7a"), hash("7", "seed7b"));
  EXPECT_NE(hash("7", "seed7c"), hash("8", "seed8"));
}

// bad input: one error line naming the place, exit code 2
CliResult runBad(const std::string& yaml, const std::string& name, const std::string& extra = "") {
  const fs::path dir = freshDir(name);
  const fs::path file = dir / "bad.yaml";
  std::ofstream(file) << yaml;
  return runCli("run " + file.string() + " --quiet --out " + (dir / "out").string() + extra, dir);
}

void expectOneErrorLine(const CliResult& r, const std::string& fragment) {
  EXPECT_EQ(r.exit_code, 2);
  ASSERT_FALSE(r.err.empty());
  EXPECT_EQ(r.err.find('\n'), r.err.size() - 1) << "more than one line: " << r.err;
  EXPECT_NE(r.err.find(fragment), std::string::npos) << r.err;
}

const char* kGood =
    "duration_s: 10\n"
    "vessel:\n"
    "  model: surge_yaw\n"
    "  control: {mode: direct, nL_rpm: 500, nR_rpm: 500}\n";

TEST(BadInput, MalformedYaml) { expectOneErrorLine(runBad("duration_s: [10\nvessel: {}\n", "malformed"), "bad.yaml:"); }

TEST(BadInput, WrongType) {
  const CliResult r = runBad("duration_s: ten\nvessel: {}\n", "wrongtype");
  expectOneErrorLine(r, "bad.yaml:1:13: duration_s:");
}

TEST(BadInput, UnknownKey) {
  const CliResult r = runBad(std::string(kGood) + "colour: blue\n", "unknown");
  expectOneErrorLine(r, "bad.yaml:5:1:");
  EXPECT_NE(r.err.find("colour"), std::string::npos);
}

TEST(BadInput, OutOfRange) {
  const CliResult r = runBad(std::string(kGood) + "environment:\n  current: {mode: manual, speed_kn: 9}\n", "range");
  expectOneErrorLine(r, "bad.yaml:6:");
  EXPECT_NE(r.err.find("environment.current.speed_kn"), std::string::npos);
}

TEST(BadInput, MissingFile) {
  const fs::path dir = freshDir("missing");
  const CliResult r = runCli("run " + (dir / "nope.yaml").string() + " --quiet", dir);
  expectOneErrorLine(r, "nope.yaml");
}

TEST(BadInput, BadOverride) {
  const CliResult r = runBad(kGood, "override", " --set duration_s=-5");
  expectOneErrorLine(r, "--set duration_s=-5");
}

TEST(BadInput, BadCommandLine) {
  const fs::path dir = freshDir("cmdline");
  EXPECT_EQ(runCli("frobnicate", dir).exit_code, 2);
  EXPECT_EQ(runCli("run", dir).exit_code, 2);
}

}  // namespace

namespace {

// thesis chapter 4.3/4.4 through the shipped scenario files and the CLI
TEST(Validation, Seed43Waypoint) {
  const auto j = runValidation("validation/4.3-waypoint.yaml", "43");
  const auto& leg = j["navigation"]["legs"][0];
  EXPECT_TRUE(leg["reached"].get<bool>());
  EXPECT_LE(leg["arrival_error_m"].get<double>(), 3.0);
  EXPECT_NEAR(leg["steady_course_deg"].get<double>(), 25.0, 1.0);
  EXPECT_LT(leg["steady_max_xte_m"].get<double>(), 1.0);
  EXPECT_EQ(j["final"]["nl_rpm"].get<double>(), 0.0);
  EXPECT_EQ(j["final"]["nr_rpm"].get<double>(), 0.0);
}

TEST(Validation, Seed44WaypointWithCurrent) {
  const auto j = runValidation("validation/4.4-waypoint-current.yaml", "44");
  const auto& leg = j["navigation"]["legs"][0];
  EXPECT_TRUE(leg["reached"].get<bool>());
  EXPECT_NEAR(leg["steady_course_deg"].get<double>(), 236.09, 1.0);
  EXPECT_NEAR(leg["steady_heading_deg"].get<double>(), 258.6, 1.5);
  // after arrival the motors stop and the current carries the vessel east
  EXPECT_EQ(j["final"]["nl_rpm"].get<double>(), 0.0);
  EXPECT_NEAR(j["final"]["sog_mps"].get<double>(), 2.0 * 1852.0 / 3600.0, 0.01);
  EXPECT_NEAR(j["final"]["course_deg"].get<double>(), 90.0, 1.0);
}

TEST(Validation, FollowLineOffLivornoHarbour) {
  const auto j = runValidation("livorno-harbour-follow-line.yaml", "followline");
  const auto& legs = j["navigation"]["legs"];
  ASSERT_EQ(legs.size(), 4u);
  for (const auto& leg : legs) {
    EXPECT_TRUE(leg["reached"].get<bool>()) << leg.dump();
    EXPECT_LT(leg["steady_max_xte_m"].get<double>(), 1.0) << leg.dump();
  }
}

TEST(BadInput, MinSpeedAboveCruiseSpeed) {
  const CliResult r = runBad(
      "vessel:\n  control:\n    mode: navigation\n    mission:\n"
      "      - {mode: waypoint, wp2: {x_m: 100, y_m: 0}, cruise_speed_mps: 1.0, min_speed_mps: 1.5}\n",
      "minspeed");
  expectOneErrorLine(r, "vessel.control.mission.0.min_speed_mps: expected min_speed_mps <= cruise_speed_mps");
}

}  // namespace

namespace {

std::vector<nlohmann::json> readJsonLines(const fs::path& p) {
  std::vector<nlohmann::json> out;
  std::ifstream in(p);
  std::string line;
  while (std::getline(in, line)) out.push_back(nlohmann::json::parse(line));
  return out;
}

// thesis chapter 4.5/4.6: the range sensors near the Livorno coast, through the CLI and its recordings
TEST(Sensors, Seed45LaserAndSonarSeeTheCoastTheBoatsAndTheShallow) {
  const fs::path out = freshDir("45");
  const CliResult r = runCli("run " + scenarioPath("validation/4.5-sensors.yaml") + " --quiet --out " + out.string(), out);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto scans = readJsonLines(out / "laser.jsonl");
  ASSERT_EQ(scans.size(), 801u);  // 40 Hz for 20 s, and the scan at t = 0
  const auto& last = scans.back();
  ASSERT_EQ(last["ranges_mm"].size(), 1081u);
  // index 540 ahead: the broadside boat 15 m north, 2.5 m wide -> its near side at 13.75 m
  EXPECT_NEAR(last["ranges_mm"][540].get<int>(), 13750, 2);
  EXPECT_EQ(last["hits"][540].get<int>(), 2);
  // index 180 to starboard (east): the coast, about 24 m away (0.0003 deg of longitude)
  EXPECT_NEAR(last["ranges_mm"][180].get<int>(), 24000, 800);
  EXPECT_EQ(last["hits"][180].get<int>(), 1);
  // no sea returns in a calm sea
  for (const auto& scan : scans)
    for (const auto& h : scan["hits"]) ASSERT_NE(h.get<int>(), 3);

  const auto sonar = readJsonLines(out / "sonar.jsonl");
  int pings = 0, sweeps = 0;
  for (const auto& m : sonar) {
    if (m["kind"] == "ping") {
      ++pings;
      if (m["line"] == 0) {
        // the shallow 10 m to port, 4 m wide: its near edge at 8 m = bin 32 of 100 over 25 m
        EXPECT_EQ(m["bearing_deg"].get<double>(), -90.0);
        int first = -1;
        for (int b = 0; b < 100 && first < 0; ++b)
          if (m["bins"][b].get<int>() == 100) first = b;
        EXPECT_EQ(first, 32);
      }
    } else {
      ++sweeps;
      EXPECT_EQ(m["matrix"].size(), 100u);
    }
  }
  // one ping every 2 * 25 m / 1500 m/s = 33.3 ms: 20 s hold 601 pings (t = 0 .. 20 s in steps of 10 ms)
  EXPECT_NEAR(pings, 20.0 / (2 * 25.0 / 1500.0), 101);
  EXPECT_GE(sweeps, 5);
  const auto j = nlohmann::json::parse(slurp(out / "summary.json"));
  EXPECT_TRUE(j["events"].empty());
  EXPECT_TRUE(fs::exists(out / "track.png"));
}

TEST(Sensors, Seed46LaserSeesTheSeaSurface) {
  const fs::path out = freshDir("46s");
  const CliResult r =
      runCli("run " + scenarioPath("validation/4.6-sensors-waves.yaml") + " --quiet --out " + out.string(), out);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  std::size_t sea = 0, beams = 0;
  for (const auto& scan : readJsonLines(out / "laser.jsonl")) {
    for (std::size_t i = 0; i < scan["hits"].size(); ++i) {
      ++beams;
      if (scan["hits"][i].get<int>() == 3) {
        ++sea;
        ASSERT_LE(scan["ranges_mm"][i].get<int>(), 30000);  // a return just short of 30 m rounds to 30000 mm
      }
    }
  }
  EXPECT_GT(sea, beams / 10);
  const auto j = nlohmann::json::parse(slurp(out / "summary.json"));
  EXPECT_NEAR(j["final"]["wave_amplitude_m"].get<double>(), 0.92, 0.01);
}

TEST(Events, GroundingOnAShallowStopsTheVesselAndIsReported) {
  const CliResult r = runBad(
      "duration_s: 60\nworld: {map: none, shallows: [{x_m: 40, y_m: 0, length_m: 20, width_m: 10, depth_m: 0.1}]}\n"
      "vessel: {control: {mode: direct, nL_rpm: 700, nR_rpm: 700}}\n"
      "environment: {current: {mode: manual}, wind: {mode: manual}}\n",
      "grounding", "");
  EXPECT_EQ(r.exit_code, 0) << r.err;
  const auto j = nlohmann::json::parse(slurp(freshDirPath("grounding") / "out" / "summary.json"));
  ASSERT_EQ(j["events"].size(), 1u);
  EXPECT_EQ(j["events"][0]["kind"], "grounding");
  EXPECT_EQ(j["events"][0]["other"], "shallow 0");
  // the bow reaches the ellipse's south end (x = 30 m) at about 30 - 1 m (half the hull)
  EXPECT_NEAR(j["final"]["x_m"].get<double>(), 29.0, 0.5);
  EXPECT_EQ(j["final"]["sog_mps"].get<double>(), 0.0);
}

TEST(Events, CollisionWithABoat) {
  const CliResult r = runBad(
      "duration_s: 60\nworld: {map: none, boats: [{x_m: 50, y_m: 0, heading_deg: 90, length_m: 8, width_m: 2.5}]}\n"
      "vessel: {control: {mode: direct, nL_rpm: 700, nR_rpm: 700}}\n"
      "environment: {current: {mode: manual}, wind: {mode: manual}}\n",
      "collision", "");
  EXPECT_EQ(r.exit_code, 0) << r.err;
  const auto j = nlohmann::json::parse(slurp(freshDirPath("collision") / "out" / "summary.json"));
  ASSERT_EQ(j["events"].size(), 1u);
  EXPECT_EQ(j["events"][0]["kind"], "collision");
  EXPECT_EQ(j["events"][0]["other"], "boat 0");
}

TEST(BadInput, WaypointOnLandIsRejected) {
  // 43.56 N 10.32 E is inland of Livorno
  const CliResult r = runBad(
      "vessel:\n  control:\n    mode: navigation\n    mission:\n"
      "      - {mode: waypoint, wp2: {lat_deg: 43.56, lon_deg: 10.32}}\n",
      "wpland");
  expectOneErrorLine(r, "bad.yaml:5:9: vessel.control.mission.0: expected a valid moveTo: ");
  EXPECT_NE(r.err.find("land"), std::string::npos) << r.err;
}

TEST(BadInput, StartOnLandIsRejected) {
  const CliResult r = runBad("vessel: {initial: {lat_deg: 43.56, lon_deg: 10.32}}\n", "startland");
  expectOneErrorLine(r, "vessel.initial.lat_deg: expected the vessel's initial position on water");
}

TEST(BadInput, UnknownRecordedSensor) {
  const CliResult r = runBad(kGood, "record", " --record laser,radar");
  expectOneErrorLine(r, "--record radar");
}

}  // namespace

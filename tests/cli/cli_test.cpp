// The `asvsim run` program as a user runs it: the validation scenarios shipped
// in scenarios/validation/ give the seed's chapter 4 numbers in summary.json,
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

namespace {

namespace fs = std::filesystem;

struct CliResult {
  int exit_code = -1;
  std::string err;
};

std::string slurp(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

fs::path freshDir(const std::string& name) {
  const fs::path d = fs::temp_directory_path() / ("asvsim_cli_test_" + std::to_string(::getpid())) / name;
  fs::remove_all(d);
  fs::create_directories(d);
  return d;
}

CliResult runCli(const std::string& args, const fs::path& dir) {
  const fs::path err = dir / "stderr.txt";
  const std::string cmd = std::string(ASVSIM_CLI) + " " + args + " 2>" + err.string() + " >/dev/null";
  const int status = std::system(cmd.c_str());
  CliResult r;
  r.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  r.err = slurp(err);
  return r;
}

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

// seed chapter 4.3/4.4 through the shipped scenario files and the CLI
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

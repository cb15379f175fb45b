// The client in a second language: examples/python/asvsim_client.py (written
// from docs/protocol.md alone) drives the vessel in a square in lockstep.

#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <sstream>
#include <vector>

#include "service_test_support.hpp"

namespace asvsim::testing {
namespace {

struct Row {
  double t_s, x_m, y_m, heading_deg;
  int leg;
};

double angleDiffDeg(double a, double b) { return std::remainder(a - b, 360.0); }

TEST(PythonClient, DrivesASquareThroughFourHeadings) {
  if (std::system("python3 -c 'import sys' >/dev/null 2>&1") != 0) GTEST_SKIP() << "no python3";
  TempDir tmp("python");
  service::ServiceOptions o;
  o.clock = service::ClockMode::kLockstep;
  o.duration_s = 130.0;
  ServedScenario server(stillWaterScenario(130.0), o, tmp.path / "run");
  const fs::path out = tmp.path / "track.csv";
  const fs::path err = tmp.path / "client.stderr";
  const std::string cmd = "timeout 120 python3 " + std::string(ASVSIM_SOURCE_DIR) +
                          "/examples/python/asvsim_client.py --connect " + server.endpoint("unix:") + " --leg-s 30 >" +
                          out.string() + " 2>" + err.string();
  ASSERT_EQ(std::system(cmd.c_str()), 0) << slurp(err);

  std::vector<Row> rows;
  std::istringstream in(slurp(out));
  std::string line;
  std::getline(in, line);
  ASSERT_EQ(line, "t_s,x_m,y_m,heading_deg,leg");
  while (std::getline(in, line)) {
    Row r{};
    ASSERT_EQ(std::sscanf(line.c_str(), "%lf,%lf,%lf,%lf,%d", &r.t_s, &r.x_m, &r.y_m, &r.heading_deg, &r.leg), 5)
        << line;
    rows.push_back(r);
  }
  ASSERT_GE(rows.size(), 115u) << slurp(err);
  EXPECT_NEAR(rows.back().t_s, 120.0, 1.5);

  // the last 10 s of each leg: on the leg's heading, and moving that way
  const double want[4] = {0.0, 90.0, 180.0, 270.0};
  for (int leg = 0; leg < 4; ++leg) {
    std::vector<Row> tail;
    for (const Row& r : rows)
      if (r.t_s >= leg * 30.0 + 20.0 && r.t_s < leg * 30.0 + 30.0) tail.push_back(r);
    ASSERT_GE(tail.size(), 8u) << "leg " << leg;
    for (const Row& r : tail) EXPECT_NEAR(angleDiffDeg(r.heading_deg, want[leg]), 0.0, 5.0) << "leg " << leg << " t " << r.t_s;
    const double dx = tail.back().x_m - tail.front().x_m, dy = tail.back().y_m - tail.front().y_m;
    const double track = std::fmod(std::atan2(dy, dx) * 180.0 / M_PI + 360.0, 360.0);
    EXPECT_NEAR(angleDiffDeg(track, want[leg]), 0.0, 5.0) << "leg " << leg;
  }
}

}  // namespace
}  // namespace asvsim::testing

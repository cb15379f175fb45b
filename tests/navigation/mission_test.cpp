// moveTo validation: every rejected field is named in the message.

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <stdexcept>

#include "asvsim/core/units.hpp"
#include "asvsim/navigation/mission.hpp"

namespace asvsim {
namespace {

MoveTo valid() {
  MoveTo m;
  m.mode = MoveToMode::kFollowLine;
  m.wp1 = PointNed{0.0, 0.0};
  m.wp2 = PointNed{100.0, 50.0};
  m.params = MoveToParams{};
  return m;
}

// a test world: water everywhere except a round island of radius 50 m at (200, 0)
bool islandWater(double x_m, double y_m) { return std::hypot(x_m - 200.0, y_m) > 50.0; }

::testing::AssertionResult rejectedNaming(const MoveTo& m, const std::string& field, const IsWater& w = {},
                                          const Georef* g = nullptr) {
  const std::string e = validateMoveTo(m, w, g);
  if (e.empty()) return ::testing::AssertionFailure() << "accepted";
  if (e.find(field) == std::string::npos) return ::testing::AssertionFailure() << "message does not name " << field << ": " << e;
  return ::testing::AssertionSuccess() << e;
}

TEST(MoveToValidation, AcceptsAValidMessage) {
  EXPECT_EQ(validateMoveTo(valid()), "");
  EXPECT_EQ(validateMoveTo(valid(), islandWater), "");
  MoveTo no_params = valid();
  no_params.params.reset();
  EXPECT_EQ(validateMoveTo(no_params), "");
}

TEST(MoveToValidation, RejectsMinSpeedAboveCruiseSpeed) {
  MoveTo m = valid();
  m.params->min_speed_mps = 2.0;
  EXPECT_TRUE(rejectedNaming(m, "moveTo.params.min_speed_mps"));
  EXPECT_NE(validateMoveTo(m).find("cruise_speed_mps (1.5)"), std::string::npos);
  EXPECT_NE(validateMoveTo(m).find("found 2"), std::string::npos);
  m.params->min_speed_mps = 1.5;  // equal is fine
  EXPECT_EQ(validateMoveTo(m), "");
}

TEST(MoveToValidation, RejectsBadNumbers) {
  MoveTo m = valid();
  m.params->tolerance_m = -1.0;
  EXPECT_TRUE(rejectedNaming(m, "moveTo.params.tolerance_m"));
  m = valid();
  m.params->cruise_speed_mps = 0.0;
  EXPECT_TRUE(rejectedNaming(m, "moveTo.params.cruise_speed_mps"));
  m = valid();
  m.params->min_speed_mps = -0.1;
  EXPECT_TRUE(rejectedNaming(m, "moveTo.params.min_speed_mps"));
  m = valid();
  m.params->max_yaw_rate_radps = -0.1;
  EXPECT_TRUE(rejectedNaming(m, "moveTo.params.max_yaw_rate_radps"));
  m = valid();
  m.params->arrival_heading_tolerance_rad = 4.0;
  EXPECT_TRUE(rejectedNaming(m, "moveTo.params.arrival_heading_tolerance_rad"));
  m = valid();
  m.params->arrival_heading_rad = std::numeric_limits<double>::quiet_NaN();
  EXPECT_TRUE(rejectedNaming(m, "moveTo.params.arrival_heading_rad"));
  m = valid();
  m.wp2 = PointNed{std::numeric_limits<double>::infinity(), 0.0};
  EXPECT_TRUE(rejectedNaming(m, "moveTo.wp2.x_m"));
  m = valid();
  m.wp1 = LatLon{91.0, 0.0};
  EXPECT_TRUE(rejectedNaming(m, "moveTo.wp1.lat_deg"));
  m = valid();
  m.wp2 = LatLon{0.0, 181.0};
  EXPECT_TRUE(rejectedNaming(m, "moveTo.wp2.lon_deg"));
}

TEST(MoveToValidation, RejectsAFollowLineOfZeroLength) {
  MoveTo m = valid();
  m.wp1 = m.wp2;
  EXPECT_TRUE(rejectedNaming(m, "moveTo.wp2"));
  m.mode = MoveToMode::kWaypoint;  // WP1 is not used in waypoint mode
  EXPECT_EQ(validateMoveTo(m), "");
}

TEST(MoveToValidation, RejectsWaypointsOnLand) {
  MoveTo m = valid();
  m.wp2 = PointNed{200.0, 10.0};  // on the island
  EXPECT_TRUE(rejectedNaming(m, "moveTo.wp2", islandWater));
  EXPECT_NE(validateMoveTo(m, islandWater).find("land"), std::string::npos);
  EXPECT_EQ(validateMoveTo(m), "");  // no predicate: no land
  m = valid();
  m.wp1 = PointNed{180.0, 0.0};
  EXPECT_TRUE(rejectedNaming(m, "moveTo.wp1", islandWater));
  m.mode = MoveToMode::kWaypoint;  // WP1 unused: not checked
  EXPECT_EQ(validateMoveTo(m, islandWater), "");
}

TEST(MoveToValidation, ChecksLatLonWaypointsAgainstLandThroughTheGeoreference) {
  const Georef geo(LatLon{43.55, 10.28});
  MoveTo m = valid();
  m.wp2 = geo.toLatLon({200.0, 0.0});
  EXPECT_EQ(validateMoveTo(m, islandWater), "");  // cannot place it without a georeference
  EXPECT_TRUE(rejectedNaming(m, "moveTo.wp2", islandWater, &geo));
  m.wp2 = geo.toLatLon({100.0, 100.0});
  EXPECT_EQ(validateMoveTo(m, islandWater, &geo), "");
  const PointNed p = resolveWaypoint(m.wp2, &geo);
  EXPECT_NEAR(p.x_m, 100.0, 1e-6);
  EXPECT_NEAR(p.y_m, 100.0, 1e-6);
  EXPECT_THROW(resolveWaypoint(m.wp2, nullptr), std::invalid_argument);
}

TEST(MoveToValidation, RequireThrowsInvalidArgumentWithTheMessage) {
  MoveTo m = valid();
  m.params->tolerance_m = -2.0;
  try {
    requireValidMoveTo(m);
    FAIL() << "no throw";
  } catch (const std::invalid_argument& e) {
    EXPECT_EQ(std::string(e.what()), "moveTo.params.tolerance_m: expected a radius >= 0, found -2");
  }
  EXPECT_NO_THROW(requireValidMoveTo(valid()));
}

}  // namespace
}  // namespace asvsim

// Boats on routes in the world (issue 17 item 1): World's traffic stage moves
// a boat with a route along it (positions at the times the legs give), the
// sensors' queries find it where it is, run-time edits keep to the route, and
// the scenario loader reads `route` with located errors and writes it back.

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "asvsim/core/units.hpp"
#include "asvsim/scenario/scenario.hpp"
#include "asvsim/scenario/scenario_writer.hpp"
#include "asvsim/world/validate.hpp"
#include "asvsim/world/world.hpp"
#include "support/error_message.hpp"
#include "test_maps.hpp"

namespace asvsim {
namespace {

using ::testing::HasSubstr;
using testing::openSeaMap;
using testing::straightCoastMap;

// 100 m north at 2 m/s (50 s), 50 m east at 1 m/s (100 s), 100 m south at 4 m/s (125 s)
BoatDef routeBoat(bool loop) {
  BoatDef d;
  d.route = {{{-50, -20, 4.0}, {50, -20, 2.0}, {50, 30, 1.0}, {-50, 30, 4.0}}, loop};
  return d;
}

// steps the world by dt until t_end (the last step shortened to land on it)
void stepTo(World& w, double& t, double t_end, double dt) {
  const WaveState calm{};
  while (t + dt < t_end - 1e-12) {
    w.stepTraffic(calm, dt);
    t += dt;
  }
  if (t_end > t) w.stepTraffic(calm, t_end - t);
  t = t_end;
}

TEST(RouteTraffic, ABoatOnARouteStartsAtItsFirstPointHeadingAlongTheFirstLeg) {
  World w(openSeaMap());
  const BoatId id = w.addBoat(routeBoat(false));
  const Boat& b = w.boat(id);
  EXPECT_EQ(b.state.x_m, -50.0);
  EXPECT_EQ(b.state.y_m, -20.0);
  EXPECT_NEAR(b.state.heading_rad, 0.0, 1e-12);
  EXPECT_EQ(b.state.speed_mps, 2.0);
  // the definition's pose is the route's start, as the scenario writer and the hash see it
  EXPECT_EQ(b.def.x_m, -50.0);
  EXPECT_EQ(b.def.speed_mps, 2.0);
  EXPECT_NEAR(b.hull[0].x, -50.0 + 0.5 * b.def.length_m, 1e-12);  // bow forward along the leg
}

TEST(RouteTraffic, PositionsAtKnownTimesWhateverTheStep) {
  for (const double dt : {0.01, 0.05, 0.7}) {
    World w(openSeaMap());
    const BoatId id = w.addBoat(routeBoat(false));
    double t = 0.0;
    struct Expect {
      double t_s, x_m, y_m, heading_deg, speed_mps;
    };
    // mid-leg (with the leg's heading and speed) and at the waypoints: x, y from the legs' lengths and speeds
    const double any = std::nan("");
    for (const Expect& e : {Expect{20, -10, -20, 0, 2}, Expect{50, 50, -20, any, any}, Expect{80, 50, 10, 90, 1},
                            Expect{100, 50, 30, any, any}, Expect{110, 10, 30, 180, 4}, Expect{125, -50, 30, 180, 0},
                            Expect{200, -50, 30, 180, 0}}) {
      stepTo(w, t, e.t_s, dt);
      const BoatState& s = w.boat(id).state;
      EXPECT_NEAR(s.x_m, e.x_m, 1e-8) << "dt " << dt << " t " << e.t_s;
      EXPECT_NEAR(s.y_m, e.y_m, 1e-8) << "dt " << dt << " t " << e.t_s;
      if (std::isnan(e.speed_mps)) continue;  // on a waypoint: the leg ending or the next one, as the rounding falls
      EXPECT_NEAR(radToDeg(s.heading_rad), e.heading_deg, 1e-8) << "dt " << dt << " t " << e.t_s;
      EXPECT_EQ(s.speed_mps, e.speed_mps) << "dt " << dt << " t " << e.t_s;
    }
    EXPECT_TRUE(w.boat(id).state.route.finished);
  }
}

TEST(RouteTraffic, ALoopingRouteComesBackToItsStart) {
  World w(openSeaMap());
  const BoatId id = w.addBoat(routeBoat(true));
  double t = 0.0;
  // 125 s along the three legs, then the closing leg: 50 m west at the first point's 4 m/s (12.5 s)
  stepTo(w, t, 137.5, 0.01);
  EXPECT_NEAR(w.boat(id).state.x_m, -50.0, 1e-8);
  EXPECT_NEAR(w.boat(id).state.y_m, -20.0, 1e-8);
  stepTo(w, t, 157.5, 0.01);  // and 20 s up the first leg again
  EXPECT_NEAR(w.boat(id).state.x_m, -10.0, 1e-8);
  EXPECT_FALSE(w.boat(id).state.route.finished);
}

TEST(RouteTraffic, ARouteBoatDoesNotTurnBackAtTheCoast) {
  // a leg toward the coast at x = 20 that ends 2 m short of it: a straight boat turns back
  // when its bow (4 m ahead) reaches land; the route boat sails to its waypoint
  World w(straightCoastMap(20.0));
  BoatDef d;
  d.route = {{{-40, 0, 0}, {18, 0, 2.0}}, false};
  const BoatId id = w.addBoat(d);
  double t = 0.0;
  stepTo(w, t, 40.0, 0.01);
  EXPECT_NEAR(w.boat(id).state.x_m, 18.0, 1e-9);
  EXPECT_NEAR(w.boat(id).state.heading_rad, 0.0, 1e-12);
}

TEST(RouteTraffic, TheSensorQueriesFindTheBoatWhereTheRouteHasTakenIt) {
  World w(openSeaMap());
  const BoatId id = w.addBoat(routeBoat(false));
  double t = 0.0;
  stepTo(w, t, 80.0, 0.05);  // at (50, 10), heading east
  int found = 0;
  w.forEachBoatInBox(Box2{45, 5, 55, 15}, [&](const Boat&, BoatId b) { found += b == id; });
  EXPECT_EQ(found, 1);
  found = 0;
  w.forEachBoatInBox(Box2{-55, -25, -45, -15}, [&](const Boat&, BoatId b) { found += b == id; });
  EXPECT_EQ(found, 0);  // no longer listed at its start
  // a ray from the south-west along y = 10 reaches the hull
  double t_limit = 200.0;
  bool offered = false;
  w.forEachBoatAlongRay({-100, 10}, {1, 0}, t_limit, [&](const Boat&, BoatId b) { offered = offered || b == id; });
  EXPECT_TRUE(offered);
}

TEST(RouteTraffic, EditsKeepToTheRoute) {
  World w(openSeaMap());
  const BoatId id = w.addBoat(routeBoat(false));
  EXPECT_THROW(w.setBoatSpeed(id, 3.0), std::invalid_argument);
  // moved aside, it heads for the waypoint it was sailing to: (50, -20) from (0, -70) is north-east
  w.moveBoat(id, 0.0, -70.0, 0.0);
  w.stepTraffic(WaveState{}, 0.01);
  EXPECT_NEAR(radToDeg(w.boat(id).state.heading_rad), 45.0, 1e-9);
  EXPECT_EQ(w.boat(id).state.route.next, 1u);
}

TEST(RouteTraffic, ValidationNamesTheRouteField) {
  const auto map = straightCoastMap(20.0);
  BoatDef d;
  d.route = {{{-50, -20, 0.0}, {0, -20, 2.0}, {0, 30, 1.0}, {-50, 30, 4.0}}, false};
  d.x_m = -50;
  d.y_m = -20;
  EXPECT_FALSE(validateBoatDef(d, map.get()));

  BoatDef one = d;
  one.route.points.resize(1);
  auto err = validateBoatDef(one, map.get());
  ASSERT_TRUE(err);
  EXPECT_EQ(err->field, "route.points");

  BoatDef slow = d;
  slow.route.points[2].speed_mps = 0.0;
  err = validateBoatDef(slow, map.get());
  ASSERT_TRUE(err);
  EXPECT_EQ(err->field, "route.points.2.speed_mps");

  BoatDef loop = d;
  loop.route.loop = true;
  loop.route.points[0].speed_mps = 0.0;  // the closing leg of a loop needs a speed
  err = validateBoatDef(loop, map.get());
  ASSERT_TRUE(err);
  EXPECT_EQ(err->field, "route.points.0.speed_mps");

  BoatDef ashore = d;
  ashore.route.points[1].x_m = 60.0;  // beyond the coast at x = 20
  err = validateBoatDef(ashore, map.get());
  ASSERT_TRUE(err);
  EXPECT_EQ(err->field, "route.points.1.x_m");
  EXPECT_THAT(err->message, HasSubstr("on land"));

  World w(openSeaMap());
  BoatDef off = routeBoat(false);
  off.route.points[3].y_m = 900.0;  // off the 1 km map
  EXPECT_THROW(w.addBoat(off), std::invalid_argument);
}

const char* const kRouteScenario = R"(world:
  map: none
  boats:
    - {x_m: 100, y_m: 0, heading_deg: 90, speed_mps: 1}
    - length_m: 12
      conduct: colregs
      route:
        loop: true
        points:
          - {x_m: 0, y_m: 200, speed_mps: 3}
          - {x_m: 300, y_m: 200, speed_mps: 2}
          - {lat_deg: 43.5527, lon_deg: 10.28, speed_mps: 1.5}
vessel: {}
)";

TEST(RouteTraffic, TheScenarioReadsARoute) {
  const Scenario s = parseScenario(kRouteScenario, "test.yaml");
  ASSERT_EQ(s.world.boats.size(), 2u);
  EXPECT_FALSE(s.world.boats[0].hasRoute());
  const BoatDef& b = s.world.boats[1];
  ASSERT_TRUE(b.hasRoute());
  EXPECT_TRUE(b.route.loop);
  ASSERT_EQ(b.route.points.size(), 3u);
  EXPECT_EQ(b.route.points[1].x_m, 300.0);
  EXPECT_EQ(b.route.points[1].speed_mps, 2.0);
  EXPECT_EQ(b.route.points[0].speed_mps, 3.0);
  EXPECT_NEAR(b.route.points[2].x_m, 300.0, 1.0);  // 0.0027 deg of latitude north of the origin
  EXPECT_EQ(b.x_m, 0.0);
  EXPECT_EQ(b.y_m, 200.0);
  EXPECT_EQ(b.length_m, 12.0);
}

TEST(RouteTraffic, TheScenarioWriterWritesTheRouteBack) {
  const Scenario s = parseScenario(kRouteScenario, "test.yaml");
  ScenarioEdits e;
  e.boats = s.world.boats;
  const Scenario again = parseScenario(writeScenarioYaml(kRouteScenario, e), "again.yaml");
  ASSERT_EQ(again.world.boats.size(), 2u);
  const BoatDef& b = again.world.boats[1];
  ASSERT_TRUE(b.hasRoute());
  EXPECT_TRUE(b.route.loop);
  ASSERT_EQ(b.route.points.size(), 3u);
  for (std::size_t i = 0; i < 3; ++i) {
    EXPECT_EQ(b.route.points[i].x_m, s.world.boats[1].route.points[i].x_m);
    EXPECT_EQ(b.route.points[i].y_m, s.world.boats[1].route.points[i].y_m);
    EXPECT_EQ(b.route.points[i].speed_mps, s.world.boats[1].route.points[i].speed_mps);
  }
  EXPECT_FALSE(again.world.boats[0].hasRoute());
  EXPECT_EQ(b.conduct, BoatConduct::kColregs);
  EXPECT_EQ(again.world.boats[0].conduct, BoatConduct::kPlain);
}

std::string boatsError(const std::string& boat) {
  return testing::scenarioError("world:\n  map: none\n  boats:\n    - " + boat + "\nvessel: {}\n");
}

TEST(RouteTraffic, RouteErrorsAreLocated) {
  EXPECT_THAT(boatsError("{x_m: 1, route: {points: [{x_m: 0, y_m: 0}, {x_m: 9, y_m: 0, speed_mps: 1}]}}"),
              HasSubstr("test.yaml:4:13: world.boats.0.x_m: expected no x_m beside route"));
  EXPECT_THAT(boatsError("{route: {points: [{x_m: 0, y_m: 0}]}}"),
              HasSubstr("world.boats.0.route.points: expected at least 2 points, found 1"));
  EXPECT_THAT(boatsError("{route: {points: [{x_m: 0, y_m: 0}, {x_m: 9, y_m: 0}]}}"),
              HasSubstr("world.boats.0.route.points.1.speed_mps: expected a number in (0, 30] (required for the leg that ends here)"));
  EXPECT_THAT(boatsError("{route: {loop: true, points: [{x_m: 0, y_m: 0}, {x_m: 9, y_m: 0, speed_mps: 1}]}}"),
              HasSubstr("world.boats.0.route.points.0.speed_mps: expected a number in (0, 30] (required for the leg that closes the loop)"));
  EXPECT_THAT(boatsError("{route: {points: [{x_m: 0, y_m: 0}, {x_m: 9, y_m: 0, speed_mps: 31}]}}"),
              HasSubstr("world.boats.0.route.points.1.speed_mps"));
  EXPECT_THAT(boatsError("{route: {points: [{x_m: 0, y_m: 0}, {x_m: 9, y_m: 0, speed_mps: 1, knots: 2}]}}"),
              HasSubstr("world.boats.0.route.points.1.knots"));
  EXPECT_THAT(boatsError("{route: [{x_m: 0, y_m: 0}]}"), HasSubstr("world.boats.0.route: expected a map, found a list"));
}

}  // namespace
}  // namespace asvsim

// COLREGS and reckless boats in the world's traffic stage: boats decide on
// the same picture, give way to each other and to the vessels passed in,
// go back to their course or route; the scenario keys `conduct` and
// `world.traffic` with located errors.

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>

#include "asvsim/core/units.hpp"
#include "asvsim/scenario/scenario.hpp"
#include "asvsim/world/world.hpp"
#include "support/error_message.hpp"
#include "test_maps.hpp"

namespace asvsim {
namespace {

using ::testing::HasSubstr;
using testing::openSeaMap;

BoatDef boat(double x, double y, double heading_deg, double speed, BoatConduct conduct) {
  BoatDef d;
  d.x_m = x;
  d.y_m = y;
  d.heading_rad = degToRad(heading_deg);
  d.speed_mps = speed;
  d.conduct = conduct;
  return d;
}

struct Pass {
  double cpa_m = 1e300;
  double max_turn_deg[2] = {0, 0}, min_turn_deg[2] = {0, 0};  // against the initial headings, starboard +
};

Pass sail(World& w, BoatId a, BoatId b, double duration_s, std::span<const ColregsTarget> vessels = {}) {
  Pass p;
  const double h0[2] = {w.boat(a).state.heading_rad, w.boat(b).state.heading_rad};
  const double dt = 0.05;
  for (int k = 0; k * dt < duration_s; ++k) {
    w.stepTraffic(WaveState{}, dt, vessels);
    const BoatState& sa = w.boat(a).state;
    const BoatState& sb = w.boat(b).state;
    p.cpa_m = std::min(p.cpa_m, std::hypot(sa.x_m - sb.x_m, sa.y_m - sb.y_m));
    const double turns[2] = {radToDeg(wrapPi(sa.heading_rad - h0[0])), radToDeg(wrapPi(sb.heading_rad - h0[1]))};
    for (int i = 0; i < 2; ++i) {
      p.max_turn_deg[i] = std::max(p.max_turn_deg[i], turns[i]);
      p.min_turn_deg[i] = std::min(p.min_turn_deg[i], turns[i]);
    }
  }
  return p;
}

TEST(ColregsTraffic, AHeadOnPairOfColregsBoatsPassPortToPort) {
  World w(openSeaMap());
  const BoatId a = w.addBoat(boat(-300, 0, 0, 2.0, BoatConduct::kColregs));
  const BoatId b = w.addBoat(boat(300, 0, 180, 2.0, BoatConduct::kColregs));
  EXPECT_EQ(w.colregsBoatCount(), 2u);
  const Pass p = sail(w, a, b, 300.0);
  const ColregsParams& c = w.trafficParams().colregs;
  for (int i = 0; i < 2; ++i) {
    EXPECT_GE(p.max_turn_deg[i], c.alteration_deg - 1e-9) << "boat " << i;
    EXPECT_GE(p.min_turn_deg[i], 0.0) << "boat " << i;  // never to port
  }
  EXPECT_GE(p.cpa_m, c.risk_cpa_m);
  // port to port: a (northbound) passed on the east side, b (southbound) on the west
  EXPECT_GT(w.boat(a).state.y_m, w.boat(b).state.y_m);
  // back on their courses
  EXPECT_NEAR(w.boat(a).state.heading_rad, 0.0, 1e-12);
  EXPECT_NEAR(w.boat(b).state.heading_rad, kPi, 1e-12);
}

TEST(ColregsTraffic, ARecklessBoatHoldsOnAndTheStandOnActsAtTheLastMoment) {
  World w(openSeaMap());
  // the reckless boat has the other on its starboard bow (it should give way); the COLREGS boat stands on
  const BoatId reckless = w.addBoat(boat(-150, 0, 0, 2.0, BoatConduct::kReckless));
  const BoatId stand_on = w.addBoat(boat(0, 150, 270, 2.0, BoatConduct::kColregs));
  const Pass p = sail(w, reckless, stand_on, 150.0);
  EXPECT_EQ(p.max_turn_deg[0], 0.0);
  EXPECT_EQ(p.min_turn_deg[0], 0.0);
  EXPECT_GT(p.max_turn_deg[1], 0.0);  // rule 17(b), to starboard (17(c))
  EXPECT_GE(p.min_turn_deg[1], 0.0);
}

TEST(ColregsTraffic, AColregsBoatGivesWayToTheVesselAndStaysClearOfItsPath) {
  World w(openSeaMap());
  // the vessel heads north from (-150, 0); the boat heading east from (0, -150) has it on its
  // starboard bow: it gives way
  const BoatId give_way = w.addBoat(boat(0, -150, 90, 2.0, BoatConduct::kColregs));
  const BoatId plain = w.addBoat(boat(400, 400, 0, 0.0, BoatConduct::kPlain));
  TrackPoint vessel{-150, 0, 0.0, 2.0};
  double max_turn = 0.0, min_turn = 0.0, cpa = 1e300;
  const double dt = 0.05;
  for (int k = 0; k * dt < 200.0; ++k) {
    const ColregsTarget target{vesselTargetKey(0), vessel};
    w.stepTraffic(WaveState{}, dt, std::span(&target, 1));
    vessel.x_m += vessel.speed_mps * dt;
    const BoatState& s = w.boat(give_way).state;
    const double turn = radToDeg(wrapPi(s.heading_rad - kPi / 2));
    max_turn = std::max(max_turn, turn);
    min_turn = std::min(min_turn, turn);
    cpa = std::min(cpa, std::hypot(s.x_m - vessel.x_m, s.y_m - vessel.y_m));
  }
  EXPECT_GE(max_turn, w.trafficParams().colregs.alteration_deg - 1e-9);
  EXPECT_GE(min_turn, 0.0);
  EXPECT_GE(cpa, w.trafficParams().colregs.risk_cpa_m);
  EXPECT_EQ(w.boat(plain).state.x_m, 400.0);  // a plain boat at rest stays so
}

TEST(ColregsTraffic, ARouteBoatThatGaveWayHeadsForItsWaypointAgain) {
  World w(openSeaMap());
  BoatDef r;
  r.route = {{{-300, 0, 0}, {300, 0, 2.0}}, false};
  r.conduct = BoatConduct::kColregs;
  const BoatId a = w.addBoat(r);
  const BoatId b = w.addBoat(boat(300, 0, 180, 2.0, BoatConduct::kColregs));
  const Pass p = sail(w, a, b, 400.0);
  EXPECT_GE(p.max_turn_deg[0], w.trafficParams().colregs.alteration_deg - 1e-9);
  EXPECT_GE(p.cpa_m, w.trafficParams().colregs.risk_cpa_m);
  // it reached the end of its route after all
  EXPECT_TRUE(w.boat(a).state.route.finished);
  EXPECT_NEAR(w.boat(a).state.x_m, 300.0, 1e-9);
  EXPECT_NEAR(w.boat(a).state.y_m, 0.0, 1e-9);
}

TEST(ColregsTraffic, TheScenarioKeys) {
  const Scenario s = parseScenario(R"(world:
  map: none
  traffic: {detection_range_m: 300, risk_cpa_m: 40, alteration_deg: 35, last_moment_range_m: 60, decision_period_s: 0.5}
  boats:
    - {x_m: 100, y_m: 0, conduct: colregs}
    - {x_m: 200, y_m: 0, conduct: reckless}
    - {x_m: 300, y_m: 0}
encounters: {head_on_course_deg: 8}
vessel: {}
)",
                                   "test.yaml");
  EXPECT_EQ(s.world.boats[0].conduct, BoatConduct::kColregs);
  EXPECT_EQ(s.world.boats[1].conduct, BoatConduct::kReckless);
  EXPECT_EQ(s.world.boats[2].conduct, BoatConduct::kPlain);
  EXPECT_EQ(s.world.traffic.colregs.detection_range_m, 300.0);
  EXPECT_EQ(s.world.traffic.colregs.risk_cpa_m, 40.0);
  EXPECT_EQ(s.world.traffic.colregs.alteration_deg, 35.0);
  EXPECT_EQ(s.world.traffic.colregs.max_alteration_deg, 90.0);
  EXPECT_EQ(s.world.traffic.colregs.last_moment_range_m, 60.0);
  EXPECT_EQ(s.world.traffic.decision_period_s, 0.5);

  const std::string head = "world:\n  map: none\n";
  EXPECT_THAT(testing::scenarioError(head + "  boats:\n    - {x_m: 1, y_m: 0, conduct: polite}\nvessel: {}\n"),
              HasSubstr("world.boats.0.conduct: expected plain, colregs or reckless"));
  EXPECT_THAT(testing::scenarioError(head + "  traffic: {alteration_deg: 120}\nvessel: {}\n"),
              HasSubstr("world.traffic.alteration_deg"));
  EXPECT_THAT(testing::scenarioError(head + "  traffic: {detection_range_m: 100, last_moment_range_m: 150}\nvessel: {}\n"),
              HasSubstr("world.traffic.last_moment_range_m"));
  EXPECT_THAT(testing::scenarioError(head + "  traffic: {cpa_m: 10}\nvessel: {}\n"), HasSubstr("world.traffic.cpa_m"));
}

}  // namespace
}  // namespace asvsim

#include "asvsim/world/world.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "asvsim/core/units.hpp"
#include "test_maps.hpp"

using namespace asvsim;
using asvsim::testing::openSeaMap;
using asvsim::testing::straightCoastMap;

TEST(World, BoatIdsCarryAGeneration) {
  World w(openSeaMap());
  BoatDef def;
  def.x_m = 10;
  const BoatId a = w.addBoat(def);
  EXPECT_TRUE(w.contains(a));
  EXPECT_EQ(w.boatCount(), 1u);
  EXPECT_TRUE(w.removeBoat(a));
  EXPECT_FALSE(w.contains(a));
  EXPECT_FALSE(w.removeBoat(a));  // stale: rejected, nothing changes
  EXPECT_THROW((void)w.boat(a), std::invalid_argument);
  EXPECT_THROW(w.moveBoat(a, 0, 0, 0), std::invalid_argument);
  const BoatId b = w.addBoat(def);  // reuses the slot with a new generation
  EXPECT_EQ(b.index, a.index);
  EXPECT_NE(b.generation, a.generation);
  EXPECT_FALSE(w.contains(a));
  EXPECT_TRUE(w.contains(b));
  EXPECT_THROW((void)w.boat(BoatId{}), std::invalid_argument);
  def.length_m = 0;
  EXPECT_THROW(w.addBoat(def), std::invalid_argument);
  def.length_m = 5;
  def.x_m = 5000;
  EXPECT_THROW(w.addBoat(def), std::invalid_argument);  // off the map
}

TEST(World, ShallowIdsCarryAGeneration) {
  World w(openSeaMap());
  ShallowDef def;
  const ShallowId s = w.addShallow(def);
  def.depth_m = 0.2;
  w.setShallow(s, def);
  EXPECT_DOUBLE_EQ(w.shallow(s).depth_m, 0.2);
  EXPECT_TRUE(w.removeShallow(s));
  EXPECT_FALSE(w.removeShallow(s));
  EXPECT_THROW((void)w.shallow(s), std::invalid_argument);
  EXPECT_THROW(w.setShallow(s, def), std::invalid_argument);
}

TEST(World, HeptagonHullHasLengthAndWidth) {
  const auto h = heptagonHull(10.0, 4.0);
  Box2 b;
  for (const Vec2 p : h) b.add(p);
  EXPECT_DOUBLE_EQ(b.max_x - b.min_x, 10.0);
  EXPECT_DOUBLE_EQ(b.max_y - b.min_y, 4.0);
  // convex: every turn has the same sign
  for (std::size_t i = 0; i < 7; ++i) EXPECT_GT(cross(h[(i + 1) % 7] - h[i], h[(i + 2) % 7] - h[(i + 1) % 7]), 0.0);
}

TEST(World, CopyIsIndependent) {
  World w(openSeaMap());
  BoatDef def;
  def.speed_mps = 1.0;
  const BoatId id = w.addBoat(def);
  const World snapshot = w;
  w.stepTraffic(WaveState{}, 10.0);
  EXPECT_NEAR(w.boat(id).state.x_m, 10.0, 1e-12);
  EXPECT_DOUBLE_EQ(snapshot.boat(id).state.x_m, 0.0);
  EXPECT_EQ(&w.map(), &snapshot.map());  // the map is shared
}

// a boat sailing north toward the coast at x = 20 turns back before its bow
// crosses it, keeps its speed, and turns again at the south edge of the map
TEST(World, BoatsTurnBackAtTheCoastAndTheMapEdge) {
  World w(straightCoastMap(20.0));
  BoatDef def;
  def.length_m = 8;
  def.speed_mps = 2.0;
  const BoatId id = w.addBoat(def);
  double max_x = -1e9, min_x = 1e9;
  int turns = 0;
  double heading = 0.0;
  for (int i = 0; i < 6000; ++i) {  // 600 s at 0.1 s
    w.stepTraffic(WaveState{}, 0.1);
    const BoatState& s = w.boat(id).state;
    max_x = std::max(max_x, s.x_m);
    min_x = std::min(min_x, s.x_m);
    if (s.heading_rad != heading) ++turns;
    heading = s.heading_rad;
    EXPECT_DOUBLE_EQ(s.speed_mps, 2.0);
  }
  EXPECT_LE(max_x + 4.0, 20.0);    // bow never on land
  EXPECT_GT(max_x + 4.0, 19.7);    // but it got within one step of it
  EXPECT_GE(min_x - 4.0, -500.0);  // stern... the bow (going south) stays on the map
  EXPECT_LT(min_x - 4.0, -499.7);
  EXPECT_GE(turns, 2);
}

TEST(World, BoatsRideTheWave) {
  World w(openSeaMap());
  BoatDef def;
  def.x_m = 13;
  def.y_m = -7;
  def.speed_mps = 0.5;
  def.heading_rad = 1.0;
  const BoatId id = w.addBoat(def);
  WaveState waves;
  waves.amplitude_m = 0.7;
  waves.period_s = 5;
  waves.length_m = 39;
  waves.toward_rad = 0.4;
  waves.phase_rad = 1.1;
  w.stepTraffic(waves, 1.0);
  const BoatState& s = w.boat(id).state;
  EXPECT_DOUBLE_EQ(s.heave_m, waveElevation(waves, s.x_m, s.y_m));
  EXPECT_NE(s.heave_m, 0.0);
}

// the boat index follows moves: a ray finds the boat where it is, not where it was
TEST(World, BoatIndexFollowsMoves) {
  World w(openSeaMap());
  BoatDef def;
  def.x_m = 50;
  const BoatId id = w.addBoat(def);
  auto boatsOnRay = [&](Vec2 o, Vec2 d) {
    int n = 0;
    double limit = 100;
    w.forEachBoatAlongRay(o, d, limit, [&](const Boat& b, BoatId) {
      double t0, t1;
      n += lineConvexPolygon(o, d, b.hull, t0, t1) && t1 >= 0 ? 1 : 0;
    });
    return n;
  };
  EXPECT_EQ(boatsOnRay({0, 0}, {1, 0}), 1);
  w.moveBoat(id, -300, 200, 0.0);
  EXPECT_EQ(boatsOnRay({0, 0}, {1, 0}), 0);
  EXPECT_EQ(boatsOnRay({-300, 150}, {0, 1}), 1);
  int in_box = 0;
  Box2 b;
  b.add({-310, 190});
  b.add({-290, 210});
  w.forEachBoatInBox(b, [&](const Boat&, BoatId) { ++in_box; });
  EXPECT_EQ(in_box, 1);
}

// a hull hanging over the map's edge: a ray that leaves the grid before it
// reaches the hull still finds it (the map and its boat grid start at y = -500)
TEST(World, ARayLeavingTheGridFindsAHullOverTheEdge) {
  World w(openSeaMap());
  BoatDef def;
  def.x_m = 100;
  def.y_m = -498;
  def.heading_rad = degToRad(90.0);  // along y: the hull spans y -502 .. -494
  const BoatId id = w.addBoat(def);
  auto hits = [&](Vec2 o, Vec2 d) {
    int n = 0;
    double limit = 200;
    w.forEachBoatAlongRay(o, d, limit, [&](const Boat& b, BoatId) {
      double t0, t1;
      n += lineConvexPolygon(o, d, b.hull, t0, t1) && t1 >= 0 && t0 <= 200 ? 1 : 0;
    });
    return n;
  };
  // from (0, -499) heading a little south of north: out of the grid at x = 50, at y = -501 by x = 100
  const Vec2 d = (1.0 / std::hypot(1.0, 0.02)) * Vec2{1.0, -0.02};
  EXPECT_EQ(hits({0, -499}, d), 1);
  // the same once the boat moves wholly inside: an ordinary listed hull
  w.moveBoat(id, 100, -480, degToRad(90.0));
  EXPECT_EQ(hits({0, -499}, d), 0);
  EXPECT_EQ(hits({0, -480}, {1, 0}), 1);
  // and back over the edge, then removed: nothing left over
  w.moveBoat(id, 100, -498, degToRad(90.0));
  EXPECT_EQ(hits({0, -499}, d), 1);
  EXPECT_TRUE(w.removeBoat(id));
  EXPECT_EQ(hits({0, -499}, d), 0);
}

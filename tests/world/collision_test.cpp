#include "asvsim/world/collision.hpp"

#include <gtest/gtest.h>

#include "asvsim/core/units.hpp"
#include "test_maps.hpp"

using namespace asvsim;
using asvsim::testing::openSeaMap;
using asvsim::testing::straightCoastMap;

// the hull is 2 m x 1.08 m: heading north its bow is 1 m ahead of the centre
TEST(Collision, Land) {
  World w(straightCoastMap(20.0));
  const HullFootprint hull;
  EXPECT_TRUE(hullContacts(w, hull, 18.9, 0, 0).empty());
  const auto c = hullContacts(w, hull, 19.1, 0, 0);
  ASSERT_EQ(c.size(), 1u);
  EXPECT_EQ(c[0].kind, ContactKind::kLand);
  EXPECT_NEAR(c[0].point.x, 20.0, 1e-9);
  // broadside, the half-beam counts: 0.54 m
  EXPECT_TRUE(hullContacts(w, hull, 19.4, 0, kPi / 2).empty());
  EXPECT_EQ(hullContacts(w, hull, 19.5, 0, kPi / 2).size(), 1u);
  // wholly on land
  const auto inland = hullContacts(w, hull, 100, 0, 0);
  ASSERT_EQ(inland.size(), 1u);
  EXPECT_EQ(inland[0].kind, ContactKind::kLand);
}

TEST(Collision, Boat) {
  World w(openSeaMap());
  BoatDef b;
  b.x_m = 0;
  b.y_m = 10;
  b.width_m = 2;  // side at y = 9
  const BoatId id = w.addBoat(b);
  const HullFootprint hull;  // half-beam 0.54
  EXPECT_TRUE(hullContacts(w, hull, 0, 8.4, 0).empty());
  const auto c = hullContacts(w, hull, 0, 8.5, 0);
  ASSERT_EQ(c.size(), 1u);
  EXPECT_EQ(c[0].kind, ContactKind::kBoat);
  EXPECT_EQ(c[0].boat, id);
}

// grounding on a shallow only when its top is shallower than the draft; the
// ellipse's edge is exact: long axis east-west, 10 m long, 4 m wide, centre (0, 20)
TEST(Collision, GroundingOnAShallow) {
  World w(openSeaMap());
  ShallowDef s;
  s.y_m = 20;
  s.axis_rad = kPi / 2;
  s.length_m = 10;
  s.width_m = 4;
  s.depth_m = 0.2;
  const ShallowId id = w.addShallow(s);
  HullFootprint hull;
  hull.draft_m = 0.3;
  // heading east, the bow is at y + 1: touches the west tip (y = 15) at y = 14
  EXPECT_TRUE(hullContacts(w, hull, 0, 13.95, kPi / 2).empty());
  auto c = hullContacts(w, hull, 0, 14.05, kPi / 2);
  ASSERT_EQ(c.size(), 1u);
  EXPECT_EQ(c[0].kind, ContactKind::kShallow);
  EXPECT_EQ(c[0].shallow, id);
  EXPECT_NEAR(c[0].point.y, 15.0, 0.06);
  // from the north side: the top of the ellipse is at x = 2; the stern at x - 1
  EXPECT_TRUE(hullContacts(w, hull, 3.05, 20, 0).empty());
  EXPECT_EQ(hullContacts(w, hull, 2.95, 20, 0).size(), 1u);
  // a deeper shallow lets the vessel pass
  s.depth_m = 0.5;
  w.setShallow(id, s);
  EXPECT_TRUE(hullContacts(w, hull, 0, 20, 0).empty());
}

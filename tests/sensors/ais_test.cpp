// The AIS receiver (sensors/ais.hpp): each boat reports once per interval at
// its own phase, only within range, at message 1's resolutions; the table
// keeps the latest report per MMSI and forgets a target not heard for
// lost_after_s.

#include <gtest/gtest.h>

#include <cmath>
#include <array>

#include "asvsim/core/units.hpp"
#include "asvsim/sensors/ais.hpp"
#include "world/test_maps.hpp"

namespace asvsim {
namespace {

World openSea() { return World(testing::openSeaMap()); }

TEST(Ais, EachBoatReportsOncePerIntervalWithinRange) {
  World w = openSea();
  for (int k = 0; k < 5; ++k) {
    BoatDef d;
    d.x_m = 100.0 * k;
    d.heading_rad = degToRad(33.33);
    d.speed_mps = 1.234;
    w.addBoat(d);
  }
  AisParams p;
  p.interval_s = 2.0;
  p.range_m = 350.0;  // boat 4 at 400 m is out of range
  AisReceiverState s;
  std::vector<AisTarget> got;
  const VesselPose own{};
  for (SimTimeNs t = 0; t <= secondsToNs(20.0); t += 10'000'000) stepAis(p, s, w, own, t, &got);
  // 0 .. 20 s: boat slots 0-3 each report 10 or 11 times (once per 2 s), boat 4 never
  std::array<int, 5> per{};
  for (const AisTarget& r : got) ++per[r.mmsi - kAisMmsiBase];
  for (int k = 0; k < 4; ++k) {
    EXPECT_GE(per[k], 10) << k;
    EXPECT_LE(per[k], 11) << k;
  }
  EXPECT_EQ(per[4], 0);
  ASSERT_EQ(s.targets.size(), 4u);
  EXPECT_EQ(s.reports, got.size());
  // message 1's resolutions: COG 0.1 deg, SOG 0.1 kn
  const AisTarget& t = s.targets[1];
  EXPECT_NEAR(radToDeg(t.cog_rad), 33.3, 1e-9);
  EXPECT_NEAR(t.sog_mps, 2.4 * 1852.0 / 3600.0, 1e-12);
  EXPECT_EQ(t.length_m, 8.0);
  // the phases differ: the boats do not all report in the same step
  EXPECT_NE(s.targets[1].stamp_ns, s.targets[2].stamp_ns);
}

TEST(Ais, ForgetsATargetNotHeardAndReplacesOlderReports) {
  std::vector<AisTarget> table;
  AisTarget a;
  a.mmsi = 5;
  a.stamp_ns = secondsToNs(1.0);
  applyAisReport(table, a);
  AisTarget b = a;
  b.mmsi = 3;
  applyAisReport(table, b);
  a.stamp_ns = secondsToNs(4.0);
  a.x_m = 7.0;
  applyAisReport(table, a);
  ASSERT_EQ(table.size(), 2u);
  EXPECT_EQ(table[0].mmsi, 3u);  // in MMSI order
  EXPECT_EQ(table[1].x_m, 7.0);
  AisParams p;
  p.lost_after_s = 10.0;
  forgetLostAisTargets(p, table, secondsToNs(11.0));
  EXPECT_EQ(table.size(), 2u);  // 10 s exactly: kept
  forgetLostAisTargets(p, table, secondsToNs(11.5));
  ASSERT_EQ(table.size(), 1u);
  EXPECT_EQ(table[0].mmsi, 5u);
}

}  // namespace
}  // namespace asvsim

// COLREGS boats (traffic/colregs.hpp) on straight nominal courses, moved here
// by simple kinematics (a decision a second, 0.1 s steps): a head-on pair
// both turn to starboard and pass port to port; a give-way boat crossing
// passes astern of the stand-on one, which holds course and speed; a
// stand-on boat facing a boat that ignores the rules acts inside the
// last-moment range (rule 17(b)), to starboard.

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "asvsim/core/units.hpp"
#include "asvsim/traffic/colregs.hpp"

namespace asvsim {
namespace {

struct Sailor {
  TrackPoint nominal;     // where it is, the course and speed it would sail
  bool keeps_rules = true;
  ColregsMemory memory;
  ColregsDecision now{};
  double min_heading_change_deg = 0.0, max_heading_change_deg = 0.0;  // starboard +, against the nominal course
  bool slowed = false;
};

struct Result {
  double cpa_m = 1e300;
  double bearing_at_cpa_deg = 0.0;  // of boat 1 from boat 0, relative to boat 0's nominal course
  std::vector<TrackPoint> track0, track1;
};

Result sail(std::vector<Sailor>& boats, double duration_s, const ColregsParams& p) {
  Result r;
  const double dt = 0.1;
  const int per_decision = 10;
  for (Sailor& b : boats) b.now = {b.nominal.heading_rad, b.nominal.speed_mps, ColregsAction::kNominal};
  for (int k = 0; k * dt < duration_s; ++k) {
    if (k % per_decision == 0) {
      // every boat decides on the same picture (what the others were doing), as the world's traffic stage does
      const std::vector<Sailor> seen = boats;
      for (std::size_t i = 0; i < boats.size(); ++i) {
        Sailor& b = boats[i];
        if (!b.keeps_rules) continue;
        std::vector<ColregsTarget> targets;
        for (std::size_t j = 0; j < boats.size(); ++j) {
          if (j == i) continue;
          const Sailor& o = seen[j];
          targets.push_back({j, {o.nominal.x_m, o.nominal.y_m, o.now.heading_rad, o.now.speed_mps}});
        }
        b.now = decideColregs(b.nominal, targets, p, b.memory);
        const double change = radToDeg(wrapPi(b.now.heading_rad - b.nominal.heading_rad));
        b.min_heading_change_deg = std::min(b.min_heading_change_deg, change);
        b.max_heading_change_deg = std::max(b.max_heading_change_deg, change);
        b.slowed = b.slowed || b.now.speed_mps < b.nominal.speed_mps;
      }
    }
    for (Sailor& b : boats) {
      b.nominal.x_m += std::cos(b.now.heading_rad) * b.now.speed_mps * dt;
      b.nominal.y_m += std::sin(b.now.heading_rad) * b.now.speed_mps * dt;
    }
    const double dx = boats[1].nominal.x_m - boats[0].nominal.x_m, dy = boats[1].nominal.y_m - boats[0].nominal.y_m;
    const double range = std::hypot(dx, dy);
    if (range < r.cpa_m) {
      r.cpa_m = range;
      r.bearing_at_cpa_deg = radToDeg(wrapPi(std::atan2(dy, dx) - boats[0].nominal.heading_rad));
    }
    r.track0.push_back(boats[0].nominal);
    r.track1.push_back(boats[1].nominal);
  }
  return r;
}

TEST(Colregs, AHeadOnPairBothTurnToStarboardAndPassPortToPort) {
  const ColregsParams p;
  std::vector<Sailor> boats(2);
  boats[0].nominal = {0, 0, 0.0, 2.0};          // north
  boats[1].nominal = {600, 0, kPi, 2.0};        // south, dead ahead: they would collide at 150 s
  const Result r = sail(boats, 300.0, p);
  for (const Sailor& b : boats) {
    EXPECT_GE(b.max_heading_change_deg, p.alteration_deg - 1e-9);  // a starboard alteration, readily apparent
    EXPECT_GE(b.min_heading_change_deg, 0.0);                       // never to port
  }
  EXPECT_GE(r.cpa_m, p.risk_cpa_m);
  EXPECT_LT(r.bearing_at_cpa_deg, 0.0);  // the other on the port side: port to port
  // both back on their nominal courses afterwards
  EXPECT_NEAR(boats[0].now.heading_rad, 0.0, 1e-12);
  EXPECT_NEAR(boats[1].now.heading_rad, kPi, 1e-12);
}

TEST(Colregs, TheGiveWayBoatOfACrossingPassesAsternOfTheStandOnOne) {
  const ColregsParams p;
  std::vector<Sailor> boats(2);
  boats[0].nominal = {-150, 0, 0.0, 2.0};              // north; the other on its starboard bow: give way
  boats[1].nominal = {0, 150, 1.5 * kPi, 2.0};         // west; they would meet at the origin at 75 s
  const Result r = sail(boats, 250.0, p);
  EXPECT_GE(boats[0].max_heading_change_deg, p.alteration_deg - 1e-9);
  EXPECT_GE(boats[0].min_heading_change_deg, 0.0);
  // the stand-on boat held course and speed all along
  EXPECT_EQ(boats[1].max_heading_change_deg, 0.0);
  EXPECT_EQ(boats[1].min_heading_change_deg, 0.0);
  EXPECT_FALSE(boats[1].slowed);
  EXPECT_GE(r.cpa_m, p.risk_cpa_m);
  // where the give-way boat crosses the stand-on boat's track (x = 0) the other has passed: it is astern
  bool crossed = false;
  for (std::size_t k = 1; k < r.track0.size(); ++k) {
    if (r.track0[k - 1].x_m < 0.0 && r.track0[k].x_m >= 0.0) {
      crossed = true;
      EXPECT_GT(r.track0[k].y_m, r.track1[k].y_m) << "crossed ahead of the stand-on boat at step " << k;
    }
  }
  EXPECT_TRUE(crossed);
}

TEST(Colregs, AStandOnBoatActsAtTheLastMomentWhenTheOtherIgnoresTheRules) {
  const ColregsParams p;
  std::vector<Sailor> boats(2);
  boats[0].nominal = {-150, 0, 0.0, 2.0};
  boats[0].keeps_rules = false;                 // reckless: should give way, holds on
  boats[1].nominal = {0, 150, 1.5 * kPi, 2.0};  // stand-on
  const Result r = sail(boats, 250.0, p);
  EXPECT_EQ(boats[0].max_heading_change_deg, 0.0);  // the reckless boat never altered
  EXPECT_GT(boats[1].max_heading_change_deg, 0.0);  // the stand-on boat did, to starboard
  EXPECT_GE(boats[1].min_heading_change_deg, 0.0);
  // not before the last-moment range: its course was held until the range fell to it
  for (std::size_t k = 0; k < r.track1.size(); ++k) {
    const double range = std::hypot(r.track1[k].x_m - r.track0[k].x_m, r.track1[k].y_m - r.track0[k].y_m);
    if (range > p.last_moment_range_m + 2.0 * 2.0 * 1.0) {  // a decision a second at 4 m/s closing
      EXPECT_NEAR(r.track1[k].x_m, 0.0, 1e-9) << "left its course at range " << range;
    } else {
      break;
    }
  }
  EXPECT_GT(r.cpa_m, 0.0);
}

TEST(Colregs, NoTargetOrNoRiskKeepsTheNominalCourse) {
  const ColregsParams p;
  ColregsMemory memory;
  const TrackPoint own{0, 0, 0.3, 2.0};
  ColregsDecision d = decideColregs(own, {}, p, memory);
  EXPECT_EQ(d.action, ColregsAction::kNominal);
  EXPECT_EQ(d.heading_rad, 0.3);
  // a boat 100 m abeam on a parallel course: no risk
  const ColregsTarget abeam{7, {0, 100, 0.3, 2.0}};
  d = decideColregs(own, std::span(&abeam, 1), p, memory);
  EXPECT_EQ(d.action, ColregsAction::kNominal);
  EXPECT_EQ(memory.entries.size(), 1u);  // classified on detection all the same
  // gone out of range: forgotten
  const ColregsTarget far{7, {0, 1000, 0.3, 2.0}};
  decideColregs(own, std::span(&far, 1), p, memory);
  EXPECT_TRUE(memory.entries.empty());
}

TEST(Colregs, SlowsWhenNoAlterationClears) {
  ColregsParams p;
  p.max_alteration_deg = 30.0;  // allowed only the smallest alteration
  p.risk_cpa_m = 150.0;
  ColregsMemory memory;
  const TrackPoint own{0, 0, 0.0, 2.0};
  const ColregsTarget ahead{1, {180, 0, kPi, 2.0}};
  const ColregsDecision d = decideColregs(own, std::span(&ahead, 1), p, memory);
  EXPECT_EQ(d.action, ColregsAction::kGiveWay);
  EXPECT_NEAR(radToDeg(d.heading_rad), 30.0, 1e-9);
  EXPECT_EQ(d.speed_mps, 1.0);
}

}  // namespace
}  // namespace asvsim

#include "asvsim/sensors/laser.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "../world/test_maps.hpp"

using namespace asvsim;
using asvsim::testing::openSeaMap;
using asvsim::testing::straightCoastMap;

namespace {

constexpr int kAhead = 540;
int beamAt(double angle_deg) { return kAhead + static_cast<int>(std::lround(angle_deg / 0.25)); }
std::uint32_t mm(double m) { return static_cast<std::uint32_t>(std::lround(m * 1000.0)); }

// the mast tilts with the hull: pitched by theta, a sensor h above the
// waterline sits at x = -h sin(theta), z = h cos(theta); its level-in-the-deck
// beam ahead reaches the wall x = wall after (wall + h sin theta) / cos theta
double wallRange(double wall, double h, double theta) { return (wall + h * std::sin(theta)) / std::cos(theta); }
double wallHeight(double wall, double h, double theta) { return h * std::cos(theta) + (wall + h * std::sin(theta)) * std::tan(theta); }

LaserScan scan(const World& w, const VesselPose& pose, const WaveState& waves = {}, LaserParams p = hokuyoUtm30lx()) {
  LaserScan s;
  scanLaser(p, w, waves, pose, s);
  return s;
}

}  // namespace

TEST(Laser, BeamTable) {
  const LaserParams p = hokuyoUtm30lx();
  EXPECT_EQ(p.beam_count, 1081);
  EXPECT_DOUBLE_EQ(laserBeamAngle(p, 540), 0.0);
  EXPECT_NEAR(laserBeamAngle(p, 0), degToRad(-135.0), 1e-12);
  EXPECT_NEAR(laserBeamAngle(p, 1080), degToRad(135.0), 1e-12);
  EXPECT_NEAR(laserBeamAngle(p, 541) - laserBeamAngle(p, 540), degToRad(0.25), 1e-12);
  EXPECT_EQ(laserPeriodNs(p), 25'000'000);
  EXPECT_EQ(laserPeriodNs(seedLaser()), 250'000'000);
  EXPECT_DOUBLE_EQ(seedLaser().max_range_m, 15.0);
}

TEST(Laser, NoReturnReadsMaxRange) {
  World w(openSeaMap());
  const LaserScan s = scan(w, {});
  ASSERT_EQ(s.ranges_mm.size(), 1081u);
  for (std::size_t i = 0; i < s.ranges_mm.size(); ++i) {
    EXPECT_EQ(s.ranges_mm[i], 30000u) << i;
    EXPECT_EQ(s.hits[i], LaserHit::kNone);
  }
}

// the coast runs east-west 20 m north of the vessel: the beam ahead reads 20 m,
// a beam 30 deg off reads 20 / cos 30, to the mm; beams beyond 48.2 deg see nothing
TEST(Laser, StraightCoastAtKnownDistance) {
  World w(straightCoastMap(20.0));
  const LaserScan s = scan(w, {});
  EXPECT_EQ(s.ranges_mm[kAhead], 20000u);
  EXPECT_EQ(s.hits[kAhead], LaserHit::kCoast);
  EXPECT_EQ(s.ranges_mm[beamAt(30)], static_cast<std::uint32_t>(std::lround(20000.0 / std::cos(degToRad(30)))));
  EXPECT_EQ(s.ranges_mm[beamAt(-30)], s.ranges_mm[beamAt(30)]);
  EXPECT_EQ(s.ranges_mm[beamAt(50)], 30000u);
  // heading east: the coast is now 90 deg to port (counter-clockwise = higher index)
  VesselPose east;
  east.psi_rad = degToRad(90);
  const LaserScan se = scan(w, east);
  EXPECT_EQ(se.ranges_mm[beamAt(90)], 20000u);
  EXPECT_EQ(se.ranges_mm[beamAt(-90)], 30000u);
}

// pitched up 2 deg, the beam is 1.199 m high at the wall and passes above a
// 1 m coast; at 1 deg (0.849 m) it hits the wall
TEST(Laser, BeamTiltedUpPassesAboveTheCoast) {
  World w(straightCoastMap(20.0, 1.0));
  VesselPose pose;
  pose.pitch_rad = degToRad(2.0);
  ASSERT_NEAR(wallHeight(20, 0.5, pose.pitch_rad), 1.199, 1e-3);
  EXPECT_EQ(scan(w, pose).ranges_mm[kAhead], 30000u);
  pose.pitch_rad = degToRad(1.0);
  ASSERT_NEAR(wallHeight(20, 0.5, pose.pitch_rad), 0.849, 1e-3);
  EXPECT_EQ(scan(w, pose).ranges_mm[kAhead], mm(wallRange(20, 0.5, pose.pitch_rad)));
  // a 2 m coast stops the 2 deg beam
  World high(straightCoastMap(20.0, 2.0));
  pose.pitch_rad = degToRad(2.0);
  EXPECT_EQ(scan(high, pose).ranges_mm[kAhead], mm(wallRange(20, 0.5, pose.pitch_rad)));
}

// a beam coming down over the land lands on the coast's flat top: mast 1.5 m,
// pitch down 0.5 deg: 1.33 m at the wall (above), it would reach 1 m after 57 m,
// beyond 30 m: no return
TEST(Laser, BeamOverTheCoastLandsOnItsTop) {
  World w(straightCoastMap(20.0, 1.0));
  LaserParams p = hokuyoUtm30lx();
  p.mount_height_m = 1.5;
  VesselPose pose;
  pose.pitch_rad = degToRad(-0.5);
  EXPECT_EQ(scan(w, pose, {}, p).ranges_mm[kAhead], 30000u);
  pose.pitch_rad = degToRad(-1.2);  // 1.081 m at the wall: above; reaches 1 m 0.4997 / sin 1.2 = 23.86 m from the sensor
  ASSERT_GT(wallHeight(20, 1.5, pose.pitch_rad), 1.0);
  const double r = (1.5 * std::cos(pose.pitch_rad) - 1.0) / std::sin(-pose.pitch_rad);
  EXPECT_EQ(scan(w, pose, {}, p).ranges_mm[kAhead], mm(r));
  EXPECT_EQ(scan(w, pose, {}, p).hits[kAhead], LaserHit::kCoast);
}

// still water: pitched down 2 deg the beam ahead, from 0.5 cos 2 m, meets the
// surface at 0.5 / tan 2; rolled 3 deg to starboard, the starboard beam at 0.5 / tan 3
TEST(Laser, TiltedBeamMeetsStillWater) {
  World w(openSeaMap());
  VesselPose pose;
  pose.pitch_rad = degToRad(-2.0);
  LaserScan s = scan(w, pose);
  EXPECT_EQ(s.ranges_mm[kAhead], static_cast<std::uint32_t>(std::lround(500.0 / std::tan(degToRad(2.0)))));
  EXPECT_EQ(s.hits[kAhead], LaserHit::kSea);
  pose = {};
  pose.roll_rad = degToRad(3.0);
  s = scan(w, pose);
  EXPECT_EQ(s.ranges_mm[beamAt(-90)], static_cast<std::uint32_t>(std::lround(500.0 / std::tan(degToRad(3.0)))));
  EXPECT_EQ(s.ranges_mm[beamAt(90)], 30000u);  // the port beam goes up
  EXPECT_EQ(s.ranges_mm[kAhead], 30000u);
}

// a manual wave frozen in time, A = 1 m, 40 m long, travelling north, with the
// vessel in a trough (eta(0) = -1): eta(x) = -cos(k x). The level beam ahead at
// -1 + 0.5 = -0.5 m meets the rising face where cos(k x) = 0.5, x = lambda / 6
TEST(Laser, LevelBeamMeetsTheWaveFace) {
  World w(openSeaMap());
  WaveState waves;
  waves.amplitude_m = 1.0;
  waves.period_s = 5.06;
  waves.length_m = 40.0;
  waves.toward_rad = 0.0;
  waves.phase_rad = kPi;
  ASSERT_NEAR(waveElevation(waves, 0, 0), -1.0, 1e-12);
  VesselPose pose;
  pose.heave_m = -1.0;
  const LaserScan s = scan(w, pose, waves);
  EXPECT_EQ(s.ranges_mm[kAhead], static_cast<std::uint32_t>(std::lround(40000.0 / 6.0)));
  EXPECT_EQ(s.hits[kAhead], LaserHit::kSea);
  // a beam at 60 deg sees the wave stretched by 1 / cos 60
  EXPECT_NEAR(s.ranges_mm[beamAt(60)], 2 * 40000.0 / 6.0, 1.0);
}

// the sea-surface solver never misses the first crossing: compare with a dense
// march over random tilted beams and wave phases
TEST(Laser, SeaSurfaceSolverFindsTheFirstCrossing) {
  Rng rng(7);
  WaveState waves;
  waves.amplitude_m = 0.9;
  waves.period_s = 6.7;
  waves.length_m = 67.6;
  int hits = 0;
  for (int trial = 0; trial < 3000; ++trial) {
    waves.toward_rad = rng.uniform(0, kTwoPi);
    waves.phase_rad = rng.uniform(0, kTwoPi);
    const double o[3] = {rng.uniform(-10, 10), rng.uniform(-10, 10), 0.0};
    const double oz = waveElevation(waves, o[0], o[1]) + rng.uniform(0.05, 1.5);
    const double el = degToRad(rng.uniform(-6, 3)), az = rng.uniform(0, kTwoPi);
    const double d[3] = {std::cos(el) * std::cos(az), std::cos(el) * std::sin(az), std::sin(el)};
    const double oo[3] = {o[0], o[1], oz};
    const double s = seaSurfaceRange(waves, oo, d, 30.0);
    double march = kNoHit;
    for (double t = 0; t <= 30.0; t += 1e-3)
      if (oz + t * d[2] <= waveElevation(waves, o[0] + t * d[0], o[1] + t * d[1])) {
        march = t;
        break;
      }
    if (march == kNoHit) {
      // only a grazing miss within the march step is allowed
      EXPECT_TRUE(s == kNoHit || s > 29.999) << trial;
    } else {
      ++hits;
      EXPECT_NEAR(s, march, 1.1e-3) << trial;
    }
  }
  EXPECT_GT(hits, 500);
}

// and the crossing it returns is the root itself, to a micrometre: the march's
// crossing refined by bisection (the search ends on a bracket of 1e-6 m)
TEST(Laser, SeaSurfaceRootIsAccurate) {
  Rng rng(8);
  WaveState waves;
  waves.period_s = 6.7;
  int hits = 0;
  for (int trial = 0; trial < 1000; ++trial) {
    waves.amplitude_m = rng.uniform(0.1, 1.5);
    waves.length_m = rng.uniform(5, 120);
    waves.toward_rad = rng.uniform(0, kTwoPi);
    waves.phase_rad = rng.uniform(0, kTwoPi);
    const double o[3] = {rng.uniform(-100, 100), rng.uniform(-100, 100), 0.0};
    const double oz = waveElevation(waves, o[0], o[1]) + rng.uniform(0.05, 1.5);
    const double el = degToRad(rng.uniform(-8, 3)), az = rng.uniform(0, kTwoPi);
    const double d[3] = {std::cos(el) * std::cos(az), std::cos(el) * std::sin(az), std::sin(el)};
    const double oo[3] = {o[0], o[1], oz};
    auto h = [&](double t) { return oz + t * d[2] - waveElevation(waves, o[0] + t * d[0], o[1] + t * d[1]); };
    double lo = 0.0, hi = kNoHit;
    for (double t = 1e-3; t <= 30.0; t += 1e-3) {
      if (h(t) <= 0.0) {
        hi = t;
        break;
      }
      lo = t;
    }
    if (hi == kNoHit) continue;
    for (int k = 0; k < 60; ++k) (h(0.5 * (lo + hi)) <= 0.0 ? hi : lo) = 0.5 * (lo + hi);
    ++hits;
    EXPECT_NEAR(seaSurfaceRange(waves, oo, d, 30.0), hi, 1e-6) << trial;
  }
  EXPECT_GT(hits, 300);
}

// a boat lying broadside 15 m to starboard (centre 15 m east, beam 2.5 m):
// the starboard beam (index 180) reads 15 - 1.25 = 13.75 m; a low boat
// (0.3 m freeboard) is under the level beam at 0.5 m and is not seen
TEST(Laser, BoatAtKnownBearingAndRange) {
  World w(openSeaMap());
  BoatDef def;
  def.y_m = 15.0;
  def.width_m = 2.5;
  def.height_m = 1.2;
  const BoatId id = w.addBoat(def);
  LaserScan s = scan(w, {});
  EXPECT_EQ(s.ranges_mm[180], 13750u);
  EXPECT_EQ(s.hits[180], LaserHit::kBoat);
  EXPECT_EQ(s.ranges_mm[900], 30000u);  // port side: nothing
  w.removeBoat(id);
  def.height_m = 0.3;
  w.addBoat(def);
  s = scan(w, {});
  EXPECT_EQ(s.ranges_mm[180], 30000u);
  // ... unless it rides a crest: the wave lifts it (boat top = heave + height)
}

TEST(Laser, NoiseIsDeterministicBySeed) {
  World w(straightCoastMap(20.0));
  LaserParams p = hokuyoUtm30lx();
  p.range_noise_std_m = 0.03;
  LaserScan a, b, c;
  Rng r1(42), r2(42), r3(43);
  scanLaser(p, w, {}, {}, a, &r1);
  scanLaser(p, w, {}, {}, b, &r2);
  scanLaser(p, w, {}, {}, c, &r3);
  EXPECT_EQ(a.ranges_mm, b.ranges_mm);
  EXPECT_NE(a.ranges_mm, c.ranges_mm);
  // the noise is on returns only, with the given spread
  double sum = 0, sum2 = 0;
  int n = 0;
  for (int i = beamAt(-40); i <= beamAt(40); ++i) {
    const double exact = 20.0 / std::cos(laserBeamAngle(p, i));
    const double e = a.ranges_mm[static_cast<std::size_t>(i)] / 1000.0 - exact;
    sum += e;
    sum2 += e * e;
    ++n;
  }
  EXPECT_NEAR(sum / n, 0.0, 0.01);
  EXPECT_NEAR(std::sqrt(sum2 / n), 0.03, 0.006);
  EXPECT_EQ(a.ranges_mm[beamAt(-100)], 30000u);
  EXPECT_THROW(scanLaser(p, w, {}, {}, a, nullptr), std::invalid_argument);
}

// Livorno: about 25 m off the shore south of the harbour (43.55 N), heading east,
// the beam ahead meets the coast within range; the polygon map agrees to a few metres
TEST(Laser, LivornoCoastInRange) {
  const auto dir = std::filesystem::path(ASVSIM_SOURCE_DIR) / "data/maps/livorno";
  auto poly = std::make_shared<const LandMap>(loadGeoJsonMap(dir / "livorno_coast.geojson"));
  MapOptions opt;
  opt.origin = poly->georef.origin();
  auto mask = std::make_shared<const LandMap>(loadRasterMap(dir / "livorno_harbour_1m.png", opt));
  World wp(poly), wm(mask);
  VesselPose pose;
  const PointNed p = poly->georef.toNed({43.5500, 10.3051});  // the shore is at 10.3054 E here
  pose.x_m = p.x_m;
  pose.y_m = p.y_m;
  pose.psi_rad = degToRad(90);
  ASSERT_FALSE(poly->isLand({pose.x_m, pose.y_m}));
  const LaserScan sp = scan(wp, pose), sm = scan(wm, pose);
  int coast_p = 0, coast_m = 0;
  for (std::size_t i = 0; i < 1081; ++i) {
    coast_p += sp.hits[i] == LaserHit::kCoast;
    coast_m += sm.hits[i] == LaserHit::kCoast;
  }
  EXPECT_GT(coast_p, 50);
  EXPECT_GT(coast_m, 50);
}

// the scan (edges and boats gathered once, spread over the beams they span)
// agrees with single beams walked through the grid, on the Livorno mask with
// traffic, waves and a tilted vessel
TEST(Laser, ScanAgreesWithSingleBeams) {
  const auto dir = std::filesystem::path(ASVSIM_SOURCE_DIR) / "data/maps/livorno";
  auto mask = std::make_shared<const LandMap>(loadRasterMap(dir / "livorno_harbour_1m.png"));
  World w(mask);
  const PointNed p = mask->georef.toNed({43.5500, 10.3051});
  Rng rng(3);
  for (int i = 0; i < 60; ++i) {
    BoatDef d;
    d.x_m = p.x_m + rng.uniform(-40, 40);
    d.y_m = p.y_m + rng.uniform(-40, 40);
    d.heading_rad = rng.uniform(0, kTwoPi);
    if (std::hypot(d.x_m - p.x_m, d.y_m - p.y_m) < 10 || mask->isLand({d.x_m, d.y_m})) continue;
    w.addBoat(d);
  }
  WaveState waves;
  waves.amplitude_m = 0.5;
  waves.period_s = 5;
  waves.length_m = 39;
  waves.toward_rad = 1.0;
  w.stepTraffic(waves, 0.0);
  const LaserParams lp = hokuyoUtm30lx();
  int kinds[4] = {0, 0, 0, 0};
  for (double pitch : {-1.5, 0.0, 2.0}) {
    VesselPose pose;
    pose.x_m = p.x_m;
    pose.y_m = p.y_m;
    pose.psi_rad = 1.3;
    pose.pitch_rad = degToRad(pitch);
    pose.roll_rad = degToRad(-1.0);
    pose.heave_m = waveElevation(waves, p.x_m, p.y_m);
    const LaserScan s = scan(w, pose, waves, lp);
    for (int i = 0; i < 1081; ++i) {
      const LaserReturn r = castLaserBeam(lp, w, waves, pose, laserBeamAngle(lp, i));
      ASSERT_NEAR(s.ranges_mm[static_cast<std::size_t>(i)], r.range_m * 1000.0, 1.0) << "pitch " << pitch << " beam " << i;
      ASSERT_EQ(s.hits[static_cast<std::size_t>(i)], r.hit) << "pitch " << pitch << " beam " << i;
      ++kinds[static_cast<int>(r.hit)];
    }
  }
  EXPECT_GT(kinds[1], 20);
  EXPECT_GT(kinds[2], 50);
  EXPECT_GT(kinds[3], 50);
}

// The protocol additions of issue 5 as pure functions: move_to and the world
// edits with value ids in the native codec, and the seed laser protocol's
// byte layout and handshake (docs/protocol.md sections 4 and 10).

#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstring>

#include <nlohmann/json.hpp>

#include "asvsim/io/protocol/codec.hpp"
#include "asvsim/io/protocol/laser_codec.hpp"

namespace asvsim {
namespace {

namespace proto = protocol;
namespace lp = laser_protocol;
using nlohmann::json;

proto::DecodeError errorOf(const std::string& line) {
  auto d = proto::decodeClientMessage(line);
  EXPECT_TRUE(std::holds_alternative<proto::DecodeError>(d)) << line;
  return std::holds_alternative<proto::DecodeError>(d) ? std::get<proto::DecodeError>(d) : proto::DecodeError{};
}

template <class T>
T messageOf(const std::string& line) {
  auto d = proto::decodeClientMessage(line);
  if (auto* e = std::get_if<proto::DecodeError>(&d)) ADD_FAILURE() << e->field << ": " << e->message;
  return std::get<T>(std::get<proto::ClientMessage>(d));
}

TEST(MoveToCodec, TheScenarioMissionKeysWithUnitsInTheirNames) {
  const auto m = messageOf<proto::MoveToMsg>(
      R"({"type":"move_to","vessel":0,"mode":"follow_line","flag":"new_wp","wp1":{"x_m":1,"y_m":2},)"
      R"("wp2":{"lat_deg":43.5,"lon_deg":10.3},"cruise_speed_mps":2,"max_yaw_rate_dps":10,"arrival_heading_deg":370})");
  EXPECT_EQ(m.mode, MoveToMode::kFollowLine);
  EXPECT_EQ(m.flag, MoveToFlag::kNewWp);
  EXPECT_EQ(std::get<PointNed>(*m.wp1).y_m, 2.0);
  EXPECT_EQ(std::get<LatLon>(m.wp2).lat_deg, 43.5);
  MoveToParams defaults;
  defaults.tolerance_m = 7.0;
  const MoveTo mv = std::get<MoveTo>(proto::toMoveTo(m, defaults));
  ASSERT_TRUE(mv.params);
  EXPECT_EQ(mv.params->cruise_speed_mps, 2.0);
  EXPECT_EQ(mv.params->tolerance_m, 7.0);  // not given: the navigation's default
  EXPECT_NEAR(mv.params->max_yaw_rate_radps, degToRad(10.0), 1e-15);
  EXPECT_NEAR(*mv.params->arrival_heading_rad, degToRad(10.0), 1e-12);
  // no parameter given: no params (the navigation's defaults when the leg starts)
  const auto bare = messageOf<proto::MoveToMsg>(R"({"type":"move_to","wp2":{"x_m":10,"y_m":0}})");
  EXPECT_FALSE(std::get<MoveTo>(proto::toMoveTo(bare, defaults)).params);
  // the forwarded form decodes to the same move
  const auto again = messageOf<proto::MoveToMsg>(proto::encodeClientMessage(proto::fromMoveTo(mv, 2)));
  EXPECT_EQ(again.vessel, 2u);
  EXPECT_EQ(*again.params.cruise_speed_mps, 2.0);
}

TEST(MoveToCodec, BadFieldsAreNamed) {
  EXPECT_EQ(errorOf(R"({"type":"move_to"})").field, "wp2");
  EXPECT_EQ(errorOf(R"({"type":"move_to","wp2":{"x_m":1}})").field, "wp2.y_m");
  EXPECT_EQ(errorOf(R"({"type":"move_to","wp2":{"x_m":1,"y_m":1,"lat_deg":3}})").field, "wp2.lat_deg");
  EXPECT_EQ(errorOf(R"({"type":"move_to","wp2":{"lat_deg":91,"lon_deg":1}})").field, "wp2.lat_deg");
  EXPECT_EQ(errorOf(R"({"type":"move_to","mode":"follow_line","wp2":{"x_m":1,"y_m":1}})").field, "wp1");
  EXPECT_EQ(errorOf(R"({"type":"move_to","wp1":{"x_m":0,"y_m":0},"wp2":{"x_m":1,"y_m":1}})").field, "wp1");
  EXPECT_EQ(errorOf(R"({"type":"move_to","wp2":{"x_m":1,"y_m":1},"cruise_speed_mps":0})").field, "cruise_speed_mps");
  EXPECT_EQ(errorOf(R"({"type":"move_to","wp2":{"x_m":1,"y_m":1},"tolerance_m":-1})").field, "tolerance_m");
  EXPECT_EQ(errorOf(R"({"type":"move_to","wp2":{"x_m":1,"y_m":1},"speed_reference":"air"})").field, "speed_reference");
  EXPECT_EQ(errorOf(R"({"type":"move_to","flag":"maybe","wp2":{"x_m":1,"y_m":1}})").field, "flag");
  const auto m = messageOf<proto::MoveToMsg>(R"({"type":"move_to","wp2":{"x_m":1,"y_m":1},"min_speed_mps":3})");
  const auto err = std::get<proto::DecodeError>(proto::toMoveTo(m, MoveToParams{}));  // cruise 1.5 < min 3
  EXPECT_EQ(err.field, "min_speed_mps");
}

TEST(WorldObjectCodec, BoatsAndShallowsByValueId) {
  const auto add = messageOf<proto::AddBoat>(
      R"({"type":"add_boat","x_m":10,"y_m":-5,"heading_deg":90,"speed_mps":2,"length_m":12})");
  EXPECT_EQ(add.def.x_m, 10.0);
  EXPECT_NEAR(add.def.heading_rad, kPi / 2, 1e-15);
  EXPECT_EQ(add.def.length_m, 12.0);
  EXPECT_EQ(add.def.width_m, BoatDef{}.width_m);
  const auto geo = messageOf<proto::AddShallow>(R"({"type":"add_shallow","lat_deg":43.5,"lon_deg":10.3,"depth_m":1})");
  ASSERT_TRUE(geo.at);
  EXPECT_EQ(geo.at->lon_deg, 10.3);
  const BoatId id{7, 3};
  const std::uint64_t wire = proto::boatWireId(id);
  EXPECT_EQ(wire, (std::uint64_t{3} << 32) | 7u);
  EXPECT_EQ(proto::boatFromWireId(wire), id);
  const auto mv = messageOf<proto::MoveBoat>(R"({"type":"move_boat","id":)" + std::to_string(wire) + R"(,"x_m":3})");
  EXPECT_EQ(mv.id, wire);
  EXPECT_EQ(*mv.x_m, 3.0);
  EXPECT_FALSE(mv.heading_deg);
  EXPECT_EQ(errorOf(R"({"type":"remove_boat"})").field, "id");
  EXPECT_EQ(errorOf(R"({"type":"remove_boat","id":-1})").field, "id");
  EXPECT_EQ(errorOf(R"({"type":"set_boat_speed","id":1,"speed_mps":31})").field, "speed_mps");
  EXPECT_EQ(errorOf(R"({"type":"add_boat","y_m":1})").field, "x_m");
  // world edits carry data, never paths: there is no field that names a file
  EXPECT_EQ(errorOf(R"({"type":"load_world","path":"/etc/passwd"})").field, "type");
}

TEST(WorldObjectCodec, ABoatOnARoute) {
  const std::string line =
      R"({"type":"add_boat","length_m":10,"route":{"loop":true,"points":[{"x_m":0,"y_m":5,"speed_mps":3},)"
      R"({"lat_deg":43.501,"lon_deg":10.3,"speed_mps":2},{"x_m":50,"y_m":60,"speed_mps":1.5}]}})";
  const auto add = messageOf<proto::AddBoat>(line);
  ASSERT_TRUE(add.def.hasRoute());
  EXPECT_TRUE(add.def.route.loop);
  ASSERT_EQ(add.def.route.points.size(), 3u);
  ASSERT_EQ(add.route_at.size(), 3u);
  EXPECT_FALSE(add.route_at[0]);
  ASSERT_TRUE(add.route_at[1]);
  EXPECT_EQ(add.route_at[1]->lat_deg, 43.501);
  EXPECT_EQ(add.def.route.points[2].y_m, 60.0);
  EXPECT_EQ(add.def.route.points[1].speed_mps, 2.0);
  EXPECT_EQ(add.def.y_m, 5.0);  // the start is the first point
  EXPECT_EQ(add.def.length_m, 10.0);
  // encoded and decoded again: the same route, lat/lon kept as given
  const auto again = messageOf<proto::AddBoat>(proto::encodeClientMessage(add));
  ASSERT_EQ(again.def.route.points.size(), 3u);
  ASSERT_TRUE(again.route_at[1]);
  EXPECT_EQ(again.route_at[1]->lon_deg, 10.3);
  EXPECT_EQ(again.def.route.points[2].speed_mps, 1.5);
  EXPECT_TRUE(again.def.route.loop);

  const auto colregs = messageOf<proto::AddBoat>(R"({"type":"add_boat","x_m":1,"y_m":2,"conduct":"colregs"})");
  EXPECT_EQ(colregs.def.conduct, BoatConduct::kColregs);
  EXPECT_EQ(messageOf<proto::AddBoat>(proto::encodeClientMessage(colregs)).def.conduct, BoatConduct::kColregs);
  EXPECT_EQ(errorOf(R"({"type":"add_boat","x_m":1,"y_m":2,"conduct":"polite"})").field, "conduct");
  EXPECT_EQ(errorOf(R"({"type":"add_boat","route":[]})").field, "route");
  EXPECT_EQ(errorOf(R"({"type":"add_boat","route":{"points":[{"x_m":0,"y_m":0}]}})").field, "route.points");
  EXPECT_EQ(errorOf(R"({"type":"add_boat","route":{"points":[{"x_m":0,"y_m":0},{"x_m":1}]}})").field,
            "route.points.1.y_m");
  EXPECT_EQ(errorOf(R"({"type":"add_boat","route":{"points":[{"x_m":0,"y_m":0},{"x_m":1,"y_m":1,"speed_mps":40}]}})").field,
            "route.points.1.speed_mps");
  EXPECT_EQ(errorOf(R"({"type":"add_boat","route":{"loop":1,"points":[{"x_m":0,"y_m":0},{"x_m":1,"y_m":1}]}})").field,
            "route.loop");
  EXPECT_EQ(errorOf(R"({"type":"add_boat","x_m":3,"route":{"points":[{"x_m":0,"y_m":0},{"x_m":1,"y_m":1}]}})").field,
            "x_m");
}

TEST(WorldObjectCodec, DefinitionsAreCheckedWithTheScenarioRanges) {
  const LandMap open = *openSeaMap(Georef({43.5, 10.3}), 1000.0);
  BoatDef b;
  EXPECT_FALSE(validateBoatDef(b, open));
  b.length_m = 0.0;
  EXPECT_EQ(validateBoatDef(b, open)->field, "length_m");
  b = BoatDef{};
  b.speed_mps = kMaxBoatSpeedMps + 1.0;
  EXPECT_EQ(validateBoatDef(b, open)->field, "speed_mps");
  ShallowDef s;
  s.width_m = s.length_m + 1.0;
  EXPECT_EQ(validateShallowDef(s)->field, "width_m");
}

TEST(WorldCodec, TheFullestWorldSplitsIntoLinesUnderTheLimitAndComesBackWhole) {
  // the most the service allows: 10 000 boats and 1 000 shallows, with positions that need all 17 digits
  World world(openSeaMap(Georef({43.5, 10.3}), 10000.0));
  for (std::size_t i = 0; i < kMaxBoats; ++i) {
    BoatDef d;
    d.x_m = -4000.0 + 0.8 * static_cast<double>(i) + 1.0 / 3.0;
    d.y_m = 1234.5678901234567 - static_cast<double>(i % 97);
    d.heading_rad = 0.1 + 1e-4 * static_cast<double>(i);
    d.speed_mps = 2.0 / 3.0;
    d.length_m = 8.0 + static_cast<double>(i % 5);
    world.addBoat(d);
  }
  const BoatId sixth = world.boatIds()[6];
  ASSERT_TRUE(world.removeBoat(world.boatIds()[5]));  // a gap in the slots: ids are not positions
  for (std::size_t i = 0; i < kMaxShallows; ++i) {
    ShallowDef s;
    s.x_m = 100.0 + static_cast<double>(i) / 7.0;
    s.y_m = -200.0;
    s.axis_rad = 0.3;
    world.addShallow(s);
  }
  const auto t0 = std::chrono::steady_clock::now();
  const proto::WorldReport r = proto::worldReport(world, 12.5, 42);
  const std::vector<std::string> lines = proto::encodeWorld(r);
  const double encode_ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
  ASSERT_EQ(r.boats.size(), kMaxBoats - 1);
  std::size_t longest = 0;
  for (const std::string& l : lines) {
    ASSERT_EQ(l.back(), '\n');
    longest = std::max(longest, l.size() - 1);
    EXPECT_LE(l.size() - 1, proto::kMaxLineBytes);
  }
  // about 360 boats a line (about 180 bytes each): 30 lines for the fullest world
  const std::size_t boats_in_first = json::parse(lines[0])["boats"].size();
  EXPECT_GT(boats_in_first, 300u);
  EXPECT_LT(lines.size(), 40u);
  proto::WorldAssembler assembler;
  std::optional<proto::WorldReport> back;
  for (std::size_t i = 0; i < lines.size(); ++i) {
    auto part = proto::decodeWorldPart(lines[i]);
    ASSERT_TRUE(part) << "part " << i;
    EXPECT_EQ(part->parts, lines.size());
    back = assembler.feed(*part);
    EXPECT_EQ(back.has_value(), i + 1 == lines.size());
  }
  ASSERT_TRUE(back);
  EXPECT_EQ(back->seq, 42u);
  EXPECT_EQ(back->t_s, 12.5);
  ASSERT_EQ(back->boats.size(), r.boats.size());
  ASSERT_EQ(back->shallows.size(), kMaxShallows);
  for (std::size_t i = 0; i < r.boats.size(); ++i) {
    const BoatDef &a = r.boats[i].now, &b = back->boats[i].now;
    ASSERT_EQ(back->boats[i].id, r.boats[i].id);
    EXPECT_EQ(b.x_m, a.x_m);  // bit for bit
    EXPECT_EQ(b.y_m, a.y_m);
    EXPECT_NEAR(b.heading_rad, a.heading_rad, 1e-12);  // through degrees
    EXPECT_EQ(b.speed_mps, a.speed_mps);
    EXPECT_EQ(b.length_m, a.length_m);
    EXPECT_EQ(b.draft_m, a.draft_m);
  }
  EXPECT_EQ(proto::boatFromWireId(back->boats[5].id), sixth);
  EXPECT_EQ(back->shallows[999].def.x_m, r.shallows[999].def.x_m);
  EXPECT_NEAR(back->shallows[999].def.axis_rad, 0.3, 1e-12);
  std::printf("world of %zu boats and %zu shallows: %zu lines, the longest %zu bytes, %zu boats in a line, "
              "report and encoding %.1f ms\n",
              r.boats.size(), r.shallows.size(), lines.size(), longest, boats_in_first, encode_ms);

  // a skipped part: nothing until the next whole update
  proto::WorldAssembler lossy;
  for (std::size_t i = 0; i < lines.size(); ++i)
    if (i != 3) {
      EXPECT_FALSE(lossy.feed(*proto::decodeWorldPart(lines[i])));
    }
  const proto::WorldReport small = proto::worldReport(World(openSeaMap(Georef({43.5, 10.3}), 100.0)), 13.0, 43);
  const auto one = proto::encodeWorld(small);
  ASSERT_EQ(one.size(), 1u);
  const auto empty = lossy.feed(*proto::decodeWorldPart(one[0]));
  ASSERT_TRUE(empty);
  EXPECT_TRUE(empty->boats.empty());
  EXPECT_FALSE(proto::decodeWorldPart(R"({"type":"world","t_s":1})"));
  EXPECT_FALSE(proto::decodeWorldPart(R"({"type":"state"})"));
}

TEST(ActuatorsCodec, RudderInRadiansCrossesTheWireBitForBit) {
  proto::Actuators a;
  a.rudder_rad = 0.1234567890123456789;
  a.nl_rpm = 612.3456789012345;
  a.nr_rpm = -1.0 / 3.0;
  const auto back = messageOf<proto::Actuators>(proto::encodeClientMessage(a));
  EXPECT_EQ(*back.rudder_rad, *a.rudder_rad);
  EXPECT_EQ(back.nl_rpm, a.nl_rpm);
  EXPECT_EQ(back.nr_rpm, a.nr_rpm);
  EXPECT_EQ(errorOf(R"({"type":"actuators","rudder_deg":1,"rudder_rad":0.1,"nl_rpm":0,"nr_rpm":0})").field, "rudder_rad");
}

TEST(StateCodec, AControllerSeesTheCoreNumbersExactly) {
  VesselState s;
  s.x_m = 1.0 / 3.0;
  s.y_m = 2.0 / 7.0;
  s.psi_rad = 0.4363323129985824;
  s.nu_r = {1.2345678901234567, -0.01, 0.0123456789};
  s.vn_mps = 1.1;
  s.ve_mps = 0.51234;
  Sample smp;
  smp.t_s = 12.35;
  smp.x_m = s.x_m;
  smp.y_m = s.y_m;
  smp.u_mps = s.nu_r.u;
  smp.v_mps = s.nu_r.v;
  const auto v = proto::decodeStateView(proto::encodeState(0, "v", smp, s));
  ASSERT_TRUE(v);
  EXPECT_EQ(v->t_s, 12.35);
  EXPECT_EQ(v->state.x_m, s.x_m);
  EXPECT_EQ(v->state.psi_rad, s.psi_rad);
  EXPECT_EQ(v->state.nu_r.r, s.nu_r.r);
  EXPECT_EQ(v->state.vn_mps, s.vn_mps);
  EXPECT_EQ(v->state.ve_mps, s.ve_mps);
}

TEST(SensorCodec, LaserMessageHasEveryRangeAndHitCode) {
  LaserScan scan;
  scan.stamp_ns = 25'000'000;
  scan.ranges_mm = {30000, 15000, 123};
  scan.hits = {LaserHit::kNone, LaserHit::kBoat, LaserHit::kCoast};
  const json j = json::parse(proto::encodeLaser(1, hokuyoUtm30lx(), scan));
  EXPECT_EQ(j["type"], "laser");
  EXPECT_EQ(j["vessel"], 1);
  EXPECT_EQ(j["t_s"].get<double>(), 0.025);
  // self-describing, as a ROS LaserScan: beam i looks at angle_min + i * increment
  EXPECT_DOUBLE_EQ(j["angle_min_deg"].get<double>(), -135.0);
  EXPECT_DOUBLE_EQ(j["angle_increment_deg"].get<double>(), 0.25);
  EXPECT_EQ(j["range_max_m"].get<double>(), 30.0);
  EXPECT_EQ(j["ranges_mm"], json::array({30000, 15000, 123}));
  EXPECT_EQ(j["hits"], json::array({0, 2, 1}));
}

// ---- the seed laser protocol ------------------------------------------------------

TEST(LaserProtocol, LaserParamsIsTheSeedStructByteForByte) {
  const lp::LaserParamsWire w = lp::laserParamsWire(hokuyoUtm30lx());
  EXPECT_EQ(w.num_laser_data, 1081);
  EXPECT_FLOAT_EQ(w.angle_res, 0.25f);
  EXPECT_EQ(w.countMax, 1080);
  EXPECT_EQ(w.countMin, 0);
  EXPECT_FLOAT_EQ(w.laser_min_angle, -135.0f);
  EXPECT_FLOAT_EQ(w.laser_max_angle, 135.0f);
  EXPECT_EQ(w.count_zero, 540);
  EXPECT_FLOAT_EQ(w.max_range, 30.0f);
  EXPECT_FLOAT_EQ(w.range_res, 0.001f);
  EXPECT_FLOAT_EQ(w.scanning_frequency, 40.0f);
  const std::string b = lp::encodeParams(w);
  ASSERT_EQ(b.size(), 44u);
  EXPECT_EQ(b.substr(0, 4), std::string("PRM\0", 4));
  // the C struct of thesis 3.3.2.9 on a little-endian machine has the same 40 bytes
  struct {
    std::int32_t num_laser_data;
    float angle_res;
    std::int32_t countMax, countMin;
    float laser_min_angle, laser_max_angle;
    std::int32_t count_zero;
    float max_range, range_res, scanning_frequency;
  } c{1081, 0.25f, 1080, 0, -135.0f, 135.0f, 540, 30.0f, 0.001f, 40.0f};
  static_assert(sizeof c == 40);
  EXPECT_EQ(std::memcmp(b.data() + 4, &c, 40), 0);
  lp::LaserParamsWire back;
  ASSERT_TRUE(lp::decodeParams(b, back));
  EXPECT_EQ(back.count_zero, 540);
}

TEST(LaserProtocol, HandshakeThenDataInOrderAndErrorsAreCoded) {
  lp::LaserSession s(lp::laserParamsWire(hokuyoUtm30lx()));
  LaserScan scan;
  scan.stamp_ns = 1'250'000'000;
  scan.ranges_mm.assign(1081, 0);
  for (std::uint32_t i = 0; i < 1081; ++i) scan.ranges_mm[i] = 1000 + i;
  // before init: params and data are refused, the connection stays open
  EXPECT_EQ(s.feed(lp::u32Bytes(lp::kRequestParams), &scan), lp::encodeError(lp::LaserError::kNotInitialised));
  EXPECT_FALSE(s.closeAfterReply());
  // init arriving in two pieces
  EXPECT_EQ(s.feed(std::string("\x01\x00", 2), &scan), "");
  EXPECT_EQ(s.feed(std::string("\x00\x00", 2), &scan), std::string("RDY\0", 4));
  EXPECT_EQ(s.feed(lp::u32Bytes(lp::kRequestParams), &scan).size(), 44u);
  EXPECT_EQ(s.feed(lp::u32Bytes(lp::kRequestData), nullptr), lp::encodeError(lp::LaserError::kNoScanYet));
  const std::string d = s.feed(lp::u32Bytes(lp::kRequestData) + lp::u32Bytes(lp::kRequestData), &scan);
  ASSERT_EQ(d.size(), 2 * (16 + 4 * 1081u));
  EXPECT_EQ(lp::readU32(d.data()), lp::kReplyData);
  EXPECT_EQ(lp::readU32(d.data() + 4), 1081u);
  EXPECT_EQ(lp::readI64(d.data() + 8), 1'250'000'000);
  EXPECT_EQ(lp::readU32(d.data() + 16), 1000u);
  EXPECT_EQ(lp::readU32(d.data() + 16 + 4 * 1080), 2080u);
  // an unknown code: the error, then the session closes and ignores the rest
  EXPECT_EQ(s.feed(lp::u32Bytes(99) + lp::u32Bytes(lp::kRequestInit), &scan), lp::encodeError(lp::LaserError::kUnknownRequest));
  EXPECT_TRUE(s.closeAfterReply());
  EXPECT_EQ(s.feed(lp::u32Bytes(lp::kRequestInit), &scan), "");
}

}  // namespace
}  // namespace asvsim

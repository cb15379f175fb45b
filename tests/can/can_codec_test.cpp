// CAN layout codec: byte order and scaling of each signal, saturation, the
// YAML override and its errors, and the shipped DBC file against the default.

#include <gtest/gtest.h>

#include "asvsim/io/can/can_codec.hpp"
#include "can/dbc.hpp"

namespace asvsim::can {
namespace {

TEST(CanCodec, CommandBytesLittleEndian) {
  const CanLayout l = defaultCanLayout();
  // rudder -12.5 deg = -1250 = 0xFB1E, nL 600 = 0x0258, nR -300 = 0xFED4
  const Payload p{0x1E, 0xFB, 0x58, 0x02, 0xD4, 0xFE, 0x00, 0x00};
  Reject why{};
  const auto c = decodeCommand(l, 0x100, false, p, &why);
  ASSERT_TRUE(c);
  EXPECT_DOUBLE_EQ(c->rudder_deg, -12.5);
  EXPECT_DOUBLE_EQ(c->nl_rpm, 600.0);
  EXPECT_DOUBLE_EQ(c->nr_rpm, -300.0);
  EXPECT_EQ(encodeFrame(l.command, {{"rudder_deg", -12.5}, {"nl_rpm", 600}, {"nr_rpm", -300}}), p);
  EXPECT_FALSE(decodeCommand(l, 0x101, false, p, &why));
  EXPECT_EQ(why, Reject::kWrongId);
  EXPECT_FALSE(decodeCommand(l, 0x100, true, p, &why));
  EXPECT_EQ(why, Reject::kWrongId);
  EXPECT_FALSE(decodeCommand(l, 0x100, false, Payload(p.begin(), p.begin() + 6), &why));
  EXPECT_EQ(why, Reject::kWrongLength);
}

TEST(CanCodec, BigEndianAndSaturation) {
  Signal s{"x", 1, 2, true, 0.5, 10.0, true, ""};
  Payload p(4, 0);
  encodeSignal(s, 10.0 + 0.5 * 0x1234, p);
  EXPECT_EQ(p, (Payload{0x00, 0x12, 0x34, 0x00}));
  EXPECT_DOUBLE_EQ(decodeSignal(s, p), 10.0 + 0.5 * 0x1234);
  encodeSignal(s, 1e9, p);  // saturates at +32767
  EXPECT_EQ(p, (Payload{0x00, 0x7F, 0xFF, 0x00}));
  encodeSignal(s, -1e9, p);
  EXPECT_EQ(p, (Payload{0x00, 0x80, 0x00, 0x00}));
  Signal u{"u", 0, 1, false, 1.0, 0.0, false, ""};
  Payload q(1, 0);
  encodeSignal(u, -5.0, q);
  EXPECT_EQ(q[0], 0);
  encodeSignal(u, 300.0, q);
  EXPECT_EQ(q[0], 255);
}

TEST(CanCodec, StateRoundTripsWithinTheScale) {
  const CanLayout l = defaultCanLayout();
  VesselCanState s{43.5512345, 10.2812345, 359.99, -1.234, 5.67, 0.987, -2.5, 3.25, 123.456};
  const auto frames = encodeState(l, s);
  ASSERT_EQ(frames.size(), 3u);
  EXPECT_NEAR(decodeSignal(*l.position.find("lat_deg"), frames[0].payload), s.lat_deg, 1e-7);
  EXPECT_NEAR(decodeSignal(*l.position.find("lon_deg"), frames[0].payload), s.lon_deg, 1e-7);
  EXPECT_NEAR(decodeSignal(*l.motion.find("heading_deg"), frames[1].payload), s.heading_deg, 0.005);
  EXPECT_NEAR(decodeSignal(*l.motion.find("surge_mps"), frames[1].payload), s.surge_mps, 0.0005);
  EXPECT_NEAR(decodeSignal(*l.motion.find("yaw_rate_dps"), frames[1].payload), s.yaw_rate_dps, 0.005);
  EXPECT_NEAR(decodeSignal(*l.motion.find("flow_mps"), frames[1].payload), s.flow_mps, 0.0005);
  EXPECT_NEAR(decodeSignal(*l.attitude.find("pitch_deg"), frames[2].payload), s.pitch_deg, 0.005);
  EXPECT_NEAR(decodeSignal(*l.attitude.find("roll_deg"), frames[2].payload), s.roll_deg, 0.005);
  EXPECT_EQ(decodeSignal(*l.attitude.find("t_ms"), frames[2].payload), 123456.0);
}

TEST(CanConfig, YamlOverridesAndErrors) {
  const CanLayout l = parseCanLayout(R"(
can:
  command_timeout_s: 1.5
  frames:
    command:
      id: 0x18FF0010
      extended: true
      signals:
        rudder_deg: {scale: 0.1, endian: big}
)", "test.yaml");
  EXPECT_DOUBLE_EQ(l.command_timeout_s, 1.5);
  EXPECT_EQ(l.command.id, 0x18FF0010u);
  EXPECT_TRUE(l.command.extended);
  EXPECT_DOUBLE_EQ(l.command.find("rudder_deg")->scale, 0.1);
  EXPECT_TRUE(l.command.find("rudder_deg")->big_endian);
  EXPECT_EQ(l.position.id, 0x200u);  // the rest stays default

  const auto error = [](const char* yaml) {
    try {
      parseCanLayout(yaml, "bad.yaml");
    } catch (const CanConfigError& e) {
      return std::string(e.what());
    }
    return std::string();
  };
  EXPECT_NE(error("can:\n  frames:\n    command:\n      idd: 5\n").find("bad.yaml:4:7: can.frames.command.idd: unknown key"),
            std::string::npos)
      << error("can:\n  frames:\n    command:\n      idd: 5\n");
  EXPECT_NE(error("can:\n  frames:\n    motion:\n      signals:\n        speed: {scale: 1}\n").find("unknown signal"),
            std::string::npos);
  EXPECT_NE(error("can:\n  frames:\n    command: {id: 0x900}\n").find("exceeds 11 bits"), std::string::npos);
  EXPECT_NE(error("can:\n  frames:\n    command: {id: 0x200}\n").find("used by another frame"), std::string::npos);
  EXPECT_NE(error("can:\n  frames:\n    command: {dlc: 4}\n").find("do not fit dlc 4"), std::string::npos);
  EXPECT_NE(error("can:\n  command_timeout_s: soon\n").find("expected seconds"), std::string::npos);
}

// docs/asvsim.dbc is the default layout, signal by signal
TEST(CanDbc, ShippedDbcMatchesTheDefaultLayout) {
  const auto dbc = testing::readDbc(std::string(ASVSIM_SOURCE_DIR) + "/docs/asvsim.dbc");
  const CanLayout l = defaultCanLayout();
  ASSERT_EQ(dbc.size(), 4u);
  for (const FrameLayout* f : {&l.command, &l.position, &l.motion, &l.attitude}) {
    const FrameLayout* d = testing::findFrame(dbc, f->id);
    ASSERT_NE(d, nullptr) << f->name;
    EXPECT_EQ(d->name, f->name);
    EXPECT_EQ(d->dlc, f->dlc);
    ASSERT_EQ(d->signal_defs.size(), f->signal_defs.size()) << f->name;
    for (std::size_t i = 0; i < f->signal_defs.size(); ++i) {
      const Signal& a = f->signal_defs[i];
      const Signal& b = d->signal_defs[i];
      EXPECT_EQ(a.name, b.name);
      EXPECT_EQ(a.start_byte, b.start_byte) << a.name;
      EXPECT_EQ(a.size_bytes, b.size_bytes) << a.name;
      EXPECT_EQ(a.is_signed, b.is_signed) << a.name;
      EXPECT_DOUBLE_EQ(a.scale, b.scale) << a.name;
      EXPECT_DOUBLE_EQ(a.offset, b.offset) << a.name;
      EXPECT_EQ(a.big_endian, b.big_endian) << a.name;
      EXPECT_EQ(a.unit, b.unit) << a.name;
    }
  }
}

}  // namespace
}  // namespace asvsim::can

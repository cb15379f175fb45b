// ArduPilot JSON codec: servo packet layout, magic and size checks, the reply
// framing SIM_JSON.cpp needs, and the PWM mappings.

#include <gtest/gtest.h>

#include <cmath>

#include "asvsim/core/units.hpp"
#include "asvsim/io/ardupilot/sim_json.hpp"

namespace asvsim::ardupilot {
namespace {

TEST(SimJson, ServoPacketLayout) {
  // magic 18458 = 0x481A, rate 1200 = 0x04B0, frame 0x01020304, pwm[0] 1500 = 0x05DC (little endian)
  std::vector<std::uint8_t> b{0x1A, 0x48, 0xB0, 0x04, 0x04, 0x03, 0x02, 0x01, 0xDC, 0x05};
  b.resize(kPacket16Bytes, 0);
  const auto p = decodeServoPacket(b.data(), b.size());
  ASSERT_TRUE(p);
  EXPECT_EQ(p->frame_rate, 1200);
  EXPECT_EQ(p->frame_count, 0x01020304u);
  EXPECT_EQ(p->pwm[0], 1500);
  EXPECT_EQ(p->channels, 16);
  EXPECT_EQ(encodeServoPacket(*p), b);
  PacketError why{};
  b[0] = 0x1B;
  EXPECT_FALSE(decodeServoPacket(b.data(), b.size(), &why));
  EXPECT_EQ(why, PacketError::kMagic);
  ServoPacket p32;
  p32.channels = 32;
  p32.pwm[31] = 1234;
  const auto b32 = encodeServoPacket(p32);
  ASSERT_EQ(b32.size(), kPacket32Bytes);
  EXPECT_EQ(decodeServoPacket(b32.data(), b32.size())->pwm[31], 1234);
  EXPECT_FALSE(decodeServoPacket(b32.data(), 41, &why));
  EXPECT_EQ(why, PacketError::kSize);
  // 32-channel magic in a 16-channel sized packet
  EXPECT_FALSE(decodeServoPacket(b32.data(), kPacket16Bytes, &why));
  EXPECT_EQ(why, PacketError::kMagic);
}

TEST(SimJson, ReplyFraming) {
  JsonState s;
  s.timestamp_s = 2.5;
  s.accel_body = {0, 0, -9.80665};
  const std::string j = encodeStateJson(s);
  EXPECT_EQ(j.front(), '\n');
  EXPECT_EQ(j.back(), '\n');
  EXPECT_EQ(j.find(' '), std::string::npos);
  EXPECT_EQ(j.substr(0, 50), "\n{\"timestamp\":2.5,\"imu\":{\"gyro\":[0,0,0],\"accel_bod");
  // the shortest text that reads back exactly (formatNumber), not 17 digits
  EXPECT_NE(j.find("\"accel_body\":[0,0,-9.80665]"), std::string::npos) << j;
  EXPECT_NE(j.find("\"quaternion\":[1,0,0,0]"), std::string::npos) << j;
}

TEST(SimJson, QuaternionOfAYaw) {
  const auto q = quaternionFromEuler(0.0, 0.0, kPi / 2);
  EXPECT_NEAR(q[0], std::sqrt(0.5), 1e-12);
  EXPECT_NEAR(q[3], std::sqrt(0.5), 1e-12);
}

TEST(SimJson, PwmMappings) {
  PwmMapping m;
  ServoPacket p;
  p.pwm[0] = 2000;
  p.pwm[2] = 1250;
  ActuatorCommand c = mapServos(m, p);
  EXPECT_DOUBLE_EQ(c.nL_rpm, 1000.0);
  EXPECT_DOUBLE_EQ(c.nR_rpm, -500.0);
  EXPECT_DOUBLE_EQ(c.rudder_rad, 0.0);
  m.reverse_right = true;
  EXPECT_DOUBLE_EQ(mapServos(m, p).nR_rpm, 500.0);
  p.pwm[0] = 0;  // not output
  EXPECT_DOUBLE_EQ(mapServos(m, p).nL_rpm, 0.0);
  // throttle + steering: SERVO1 steering, SERVO3 throttle
  PwmMapping t;
  t.mode = PwmMapping::Mode::kThrottleSteering;
  ServoPacket q;
  q.pwm[0] = 1750;  // half right
  q.pwm[2] = 1600;  // 20 % ahead
  c = mapServos(t, q);
  EXPECT_NEAR(c.nL_rpm, 200.0, 1e-9);
  EXPECT_NEAR(c.nR_rpm, 200.0, 1e-9);
  EXPECT_NEAR(radToDeg(c.rudder_rad), 15.0, 1e-9);
  q.pwm[2] = 900;  // below min: clamped
  EXPECT_NEAR(mapServos(t, q).nL_rpm, -1000.0, 1e-9);
}

}  // namespace
}  // namespace asvsim::ardupilot

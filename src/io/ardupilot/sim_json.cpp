// ArduPilot SITL JSON codec (pure, no Qt): see include/asvsim/io/ardupilot/sim_json.hpp.

#include "asvsim/io/ardupilot/sim_json.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "asvsim/core/format.hpp"
#include "asvsim/core/units.hpp"

namespace asvsim::ardupilot {
namespace {

std::uint16_t u16(const std::uint8_t* p) { return static_cast<std::uint16_t>(p[0] | (p[1] << 8)); }
std::uint32_t u32(const std::uint8_t* p) {
  return static_cast<std::uint32_t>(p[0]) | (static_cast<std::uint32_t>(p[1]) << 8) |
         (static_cast<std::uint32_t>(p[2]) << 16) | (static_cast<std::uint32_t>(p[3]) << 24);
}
void put16(std::vector<std::uint8_t>& b, std::uint16_t v) {
  b.push_back(static_cast<std::uint8_t>(v & 0xFF));
  b.push_back(static_cast<std::uint8_t>(v >> 8));
}

// the shortest text that reads back exactly; JSON has no NaN: 0
void append(std::string& out, double v) { appendNumber(out, std::isfinite(v) ? v : 0.0); }

template <std::size_t N>
void appendVector(std::string& out, const std::array<double, N>& v) {
  out += '[';
  for (std::size_t i = 0; i < N; ++i) {
    if (i) out += ',';
    append(out, v[i]);
  }
  out += ']';
}

}  // namespace

std::optional<ServoPacket> decodeServoPacket(const std::uint8_t* data, std::size_t size, PacketError* why) {
  if (why) *why = PacketError::kNone;
  if (size != kPacket16Bytes && size != kPacket32Bytes) {
    if (why) *why = PacketError::kSize;
    return std::nullopt;
  }
  const std::uint16_t magic = u16(data);
  if ((size == kPacket16Bytes && magic != kMagic16) || (size == kPacket32Bytes && magic != kMagic32)) {
    if (why) *why = PacketError::kMagic;
    return std::nullopt;
  }
  ServoPacket p;
  p.frame_rate = u16(data + 2);
  p.frame_count = u32(data + 4);
  p.channels = size == kPacket16Bytes ? 16 : 32;
  for (int i = 0; i < p.channels; ++i) p.pwm[static_cast<std::size_t>(i)] = u16(data + 8 + 2 * i);
  return p;
}

std::vector<std::uint8_t> encodeServoPacket(const ServoPacket& p) {
  std::vector<std::uint8_t> b;
  put16(b, p.channels == 32 ? kMagic32 : kMagic16);
  put16(b, p.frame_rate);
  for (int i = 0; i < 4; ++i) b.push_back(static_cast<std::uint8_t>((p.frame_count >> (8 * i)) & 0xFF));
  for (int i = 0; i < (p.channels == 32 ? 32 : 16); ++i) put16(b, p.pwm[static_cast<std::size_t>(i)]);
  return b;
}

std::string encodeStateJson(const JsonState& s) {
  // key order: none of these keys is a substring of one before it
  std::string o = "\n{\"timestamp\":";
  append(o, s.timestamp_s);
  o += ",\"imu\":{\"gyro\":";
  appendVector(o, s.gyro);
  o += ",\"accel_body\":";
  appendVector(o, s.accel_body);
  o += "},\"position\":";
  appendVector(o, s.position);
  o += ",\"velocity\":";
  appendVector(o, s.velocity);
  o += ",\"attitude\":";
  appendVector(o, s.attitude);
  o += ",\"quaternion\":";
  appendVector(o, s.quaternion);
  o += "}\n";
  return o;
}

std::array<double, 4> quaternionFromEuler(double roll, double pitch, double yaw) {
  const double cr = std::cos(roll / 2), sr = std::sin(roll / 2);
  const double cp = std::cos(pitch / 2), sp = std::sin(pitch / 2);
  const double cy = std::cos(yaw / 2), sy = std::sin(yaw / 2);
  return {cr * cp * cy + sr * sp * sy, sr * cp * cy - cr * sp * sy, cr * sp * cy + sr * cp * sy,
          cr * cp * sy - sr * sp * cy};
}

double normalisePwm(const PwmMapping& m, std::uint16_t pwm) {
  if (pwm == 0) return 0.0;  // channel not output (SITL before arming, or disabled)
  const double v = static_cast<double>(pwm);
  double x = v >= m.pwm_trim ? (v - m.pwm_trim) / std::max(1.0, m.pwm_max - m.pwm_trim)
                             : (v - m.pwm_trim) / std::max(1.0, m.pwm_trim - m.pwm_min);
  return std::clamp(x, -1.0, 1.0);
}

ActuatorCommand mapServos(const PwmMapping& m, const ServoPacket& p) {
  const auto ch = [&](int i) {
    return i >= 0 && i < p.channels ? p.pwm[static_cast<std::size_t>(i)] : std::uint16_t{0};
  };
  ActuatorCommand c;
  if (m.mode == PwmMapping::Mode::kSkidSteer) {
    c.nL_rpm = (m.reverse_left ? -1.0 : 1.0) * normalisePwm(m, ch(m.left_channel)) * m.max_rpm;
    c.nR_rpm = (m.reverse_right ? -1.0 : 1.0) * normalisePwm(m, ch(m.right_channel)) * m.max_rpm;
  } else {
    const double thr = (m.reverse_throttle ? -1.0 : 1.0) * normalisePwm(m, ch(m.throttle_channel));
    c.nL_rpm = c.nR_rpm = thr * m.max_rpm;
    c.rudder_rad = degToRad((m.reverse_steering ? -1.0 : 1.0) * normalisePwm(m, ch(m.steering_channel)) * m.max_rudder_deg);
  }
  return c;
}

}  // namespace asvsim::ardupilot

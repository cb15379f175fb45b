#include "asvsim/io/protocol/laser_codec.hpp"

#include <cmath>
#include <cstring>

#include "asvsim/core/units.hpp"

namespace asvsim::laser_protocol {
namespace {

void putU32(std::string& s, std::uint32_t v) {
  for (int i = 0; i < 4; ++i) s.push_back(static_cast<char>((v >> (8 * i)) & 0xFFu));
}
void putI32(std::string& s, std::int32_t v) { putU32(s, static_cast<std::uint32_t>(v)); }
void putI64(std::string& s, std::int64_t v) {
  const auto u = static_cast<std::uint64_t>(v);
  for (int i = 0; i < 8; ++i) s.push_back(static_cast<char>((u >> (8 * i)) & 0xFFu));
}
void putF32(std::string& s, float f) {
  std::uint32_t u = 0;
  static_assert(sizeof u == sizeof f);
  std::memcpy(&u, &f, sizeof u);
  putU32(s, u);
}

}  // namespace

std::uint32_t readU32(const char* p) {
  std::uint32_t v = 0;
  for (int i = 0; i < 4; ++i) v |= static_cast<std::uint32_t>(static_cast<unsigned char>(p[i])) << (8 * i);
  return v;
}
std::int64_t readI64(const char* p) {
  std::uint64_t v = 0;
  for (int i = 0; i < 8; ++i) v |= static_cast<std::uint64_t>(static_cast<unsigned char>(p[i])) << (8 * i);
  return static_cast<std::int64_t>(v);
}
float readF32(const char* p) {
  const std::uint32_t u = readU32(p);
  float f = 0.0f;
  std::memcpy(&f, &u, sizeof f);
  return f;
}
std::string u32Bytes(std::uint32_t v) {
  std::string s;
  putU32(s, v);
  return s;
}

LaserParamsWire laserParamsWire(const LaserParams& p) {
  LaserParamsWire w;
  w.num_laser_data = p.beam_count;
  w.countMin = 0;
  w.countMax = p.beam_count - 1;
  w.count_zero = (p.beam_count - 1) / 2;
  const double fov_deg = radToDeg(p.fov_rad);
  w.angle_res = static_cast<float>(p.beam_count > 1 ? fov_deg / (p.beam_count - 1) : 0.0);
  w.laser_min_angle = static_cast<float>(-0.5 * fov_deg);
  w.laser_max_angle = static_cast<float>(0.5 * fov_deg);
  w.max_range = static_cast<float>(p.max_range_m);
  w.range_res = 0.001f;
  w.scanning_frequency = static_cast<float>(p.rate_hz);
  return w;
}

std::string encodeReady() { return u32Bytes(kReplyReady); }

std::string encodeParams(const LaserParamsWire& p) {
  std::string s;
  s.reserve(4 + kLaserParamsBytes);
  putU32(s, kReplyParams);
  putI32(s, p.num_laser_data);
  putF32(s, p.angle_res);
  putI32(s, p.countMax);
  putI32(s, p.countMin);
  putF32(s, p.laser_min_angle);
  putF32(s, p.laser_max_angle);
  putI32(s, p.count_zero);
  putF32(s, p.max_range);
  putF32(s, p.range_res);
  putF32(s, p.scanning_frequency);
  return s;
}

std::string encodeData(const LaserScan& scan) {
  std::string s;
  s.reserve(kDataHeaderBytes + 4 * scan.ranges_mm.size());
  putU32(s, kReplyData);
  putU32(s, static_cast<std::uint32_t>(scan.ranges_mm.size()));
  putI64(s, scan.stamp_ns);
  for (const std::uint32_t r : scan.ranges_mm) putU32(s, r);
  return s;
}

std::string encodeError(LaserError e) {
  std::string s;
  putU32(s, kReplyError);
  putU32(s, static_cast<std::uint32_t>(e));
  return s;
}

bool decodeParams(std::string_view b, LaserParamsWire& p) {
  if (b.size() != 4 + kLaserParamsBytes || readU32(b.data()) != kReplyParams) return false;
  const char* d = b.data() + 4;
  p.num_laser_data = static_cast<std::int32_t>(readU32(d + 0));
  p.angle_res = readF32(d + 4);
  p.countMax = static_cast<std::int32_t>(readU32(d + 8));
  p.countMin = static_cast<std::int32_t>(readU32(d + 12));
  p.laser_min_angle = readF32(d + 16);
  p.laser_max_angle = readF32(d + 20);
  p.count_zero = static_cast<std::int32_t>(readU32(d + 24));
  p.max_range = readF32(d + 28);
  p.range_res = readF32(d + 32);
  p.scanning_frequency = readF32(d + 36);
  return true;
}

std::string LaserSession::feed(std::string_view bytes, const LaserScan* scan) {
  std::string out;
  if (close_) return out;
  pending_.append(bytes.data(), bytes.size());
  std::size_t off = 0;
  while (pending_.size() - off >= 4 && !close_) {
    const std::uint32_t code = readU32(pending_.data() + off);
    off += 4;
    switch (code) {
      case kRequestInit:
        initialised_ = true;
        out += encodeReady();
        break;
      case kRequestParams:
        out += initialised_ ? encodeParams(params_) : encodeError(LaserError::kNotInitialised);
        break;
      case kRequestData:
        if (!initialised_) out += encodeError(LaserError::kNotInitialised);
        else if (!scan || scan->ranges_mm.empty()) out += encodeError(LaserError::kNoScanYet);
        else out += encodeData(*scan);
        break;
      default:
        // the stream is out of step (or not this protocol): say so and close
        out += encodeError(LaserError::kUnknownRequest);
        close_ = true;
        break;
    }
  }
  pending_.erase(0, off);
  return out;
}

}  // namespace asvsim::laser_protocol

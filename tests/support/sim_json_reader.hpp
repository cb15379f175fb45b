#pragma once
// ArduPilot SITL's reading of the JSON backend's replies, as SIM_JSON.cpp
// does it (libraries/SITL/SIM_JSON.cpp): newlines to NUL, the text between the
// last two NULs, strstr for each key, sscanf "[%f, %f, %f]". Without
// GoogleTest: tests/ardupilot and tests/gui read the replies with it.

#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>

namespace asvsim::testing {

/// One state line as SIM_JSON.cpp reads it; ok when every key was found.
struct SitlState {
  double timestamp = 0.0;
  float gyro[3]{}, accel[3]{}, vel[3]{}, att[3]{}, quat[4]{};
  double pos[3]{};
  bool ok = false;
};

inline SitlState parseLikeSimJson(std::string buffer) {
  SitlState s;
  for (char& c : buffer)
    if (c == '\n') c = '\0';
  // the text between the last two NULs
  const std::size_t p2 = buffer.rfind('\0');
  if (p2 == std::string::npos || p2 == 0) return s;
  const std::size_t p1 = buffer.rfind('\0', p2 - 1);
  if (p1 == std::string::npos) return s;
  const char* text = buffer.c_str() + p1 + 1;
  const auto find = [&](const char* section, const char* key) -> const char* {
    const char* p = std::strstr(text, section);
    if (!p) return nullptr;
    p += std::strlen(section) + 1;
    p = std::strstr(p, key);
    if (!p) return nullptr;
    return p + std::strlen(key) + 2;  // past `key":`
  };
  const char* p = find("", "timestamp");
  if (!p) return s;
  s.timestamp = std::atof(p);
  bool ok = true;
  ok &= (p = find("imu", "gyro")) && std::sscanf(p, "[%f, %f, %f]", &s.gyro[0], &s.gyro[1], &s.gyro[2]) == 3;
  ok &= (p = find("imu", "accel_body")) && std::sscanf(p, "[%f, %f, %f]", &s.accel[0], &s.accel[1], &s.accel[2]) == 3;
  ok &= (p = find("", "position")) && std::sscanf(p, "[%lf, %lf, %lf]", &s.pos[0], &s.pos[1], &s.pos[2]) == 3;
  ok &= (p = find("", "attitude")) && std::sscanf(p, "[%f, %f, %f]", &s.att[0], &s.att[1], &s.att[2]) == 3;
  ok &= (p = find("", "quaternion")) &&
        std::sscanf(p, "[%f, %f, %f, %f]", &s.quat[0], &s.quat[1], &s.quat[2], &s.quat[3]) == 4;
  ok &= (p = find("", "velocity")) && std::sscanf(p, "[%f, %f, %f]", &s.vel[0], &s.vel[1], &s.vel[2]) == 3;
  s.ok = ok;
  return s;
}

}  // namespace asvsim::testing

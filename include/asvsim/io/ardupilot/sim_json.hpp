#pragma once
/// \file
/// ArduPilot SITL "JSON" backend wire format (pure codec, no Qt), after
/// ArduPilot's libraries/SITL/examples/JSON/readme.md and SIM_JSON.cpp:
/// SITL sends a binary servo packet (little endian: uint16 magic 18458 with
/// 16 PWM channels or 29569 with 32, uint16 frame_rate, uint32 frame_count,
/// uint16 pwm[N]); the physics backend answers each with one JSON line.

#include <array>
#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "asvsim/vessel/vessel.hpp"

namespace asvsim::ardupilot {

inline constexpr std::uint16_t kMagic16 = 18458;
inline constexpr std::uint16_t kMagic32 = 29569;
inline constexpr std::size_t kPacket16Bytes = 8 + 2 * 16;  // 40
inline constexpr std::size_t kPacket32Bytes = 8 + 2 * 32;  // 72

struct ServoPacket {
  std::uint16_t frame_rate = 0;   ///< SIM_RATE_HZ: the physics step ArduPilot asks for [Hz]
  std::uint32_t frame_count = 0;  ///< +1 per new frame; repeated on a resend; restarts from 0 when SITL restarts
  int channels = 16;
  std::array<std::uint16_t, 32> pwm{};  ///< [us], 0 when a channel is not output
};

enum class PacketError { kNone, kSize, kMagic };
/// Decodes a datagram; std::nullopt and `why` for a wrong size or a magic that does not fit it.
std::optional<ServoPacket> decodeServoPacket(const std::uint8_t* data, std::size_t size, PacketError* why = nullptr);
/// The datagram ArduPilot would send (for tests and tools).
std::vector<std::uint8_t> encodeServoPacket(const ServoPacket& p);

/// What SIM_JSON.cpp reads (frames: body FRD, earth NED).
struct JsonState {
  double timestamp_s = 0.0;                 ///< physics time, absolute
  std::array<double, 3> gyro{};             ///< body rates p, q, r [rad/s]
  std::array<double, 3> accel_body{};       ///< specific force in the body frame [m/s^2] (at rest: 0, 0, -g)
  std::array<double, 3> position{};         ///< NED from the origin (SITL's home) [m]
  std::array<double, 3> velocity{};         ///< NED [m/s]
  std::array<double, 3> attitude{};         ///< roll, pitch, yaw [rad]
  std::array<double, 4> quaternion{1, 0, 0, 0};  ///< w, x, y, z, body to earth, the same attitude
};

/// "\n{...}\n": SIM_JSON.cpp turns newlines into NULs and parses the text
/// between the last two, so the line is framed by newlines on both sides.
/// Its parser finds each key with strstr and reads the value right after
/// `"key":`, vectors with sscanf("[%f, %f, %f]"): no spaces after colons, keys
/// that are not substrings of earlier keys, numbers as %.17g.
std::string encodeStateJson(const JsonState& s);

/// Euler (roll, pitch, yaw; ZYX) to the quaternion w, x, y, z.
std::array<double, 4> quaternionFromEuler(double roll, double pitch, double yaw);

/// How servo outputs become actuator commands.
struct PwmMapping {
  enum class Mode { kSkidSteer, kThrottleSteering };
  Mode mode = Mode::kSkidSteer;
  int left_channel = 0;      ///< SERVO1 (function 73, ThrottleLeft), 0-based
  int right_channel = 2;     ///< SERVO3 (function 74, ThrottleRight)
  int throttle_channel = 2;  ///< SERVO3 (function 70, Throttle)
  int steering_channel = 0;  ///< SERVO1 (function 26, GroundSteering)
  double pwm_min = 1000.0, pwm_trim = 1500.0, pwm_max = 2000.0;  ///< SERVOx_MIN/TRIM/MAX [us]
  bool reverse_left = false, reverse_right = false, reverse_throttle = false, reverse_steering = false;
  double max_rpm = 1000.0;        ///< full throttle [rpm]
  double max_rudder_deg = 30.0;   ///< full steering [deg]
};

/// PWM to [-1, 1] around the trim (0 for a channel that is not output).
double normalisePwm(const PwmMapping& m, std::uint16_t pwm);
/// Skid steering: nL, nR from the two throttles, rudder 0; throttle + steering:
/// both propellers from the throttle, the rudder from the steering.
ActuatorCommand mapServos(const PwmMapping& m, const ServoPacket& p);

}  // namespace asvsim::ardupilot

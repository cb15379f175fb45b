#pragma once
/// \file
/// The thesis's laser data protocol (thesis 3.3.2.9, "Laser data communication
/// thread"): the handshake between the simulator and an obstacle-avoidance
/// (OA) program, with a byte layout of our own where the seed gives none.
/// docs/protocol.md section 10 documents every byte. Pure code, no Qt and no
/// sockets: the transport feeds received bytes to a LaserSession and writes
/// back what it returns.
///
/// All integers and floats are little-endian, packed, fixed size:
///
///   request  (OA -> simulator): uint32 code (1 init, 2 parameters, 3 data)
///   ready    (reply to 1):      uint32 kReplyReady
///   params   (reply to 2):      uint32 kReplyParams, then Laser_Params (40 bytes)
///   data     (reply to 3):      uint32 kReplyData, uint32 count, int64 t_ns,
///                               count x uint32 range [mm]
///   error:                      uint32 kReplyError, uint32 error code

#include <array>
#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>

#include "asvsim/sensors/laser.hpp"

namespace asvsim::laser_protocol {

/// Request codes (OA -> simulator).
inline constexpr std::uint32_t kRequestInit = 1;
inline constexpr std::uint32_t kRequestParams = 2;
inline constexpr std::uint32_t kRequestData = 3;

/// Reply codes (simulator -> OA): the first 4 bytes of every reply.
/// On the wire their bytes read as ASCII: "RDY\0", "PRM\0", "DAT\0", "ERR\0".
inline constexpr std::uint32_t kReplyReady = 0x00594452;   ///< ready (reply to init)
inline constexpr std::uint32_t kReplyParams = 0x004D5250;  ///< Laser_Params follow
inline constexpr std::uint32_t kReplyData = 0x00544144;    ///< count, time and ranges follow
inline constexpr std::uint32_t kReplyError = 0x00525245;   ///< an error code follows

/// Error codes (after kReplyError).
enum class LaserError : std::uint32_t {
  kUnknownRequest = 1,  ///< not 1, 2 or 3: the reply is sent, then the connection is closed
  kNotInitialised = 2,  ///< parameters or data asked before init: the connection stays open
  kNoScanYet = 3,       ///< data asked before the first scan: the connection stays open
};

/// The thesis's Laser_Params struct, field for field (C layout: 10 fields of
/// 4 bytes, int32 or float32, no padding: 40 bytes).
struct LaserParamsWire {
  std::int32_t num_laser_data = 1081;
  float angle_res = 0.25f;           ///< [deg]
  std::int32_t countMax = 1080;
  std::int32_t countMin = 0;
  float laser_min_angle = -135.0f;   ///< [deg]
  float laser_max_angle = 135.0f;    ///< [deg]
  std::int32_t count_zero = 540;
  float max_range = 30.0f;           ///< [m]
  float range_res = 0.001f;          ///< [m]
  float scanning_frequency = 40.0f;  ///< [Hz]
};
inline constexpr std::size_t kLaserParamsBytes = 40;
inline constexpr std::size_t kDataHeaderBytes = 16;

/// The struct for a laser (beam count, field of view, range, rate).
LaserParamsWire laserParamsWire(const LaserParams& p);

// encoders: the exact bytes of each reply
std::string encodeReady();
std::string encodeParams(const LaserParamsWire& p);
std::string encodeData(const LaserScan& scan);
std::string encodeError(LaserError e);

// decoders (clients, tests); false when the bytes are not that reply
bool decodeParams(std::string_view bytes, LaserParamsWire& out);  ///< bytes: the 44-byte reply
std::uint32_t readU32(const char* p);
std::int64_t readI64(const char* p);
float readF32(const char* p);
std::string u32Bytes(std::uint32_t v);

/// One connection's side of the handshake. Feed it the bytes received; it
/// returns the bytes to send. `scan`: the latest scan (null before the first).
class LaserSession {
 public:
  explicit LaserSession(LaserParamsWire params) : params_(params) {}
  std::string feed(std::string_view bytes, const LaserScan* scan);
  bool closeAfterReply() const { return close_; }  ///< true after an unknown request
  bool initialised() const { return initialised_; }

 private:
  LaserParamsWire params_;
  std::string pending_;  ///< a partial request (< 4 bytes)
  bool initialised_ = false;
  bool close_ = false;
};

}  // namespace asvsim::laser_protocol

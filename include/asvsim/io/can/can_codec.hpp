#pragma once
/// \file
/// CAN frame layout of the hybrid configuration (pure codec, no Qt): the
/// motor command frame the vessel's navigation puts on the bus (rudder angle,
/// left and right propeller rpm) and the state frames the vessel's Manager
/// reads back (thesis 3.3.1). Signals are byte aligned integers with a scale and
/// an offset, little (Intel) or big (Motorola) endian; the default layout is
/// docs/can.md and docs/asvsim.dbc, and a YAML file (--can-config) overrides it.

#include <array>
#include <cstdint>
#include <map>
#include <optional>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

namespace asvsim::can {

/// A bad layout file: the message names the file, the key path and what was expected.
class CanConfigError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// One signal: physical = raw * scale + offset; raw is a size_bytes integer at start_byte.
struct Signal {
  std::string name;
  int start_byte = 0;
  int size_bytes = 2;      ///< 1, 2 or 4
  bool is_signed = true;
  double scale = 1.0;
  double offset = 0.0;
  bool big_endian = false; ///< false: little endian (Intel), as the DBC's @1
  std::string unit;
};

struct FrameLayout {
  std::string name;
  std::uint32_t id = 0;
  bool extended = false;   ///< 29-bit identifier
  int dlc = 8;             ///< the exact payload length accepted / sent
  std::vector<Signal> signal_defs;
  const Signal* find(std::string_view name) const;
};

/// The whole layout: one command frame in, three state frames out.
struct CanLayout {
  FrameLayout command;   ///< in: rudder_deg, nl_rpm, nr_rpm
  FrameLayout position;  ///< out: lat_deg, lon_deg
  FrameLayout motion;    ///< out: heading_deg, surge_mps, yaw_rate_dps, flow_mps
  FrameLayout attitude;  ///< out: pitch_deg, roll_deg, t_ms
  double command_timeout_s = 0.5;  ///< commands older than this (simulated time) stop the motors
  std::size_t vessel = 0;          ///< the vessel on the bus
  /// State frames per second of simulated time (0: after every control
  /// period). 20 Hz, the thesis's control rate, also when ArduPilot's lock-step
  /// makes the control period 1/1200 s.
  double state_hz = 20.0;
  std::vector<const FrameLayout*> outgoing() const { return {&position, &motion, &attitude}; }
};

/// The documented default (docs/can.md).
CanLayout defaultCanLayout();

/// Overrides the default with a YAML file (schema in docs/can.md); unknown keys are errors.
CanLayout loadCanLayout(const std::string& path);
CanLayout parseCanLayout(std::string_view yaml_text, const std::string& source_name);

/// Checks ids, lengths and that signal_defs fit their frame; throws CanConfigError.
void validate(const CanLayout& l);

using Payload = std::vector<std::uint8_t>;

/// Writes `value` (physical units) into the payload; the raw integer is
/// rounded and saturated to the signal's range.
void encodeSignal(const Signal& s, double value, Payload& payload);
/// Reads a signal (physical units) from the payload (which must be long enough).
double decodeSignal(const Signal& s, const Payload& payload);

/// Encodes a frame from named values (missing names encode 0).
Payload encodeFrame(const FrameLayout& f, const std::map<std::string, double>& values);

struct MotorCommand {
  double rudder_deg = 0.0;
  double nl_rpm = 0.0;
  double nr_rpm = 0.0;
};

/// Why a received frame was not taken.
enum class Reject { kNone, kWrongId, kWrongLength };

/// Decodes the command frame; std::nullopt and `why` when the id or length does not match.
std::optional<MotorCommand> decodeCommand(const CanLayout& l, std::uint32_t id, bool extended, const Payload& p,
                                          Reject* why = nullptr);

/// The state the Manager reads (units as in the signal names).
struct VesselCanState {
  double lat_deg = 0.0, lon_deg = 0.0;
  double heading_deg = 0.0, surge_mps = 0.0, yaw_rate_dps = 0.0, flow_mps = 0.0;
  double pitch_deg = 0.0, roll_deg = 0.0;
  double t_s = 0.0;
};

struct Frame {
  std::uint32_t id = 0;
  bool extended = false;
  Payload payload;
};
/// The three state frames, in the order position, motion, attitude.
std::vector<Frame> encodeState(const CanLayout& l, const VesselCanState& s);

}  // namespace asvsim::can

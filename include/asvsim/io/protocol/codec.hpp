#pragma once
/// \file
/// The native protocol's codec (docs/protocol.md): newline-delimited JSON,
/// one message per line, text <-> message structs. Pure functions, no Qt and
/// no sockets, so the codec can be unit-tested and fuzzed on its own; the
/// transport (io/service) only splits lines and moves bytes.
///
/// Units on the wire are the scenario's: degrees, knots, rpm, metres, seconds.

#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <variant>
#include <vector>

#include "asvsim/sim/runner.hpp"
#include "asvsim/sim/world_edit.hpp"

namespace asvsim::protocol {

/// Protocol version this build speaks (the only one so far).
inline constexpr int kVersion = 1;
/// Oldest version this build accepts.
inline constexpr int kMinVersion = 1;
/// Longest accepted line, newline excluded [bytes]; a longer line is an error
/// and the connection is closed.
inline constexpr std::size_t kMaxLineBytes = 64 * 1024;

enum class Role { kController, kObserver };

// ---- client -> server -------------------------------------------------------

struct Hello {
  int version = kVersion;   ///< highest version the client speaks
  std::string client;       ///< client name (for logs and `error` messages)
  Role role = Role::kObserver;
};

struct Actuators {
  std::size_t vessel = 0;
  double rudder_deg = 0.0;       ///< commanded rudder [deg], > 0 turns to starboard
  double nl_rpm = 0.0;           ///< commanded left propeller [rpm]
  double nr_rpm = 0.0;           ///< commanded right propeller [rpm]
  std::string source;            ///< who commands (empty: the client's name)
  int priority = 0;              ///< the highest live priority drives
  bool step = true;              ///< lockstep: step one control period after applying
};

struct Subscribe {
  std::vector<std::string> topics;
};

struct Unsubscribe {
  std::vector<std::string> topics;
};

/// Directions arrive as toward_deg or from_deg (not both); decoded to toward.
struct SetCurrent {
  FieldEdit edit;
};

struct SetWind {
  FieldEdit edit;
};

struct SetWaves {
  WaveEdit edit;
};

struct Step {
  std::uint32_t count = 1;  ///< control periods to step (lockstep)
};

struct Ping {
  std::string id;  ///< echoed in the `pong`
};

using ClientMessage =
    std::variant<Hello, Actuators, Subscribe, Unsubscribe, SetCurrent, SetWind, SetWaves, Step, Ping>;

/// The wire name of a client message ("hello", "actuators", ...).
const char* typeName(const ClientMessage& m);

/// Why a line is not a valid message: the offending field ("" for the line
/// itself, "type" for an unknown type), a message saying what was expected
/// and what was found, and the message type when it was readable.
struct DecodeError {
  std::string field;
  std::string message;
  std::string type;
};

/// Decodes one line (without its newline). Unknown fields are ignored (a newer
/// client may send more); missing required fields and wrong types are errors.
std::variant<ClientMessage, DecodeError> decodeClientMessage(std::string_view line);

/// Encodes a client message as one line, newline included (clients, tests, tools).
std::string encodeClientMessage(const ClientMessage& m);

// ---- server -> client -------------------------------------------------------

struct VesselInfo {
  std::size_t index = 0;
  std::string name;
  std::string model;
};

struct Welcome {
  int version = kVersion;        ///< negotiated version
  std::string server;            ///< "asvsim X.Y.Z"
  std::uint64_t client_id = 0;
  double control_period_s = 0.05;
  double physics_step_s = 0.01;
  std::string clock;             ///< realtime | fast | lockstep
  double speed = 1.0;
  double t_s = 0.0;
  double duration_s = 0.0;
  std::vector<VesselInfo> vessels;
  std::vector<std::string> topics;          ///< available now
  std::vector<std::string> planned_topics;  ///< known, not available yet
};

std::string encodeWelcome(const Welcome& w);

/// `state` of one vessel: every column of sampleColumns() plus vessel and name.
std::string encodeState(std::size_t vessel, const std::string& name, const Sample& s);

/// `environment` at one vessel, with the modes of the fields.
struct EnvironmentReport {
  std::size_t vessel = 0;
  double t_s = 0.0;
  bool current_manual = false, wind_manual = false;
  std::string waves_mode;  ///< off | from_wind | manual
  double current_speed_kn = 0.0, current_toward_deg = 0.0;
  double wind_speed_kn = 0.0, wind_from_deg = 0.0;
  double wave_amplitude_m = 0.0, wave_period_s = 0.0, wave_length_m = 0.0, wave_toward_deg = 0.0;
};
std::string encodeEnvironment(const EnvironmentReport& e);

/// An `events` message: kind plus optional details.
struct Event {
  std::string kind;           ///< controller_lost, controller_changed, world_edit, stopped, ...
  double t_s = 0.0;
  std::optional<std::size_t> vessel;
  std::string client;         ///< the client concerned, when there is one
  std::string source;
  std::string detail;         ///< free text
};
std::string encodeEvent(const Event& e);

/// An `error` reply. `fatal`: the server closes the connection after it.
std::string encodeError(std::string_view field, std::string_view message, std::string_view in_reply_to = {},
                        bool fatal = false);

std::string encodePong(std::string_view id, double t_s);

/// An `ack`: a world edit or subscription was applied.
std::string encodeAck(std::string_view in_reply_to, double t_s);

}  // namespace asvsim::protocol

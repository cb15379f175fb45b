#pragma once
/// \file
/// Adapters over the one service (issue 7): NMEA 0183 out, the CAN bus of the
/// hybrid configuration, ArduPilot's SITL JSON backend. Each lives in its own
/// folder (src/io/nmea, src/io/can, src/io/ardupilot) as a pure codec plus a
/// thin Qt transport, and is attached to the service by a flag of
/// `asvsim serve`. The service owns the ScenarioRun; an adapter sees it
/// through AdapterHost: it reads the run after every control period, may drive
/// a vessel through the service's command override (as a native controller
/// does) and, if it owns the clock (ArduPilot lock-step), steps the run.
/// Everything runs in the service's event loop thread.

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "asvsim/sim/runner.hpp"

namespace asvsim::service {

/// What an adapter reports to the `status` topic (`peers` message,
/// docs/protocol.md) and to summary.json.
struct AdapterStatus {
  std::string kind;                ///< "nmea", "can", "ardupilot"
  std::string endpoint;            ///< as given on the command line, e.g. "udp://127.0.0.1:10110"
  bool up = false;                 ///< the transport is open (socket bound, bus connected)
  std::vector<std::string> peers;  ///< connected peers ("127.0.0.1:40312"; for a bus: the last senders)
  std::uint64_t rx = 0;            ///< frames/packets/lines received and accepted
  std::uint64_t tx = 0;            ///< frames/packets/sentences sent
  std::uint64_t drops = 0;         ///< received and rejected (wrong id, length, magic, ...)
  std::string last_error;          ///< the latest problem in words, empty if none
};

/// The service as an adapter sees it.
class AdapterHost {
 public:
  virtual ~AdapterHost() = default;
  virtual const ScenarioRun& run() const = 0;
  /// Drives a vessel: `command` is held from the next control period (as a
  /// native `actuators` message); std::nullopt hands the vessel back to the
  /// scenario's controller. `source` names the adapter in events.
  virtual void drive(std::size_t vessel, const std::string& source, std::optional<ActuatorCommand> command) = 0;
  /// Advances one control period now (an adapter that owns the clock).
  virtual void step() = 0;
  /// Puts the run back to its start (ArduPilot restarted): state, world,
  /// controllers and counters as at t = 0, every adapter's afterReset();
  /// who drives which vessel and the held commands stay (docs/ardupilot.md).
  virtual void reset() = 0;
  /// Publishes an `events` message (kind, vessel, detail) and logs it.
  virtual void event(const std::string& kind, std::optional<std::size_t> vessel, const std::string& detail) = 0;
  /// A line on stderr unless the service is quiet.
  virtual void log(const std::string& line) = 0;
};

class Adapter {
 public:
  virtual ~Adapter() = default;
  /// Opens the transport; throws ServiceError (printed, exit code 2) when it
  /// cannot (port in use, no such CAN plugin).
  virtual void start(AdapterHost& host) = 0;
  /// Called after every control period.
  virtual void afterStep() {}
  /// Called once when the service stops.
  virtual void stop() {}
  virtual AdapterStatus status() const = 0;
  /// True when the adapter steps the run (the service then runs lock-step).
  virtual bool ownsClock() const { return false; }
  /// The vessel this adapter commands, if it commands one. One vessel, one
  /// commanding adapter: the service refuses to start when two adapters
  /// would command the same vessel (docs/protocol.md, "Who drives a vessel").
  virtual std::optional<std::size_t> commandedVessel() const { return std::nullopt; }
  /// Called after AdapterHost::reset() put the run back to its start:
  /// schedules and timers that run in simulated time start over.
  virtual void afterReset() {}
};

}  // namespace asvsim::service

#pragma once
// Who drives which vessel (docs/protocol.md, "Who drives a vessel"): a
// controller client by priority (a higher one takes over, the driver's own
// source keeps it), an adapter as a client of the highest priority, or the
// scenario's controller when nobody does. The holder's command is the run's
// command override from the next control period; every change is an event.

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "asvsim/sim/runner.hpp"
#include "publisher.hpp"

namespace asvsim::service {

class Arbitration {
 public:
  Arbitration(ScenarioRun& run, Publisher& publisher) : run_(run), publisher_(publisher), drivers_(run.model().vessels.size()) {}

  std::size_t vessels() const { return drivers_.size(); }

  /// A controller client's actuators: empty when it drives the vessel now
  /// (claimed, taken over or kept) and its command is held; else why not.
  std::string clientCommand(std::uint64_t client_id, const std::string& client, std::size_t vessel,
                            const std::string& source, int priority, const ActuatorCommand& command);
  /// An adapter's command (std::nullopt: the vessel goes back to its scenario controller).
  void adapterCommand(std::size_t vessel, const std::string& source, const std::optional<ActuatorCommand>& command);
  /// A client went away: the vessels it drove stop (motors and rudder 0), with a controller_lost event.
  void clientGone(std::uint64_t client_id);

  /// The held commands, to put back after the run was reset (who drives stays).
  std::vector<std::optional<ActuatorCommand>> heldCommands() const;
  void restoreCommands(const std::vector<std::optional<ActuatorCommand>>& held);

 private:
  struct Driver {
    std::uint64_t client_id = 0;  ///< 0: an adapter
    std::string client;
    std::string source;
    int priority = 0;
  };
  ScenarioRun& run_;
  Publisher& publisher_;
  std::vector<std::optional<Driver>> drivers_;
};

}  // namespace asvsim::service

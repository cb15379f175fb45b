// Controller arbitration: clients by priority, adapters above them.

#include "arbitration.hpp"

#include <limits>

namespace asvsim::service {
namespace proto = asvsim::protocol;

std::string Arbitration::clientCommand(std::uint64_t client_id, const std::string& client, std::size_t vessel,
                                       const std::string& source, int priority, const ActuatorCommand& command) {
  std::optional<Driver>& d = drivers_[vessel];
  const bool same = d && d->client_id == client_id && d->source == source;
  if (!same) {
    if (d && priority <= d->priority)
      return "vessel " + std::to_string(vessel) + " is driven by client \"" + d->client + "\" (source \"" + d->source +
             "\", priority " + std::to_string(d->priority) + "); send a priority above " +
             std::to_string(d->priority) + " to take over";
    proto::Event e;
    e.kind = d ? "controller_changed" : "controller_claimed";
    e.t_s = run_.timeSeconds();
    e.vessel = vessel;
    e.client = client;
    e.source = source;
    e.detail = d ? "took over from \"" + d->client + "\" (source \"" + d->source + "\", priority " +
                       std::to_string(d->priority) + ") with priority " + std::to_string(priority)
                 : "priority " + std::to_string(priority);
    d = Driver{client_id, client, source, priority};
    publisher_.publishEvent(e);
  } else {
    d->priority = priority;
  }
  run_.setCommandOverride(vessel, command);
  return {};
}

void Arbitration::adapterCommand(std::size_t vessel, const std::string& source,
                                 const std::optional<ActuatorCommand>& command) {
  if (vessel >= drivers_.size()) return;
  std::optional<Driver>& d = drivers_[vessel];
  if (!command) {
    if (d && d->client_id == 0 && d->source == source) d.reset();
    run_.setCommandOverride(vessel, std::nullopt);
    return;
  }
  // an adapter drives like a client with id 0 and the highest priority: a native controller is displaced
  if (!d || d->client_id != 0 || d->source != source) {
    proto::Event e;
    e.kind = d ? "controller_changed" : "controller_claimed";
    e.t_s = run_.timeSeconds();
    e.vessel = vessel;
    e.client = source;
    e.source = source;
    e.detail = d ? "adapter took over from \"" + d->client + "\"" : "adapter";
    d = Driver{0, source, source, std::numeric_limits<int>::max()};
    publisher_.publishEvent(e);
  }
  run_.setCommandOverride(vessel, *command);
}

void Arbitration::clientGone(std::uint64_t client_id) {
  for (std::size_t v = 0; v < drivers_.size(); ++v) {
    if (!drivers_[v] || drivers_[v]->client_id != client_id) continue;
    const Driver d = *drivers_[v];
    drivers_[v].reset();
    run_.setCommandOverride(v, ActuatorCommand{});
    proto::Event e;
    e.kind = "controller_lost";
    e.t_s = run_.timeSeconds();
    e.vessel = v;
    e.client = d.client;
    e.source = d.source;
    e.detail = "the controlling client disconnected; motors and rudder set to 0";
    publisher_.publishEvent(e);
  }
}

std::vector<std::optional<ActuatorCommand>> Arbitration::heldCommands() const {
  std::vector<std::optional<ActuatorCommand>> held;
  for (std::size_t v = 0; v < drivers_.size(); ++v) held.push_back(run_.commandOverride(v));
  return held;
}

void Arbitration::restoreCommands(const std::vector<std::optional<ActuatorCommand>>& held) {
  for (std::size_t v = 0; v < drivers_.size(); ++v)
    if (drivers_[v]) run_.setCommandOverride(v, held[v]);
}

}  // namespace asvsim::service

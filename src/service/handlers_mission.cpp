// Handlers of move_to (to the navigation programs subscribed to it, else the
// in-process navigation) and of the navigation programs' mission reports.

#include "asvsim/sim/controller_factory.hpp"
#include "handlers.hpp"

namespace asvsim::service {
namespace proto = asvsim::protocol;

void MessageHandlers::handle(Client& c, const proto::MoveToMsg& m) {
  if (const std::string e = vesselError(m.vessel); !e.empty()) {
    error(c, "vessel", e, "move_to");
    return;
  }
  ScenarioRun& run = ctx_.run;
  const auto resolved = proto::toMoveTo(m, ctx_.scenario.vessels[m.vessel].control.navigation.defaults);
  if (const auto* err = std::get_if<proto::DecodeError>(&resolved)) {
    error(c, err->field, err->message, "move_to");
    return;
  }
  const MoveTo& mv = std::get<MoveTo>(resolved);
  // the scenario's checks: waypoints on water of the map, follow-line points apart, ...
  if (const std::string err = validateMoveTo(mv, waterOf(run.model()), &run.model().georef); !err.empty()) {
    // "moveTo.params.min_speed_mps: expected ..." -> field min_speed_mps; "moveTo.wp2: ..." -> wp2
    std::string field = "wp2";
    if (const auto colon = err.find(':'); err.starts_with("moveTo.") && colon != std::string::npos) {
      field = err.substr(7, colon - 7);
      if (field.starts_with("params.")) field = field.substr(7);
    }
    error(c, field, err, "move_to");
    return;
  }
  std::size_t forwarded = 0;
  const std::string line = proto::encodeClientMessage(proto::fromMoveTo(mv, m.vessel));
  for (auto& [id, other] : ctx_.sessions.clients()) {
    if (!other->subscribed("move_to")) continue;
    send(*other, line);
    ++forwarded;
  }
  std::string detail;
  if (forwarded > 0) {
    detail = "forwarded to " + std::to_string(forwarded) + " navigation client(s)";
  } else if (auto* nav = dynamic_cast<NavigationController*>(run.mutableController(m.vessel))) {
    try {
      nav->send(mv);
    } catch (const std::invalid_argument& e) {
      error(c, "wp2", e.what(), "move_to");
      return;
    }
    detail = "given to the in-process navigation";
    if (run.commandOverride(m.vessel))
      detail += " (note: a client drives vessel " + std::to_string(m.vessel) +
                ", so it takes effect when that client lets go)";
  } else {
    error(c, "vessel",
          "no navigation runs for vessel " + std::to_string(m.vessel) +
              ": start the service with --nav (asvsim-nav) or --nav=internal, or connect a navigation client "
              "subscribed to topic move_to",
          "move_to");
    return;
  }
  send(c, proto::encodeAck("move_to", run.timeSeconds(), std::nullopt, detail));
}

void MessageHandlers::handle(Client& c, const proto::MissionMsg& m) {
  // only a navigation program (it gets the move_to) knows the mission it executes
  if (!c.topics.count("move_to")) {
    error(c, "type",
          "mission reports come from a navigation program: subscribe to topic move_to first (docs/protocol.md, "
          "mission)",
          "mission");
    return;
  }
  if (const std::string e = vesselError(m.report.vessel); !e.empty()) {
    error(c, "vessel", e, "mission");
    return;
  }
  ctx_.missions.report(c, m.report);
}

}  // namespace asvsim::service

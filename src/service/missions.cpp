// The mission broker and the `mission` topic.

#include "missions.hpp"

namespace asvsim::service {
namespace proto = asvsim::protocol;

MissionBroker::MissionBroker(Sessions& sessions, const ScenarioRun& run)
    : sessions_(sessions), run_(run), sent_(run.state().vessels.size()), reported_(run.state().vessels.size()) {}

const MissionBroker::Reported* MissionBroker::reported(std::size_t vessel) const {
  const std::optional<Reported>& r = reported_[vessel];
  if (!r) return nullptr;
  const Client* c = sessions_.live(r->client_id);
  if (!c || !c->topics.count("move_to")) return nullptr;
  return &*r;
}

void MissionBroker::report(const Client& from, const proto::MissionReport& report) {
  Reported r{from.id, ++reports_, report};
  r.report.source = "client";
  r.report.client = from.name;
  reported_[report.vessel] = std::move(r);
}

void MissionBroker::forgetGone() {
  for (auto& r : reported_)
    if (r && sessions_.clients().find(r->client_id) == sessions_.clients().end()) r.reset();
}

void MissionBroker::invalidate() {
  for (Sent& s : sent_) s.valid = false;
}

proto::MissionReport MissionBroker::missionOf(std::size_t vessel) const {
  // the mission of the navigation a move_to for this vessel goes to (section move_to)
  if (sessions_.anySubscribed("move_to")) {
    if (const Reported* rep = reported(vessel)) return rep->report;
    proto::MissionReport r;
    r.vessel = vessel;
    r.t_s = run_.timeSeconds();
    r.source = "external";
    return r;
  }
  if (const auto* nav = dynamic_cast<const NavigationController*>(run_.controller(vessel)))
    return proto::missionReport(vessel, run_.timeSeconds(), *nav);
  proto::MissionReport r;
  r.vessel = vessel;
  r.t_s = run_.timeSeconds();
  r.source = "none";
  return r;
}

void MissionBroker::sendAll(Client& c) {
  for (std::size_t v = 0; v < run_.model().vessels.size(); ++v) sessions_.send(c, proto::encodeMission(missionOf(v)));
}

void MissionBroker::check() {
  const bool forwarded = sessions_.anySubscribed("move_to");
  for (std::size_t v = 0; v < sent_.size(); ++v) {
    const auto* nav = forwarded ? nullptr : dynamic_cast<const NavigationController*>(run_.controller(v));
    const Reported* rep = forwarded ? reported(v) : nullptr;
    const char* source = rep ? "client" : forwarded ? "external" : nav ? "navigation" : "none";
    const std::uint64_t rev = rep ? rep->seq : nav ? nav->missionRevision() : 0;
    Sent& sent = sent_[v];
    if (sent.valid && sent.source == source && sent.revision == rev) continue;
    sent = Sent{source, rev, true};
    std::string line;
    for (auto& [id, c] : sessions_.clients()) {
      if (!c->subscribed("mission")) continue;
      if (line.empty()) line = proto::encodeMission(missionOf(v));
      sessions_.send(*c, line);
    }
  }
}

}  // namespace asvsim::service

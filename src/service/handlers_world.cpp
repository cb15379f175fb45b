// Handlers of run-time edits: the environment (set_current, set_wind,
// set_waves), the boats and shallows of the world, and faults (inject_fault).

#include <cmath>
#include <cstdio>

#include "asvsim/core/format.hpp"
#include "asvsim/core/units.hpp"
#include "handlers.hpp"

namespace asvsim::service {
namespace proto = asvsim::protocol;

namespace {

std::string staleBoat(std::uint64_t id) {
  return "expected the id of a boat in the world, found " + std::to_string(id) +
         " (removed, or never added; ids come from the add_boat reply)";
}
std::string staleShallow(std::uint64_t id) {
  return "expected the id of a shallow in the world, found " + std::to_string(id) +
         " (removed, or never added; ids come from the add_shallow reply)";
}

// a position given as latitude and longitude (`at`) replaces the message's x_m, y_m
template <class Def>
void placeAt(Def& d, const std::optional<LatLon>& at, const Georef& georef) {
  if (!at) return;
  const PointNed p = georef.toNed(*at);
  d.x_m = p.x_m;
  d.y_m = p.y_m;
}

}  // namespace

// ---- the environment ----------------------------------------------------------------

void MessageHandlers::environmentEdited(Client& c, const std::optional<WorldEditError>& err, const char* type) {
  if (err) {
    error(c, err->field, err->message, type);
    return;
  }
  send(c, proto::encodeAck(type, ctx_.run.timeSeconds()));
  proto::Event e;
  e.kind = "world_edit";
  e.t_s = ctx_.run.timeSeconds();
  e.client = c.name;
  e.detail = type;
  ctx_.publisher.publishEvent(e);
  ctx_.run.refreshSamples();  // the environment at the vessels changed now, between periods
  ctx_.publisher.publishEnvironment();
}

void MessageHandlers::handle(Client& c, const proto::SetCurrent& m) {
  environmentEdited(c, ctx_.run.applyCurrentEdit(m.edit), "set_current");
}
void MessageHandlers::handle(Client& c, const proto::SetWind& m) {
  environmentEdited(c, ctx_.run.applyWindEdit(m.edit), "set_wind");
}
void MessageHandlers::handle(Client& c, const proto::SetWaves& m) {
  environmentEdited(c, ctx_.run.applyWaveEdit(m.edit), "set_waves");
}

// ---- boats and shallows, by value ids --------------------------------------------------

void MessageHandlers::worldObjectEdited(Client& c, const char* type, std::uint64_t id) {
  send(c, proto::encodeAck(type, ctx_.run.timeSeconds(), id));
  proto::Event e;
  e.kind = "world_edit";
  e.t_s = ctx_.run.timeSeconds();
  e.client = c.name;
  e.detail = std::string(type) + " id " + std::to_string(id);
  ctx_.publisher.publishEvent(e);
  ctx_.run.refreshSamples();  // a shallow moved under a vessel changes its depth now
  ctx_.publisher.worldChanged();
}

void MessageHandlers::handle(Client& c, const proto::AddBoat& m) {
  World& world = ctx_.run.mutableState().world;
  if (world.boatCount() >= kMaxBoats) {
    error(c, "type", "the world holds " + std::to_string(kMaxBoats) + " boats, the most allowed; remove one first",
          "add_boat");
    return;
  }
  BoatDef d = m.def;
  placeAt(d, m.at, ctx_.run.model().georef);
  for (std::size_t i = 0; i < m.route_at.size() && i < d.route.points.size(); ++i)
    placeAt(d.route.points[i], m.route_at[i], ctx_.run.model().georef);
  if (d.hasRoute()) {
    d.x_m = d.route.points.front().x_m;
    d.y_m = d.route.points.front().y_m;
  }
  if (const auto err = validateBoatDef(d, world.map())) {
    error(c, m.at && (err->field == "x_m" || err->field == "y_m") ? "lat_deg" : err->field, err->message, "add_boat");
    return;
  }
  BoatId id;
  try {
    id = world.addBoat(d);
  } catch (const std::invalid_argument& e) {
    error(c, "x_m", e.what(), "add_boat");
    return;
  }
  worldObjectEdited(c, "add_boat", proto::boatWireId(id));
}

void MessageHandlers::handle(Client& c, const proto::MoveBoat& m) {
  World& world = ctx_.run.mutableState().world;
  const BoatId id = proto::boatFromWireId(m.id);
  if (!world.contains(id)) {
    error(c, "id", staleBoat(m.id), "move_boat");
    return;
  }
  const Boat& b = world.boat(id);
  BoatDef d = b.def;
  d.x_m = m.x_m.value_or(b.state.x_m);
  d.y_m = m.y_m.value_or(b.state.y_m);
  placeAt(d, m.at, ctx_.run.model().georef);
  d.heading_rad = m.heading_deg ? degToRad(wrap360(*m.heading_deg)) : b.state.heading_rad;
  d.speed_mps = b.state.speed_mps;
  if (const auto err = validateBoatDef(d, world.map())) {
    error(c, err->field, err->message, "move_boat");
    return;
  }
  world.moveBoat(id, d.x_m, d.y_m, d.heading_rad);
  worldObjectEdited(c, "move_boat", m.id);
}

void MessageHandlers::handle(Client& c, const proto::RemoveBoat& m) {
  if (!ctx_.run.mutableState().world.removeBoat(proto::boatFromWireId(m.id))) {
    error(c, "id", staleBoat(m.id), "remove_boat");
    return;
  }
  worldObjectEdited(c, "remove_boat", m.id);
}

void MessageHandlers::handle(Client& c, const proto::SetBoatSpeed& m) {
  World& world = ctx_.run.mutableState().world;
  const BoatId id = proto::boatFromWireId(m.id);
  if (!world.contains(id)) {
    error(c, "id", staleBoat(m.id), "set_boat_speed");
    return;
  }
  if (world.boat(id).def.hasRoute()) {
    error(c, "id", "expected a boat without a route, found one on a route (it sails each leg at the leg's speed)",
          "set_boat_speed");
    return;
  }
  world.setBoatSpeed(id, m.speed_mps);
  worldObjectEdited(c, "set_boat_speed", m.id);
}

void MessageHandlers::handle(Client& c, const proto::AddShallow& m) {
  World& world = ctx_.run.mutableState().world;
  if (world.shallowIds().size() >= kMaxShallows) {
    error(c, "type", "the world holds " + std::to_string(kMaxShallows) + " shallows, the most allowed; remove one first",
          "add_shallow");
    return;
  }
  ShallowDef d = m.def;
  placeAt(d, m.at, ctx_.run.model().georef);
  if (const auto err = validateShallowDef(d)) {
    error(c, err->field, err->message, "add_shallow");
    return;
  }
  worldObjectEdited(c, "add_shallow", proto::shallowWireId(world.addShallow(d)));
}

void MessageHandlers::handle(Client& c, const proto::MoveShallow& m) {
  World& world = ctx_.run.mutableState().world;
  const ShallowId id = proto::shallowFromWireId(m.id);
  if (!world.contains(id)) {
    error(c, "id", staleShallow(m.id), "move_shallow");
    return;
  }
  ShallowDef d = world.shallow(id);
  if (m.x_m) d.x_m = *m.x_m;
  if (m.y_m) d.y_m = *m.y_m;
  placeAt(d, m.at, ctx_.run.model().georef);
  if (m.axis_deg) d.axis_rad = degToRad(wrap360(*m.axis_deg));
  if (const auto err = validateShallowDef(d)) {
    error(c, err->field, err->message, "move_shallow");
    return;
  }
  world.setShallow(id, d);
  worldObjectEdited(c, "move_shallow", m.id);
}

void MessageHandlers::handle(Client& c, const proto::RemoveShallow& m) {
  if (!ctx_.run.mutableState().world.removeShallow(proto::shallowFromWireId(m.id))) {
    error(c, "id", staleShallow(m.id), "remove_shallow");
    return;
  }
  worldObjectEdited(c, "remove_shallow", m.id);
}

// ---- faults started at run time ------------------------------------------------------

void MessageHandlers::handle(Client& c, const proto::InjectFault& m) {
  // the scenario loader's own reader checks the keys, so every fault kind it knows is accepted here
  std::vector<std::pair<std::string, std::string>> fields;
  bool has_start = false;
  for (const proto::FaultField& f : m.fault) {
    fields.emplace_back(f.key, f.value);
    has_start = has_start || f.key == "t_s";
  }
  const double now_s = ctx_.run.timeSeconds();
  if (!has_start) {
    fields.emplace_back("t_s", formatNumber(now_s));
  }
  FaultDef def;
  try {
    def = parseFault(ctx_.scenario, fields, "inject_fault");
  } catch (const ScenarioError& e) {
    error(c, e.keyPath(), e.message(), "inject_fault");
    return;
  }
  if (def.t_s < now_s) {
    error(c, "fault.t_s",
          "expected a start time at or after the simulated time now (" + formatNumber(now_s) + " s), found " +
              formatNumber(def.t_s) + " s; leave t_s out to start at once",
          "inject_fault");
    return;
  }
  try {
    ctx_.run.addFault(def);
  } catch (const std::invalid_argument& e) {
    error(c, "type", e.what(), "inject_fault");
    return;
  }
  std::string detail = describeFault(def) + " on vessel " + std::to_string(def.vessel) + " from t = " +
                       formatNumber(def.t_s) + " s";
  detail += std::isfinite(def.duration_s) ? " for " + formatNumber(def.duration_s) + " s" : " to the end";
  send(c, proto::encodeAck("inject_fault", now_s, std::nullopt, detail));
  proto::Event e;
  e.kind = "fault_injected";
  e.t_s = now_s;
  e.vessel = def.vessel;
  e.client = c.name;
  e.detail = detail;
  ctx_.publisher.publishEvent(e);
}

}  // namespace asvsim::service

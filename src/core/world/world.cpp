#include "asvsim/world/world.hpp"

#include <algorithm>
#include <cmath>
#include <string>

#include "asvsim/core/units.hpp"
#include "asvsim/world/validate.hpp"

namespace asvsim {

namespace {

std::string describe(const char* what, std::uint32_t index, std::uint32_t generation) {
  return std::string(what) + " id (index " + std::to_string(index) + ", generation " + std::to_string(generation) + ")";
}

}  // namespace

const char* boatConductName(BoatConduct c) {
  switch (c) {
    case BoatConduct::kPlain: return "plain";
    case BoatConduct::kColregs: return "colregs";
    case BoatConduct::kReckless: return "reckless";
  }
  return "?";
}

std::array<Vec2, 7> heptagonHull(double length_m, double width_m) {
  const double l = length_m, w = 0.5 * width_m;
  return {Vec2{0.5 * l, 0.0}, Vec2{l / 6.0, w}, Vec2{-l / 3.0, w}, Vec2{-0.5 * l, 0.8 * w},
          Vec2{-0.5 * l, -0.8 * w}, Vec2{-l / 3.0, -w}, Vec2{l / 6.0, -w}};
}

World::World(std::shared_ptr<const LandMap> map, WorldParams params) : map_(std::move(map)), params_(params) {
  if (!map_) throw std::invalid_argument("World: the map is null");
  if (!(params_.boat_cell_m > 0.0) || params_.boat_block_cells < 1) throw std::invalid_argument("World: bad boat grid parameters");
  boat_grid_ = BlockedGrid::make(map_->bounds, params_.boat_cell_m, params_.boat_block_cells);
  block_slot_.assign(static_cast<std::size_t>(boat_grid_.blocks.nx) * static_cast<std::size_t>(boat_grid_.blocks.ny), -1);
}

// ---------------------------------------------------------------- boats

void World::updateHull(BoatSlot& bs) const {
  Boat& b = bs.boat;
  if (!(bs.rotated_heading == b.state.heading_rad)) {
    const auto body = heptagonHull(b.def.length_m, b.def.width_m);
    bs.cos_h = std::cos(b.state.heading_rad);
    bs.sin_h = std::sin(b.state.heading_rad);
    // body x forward, y starboard -> NED with heading psi
    for (std::size_t i = 0; i < body.size(); ++i) {
      bs.rotated[i] = {bs.cos_h * body[i].x - bs.sin_h * body[i].y, bs.sin_h * body[i].x + bs.cos_h * body[i].y};
    }
    bs.rotated_heading = b.state.heading_rad;
  }
  b.box = Box2{};
  for (std::size_t i = 0; i < bs.rotated.size(); ++i) {
    b.hull[i] = {b.state.x_m + bs.rotated[i].x, b.state.y_m + bs.rotated[i].y};
    b.box.add(b.hull[i]);
  }
}

std::vector<std::uint32_t>& World::cellList(int ix, int iy) {
  const std::size_t b = static_cast<std::size_t>(boat_grid_.blockIndex(ix / boat_grid_.block, iy / boat_grid_.block));
  if (block_slot_[b] < 0) {
    block_slot_[b] = static_cast<std::int32_t>(blocks_.size());
    BoatBlock blk;
    blk.cells.resize(static_cast<std::size_t>(boat_grid_.block) * static_cast<std::size_t>(boat_grid_.block));
    blocks_.push_back(std::move(blk));
  }
  return blocks_[static_cast<std::size_t>(block_slot_[b])].cells[static_cast<std::size_t>(boat_grid_.localIndex(ix, iy))];
}

const std::vector<std::uint32_t>* World::cellListIfAny(int ix, int iy) const {
  const std::size_t b = static_cast<std::size_t>(boat_grid_.blockIndex(ix / boat_grid_.block, iy / boat_grid_.block));
  const std::int32_t s = block_slot_[b];
  if (s < 0) return nullptr;
  const auto& list = blocks_[static_cast<std::size_t>(s)].cells[static_cast<std::size_t>(boat_grid_.localIndex(ix, iy))];
  return list.empty() ? nullptr : &list;
}

bool World::beyondGrid(const Box2& b) const {
  const GridGeometry& g = boat_grid_.cells;
  return b.min_x < g.origin.x || b.min_y < g.origin.y || b.max_x > g.origin.x + g.nx * g.cell_m ||
         b.max_y > g.origin.y + g.ny * g.cell_m;
}

bool World::insideGrid(Vec2 p) const {
  const GridGeometry& g = boat_grid_.cells;
  return p.x >= g.origin.x && p.y >= g.origin.y && p.x <= g.origin.x + g.nx * g.cell_m && p.y <= g.origin.y + g.ny * g.cell_m;
}

void World::indexInsert(std::uint32_t slot) {
  BoatSlot& bs = boats_[slot];
  const GridGeometry& g = boat_grid_.cells;
  bs.cx0 = g.cellX(bs.boat.box.min_x);
  bs.cx1 = g.cellX(bs.boat.box.max_x);
  bs.cy0 = g.cellY(bs.boat.box.min_y);
  bs.cy1 = g.cellY(bs.boat.box.max_y);
  for (int ix = bs.cx0; ix <= bs.cx1; ++ix)
    for (int iy = bs.cy0; iy <= bs.cy1; ++iy) {
      cellList(ix, iy).push_back(slot);
      const std::size_t b = static_cast<std::size_t>(boat_grid_.blockIndex(ix / boat_grid_.block, iy / boat_grid_.block));
      ++blocks_[static_cast<std::size_t>(block_slot_[b])].count;
    }
  bs.overhang = beyondGrid(bs.boat.box);
  if (bs.overhang) overhang_.push_back(slot);
}

void World::indexRemove(std::uint32_t slot) {
  BoatSlot& bs = boats_[slot];
  for (int ix = bs.cx0; ix <= bs.cx1; ++ix)
    for (int iy = bs.cy0; iy <= bs.cy1; ++iy) {
      auto& list = cellList(ix, iy);
      const auto it = std::find(list.begin(), list.end(), slot);
      if (it != list.end()) {
        *it = list.back();
        list.pop_back();
        const std::size_t b = static_cast<std::size_t>(boat_grid_.blockIndex(ix / boat_grid_.block, iy / boat_grid_.block));
        --blocks_[static_cast<std::size_t>(block_slot_[b])].count;
      }
    }
  bs.cx1 = bs.cx0 - 1;  // listed nowhere
  if (bs.overhang) {
    overhang_.erase(std::find(overhang_.begin(), overhang_.end(), slot));
    bs.overhang = false;
  }
}

void World::reindex(std::uint32_t slot) {
  BoatSlot& bs = boats_[slot];
  const GridGeometry& g = boat_grid_.cells;
  // most steps move a boat by centimetres: its cells do not change
  if (g.cellX(bs.boat.box.min_x) == bs.cx0 && g.cellX(bs.boat.box.max_x) == bs.cx1 && g.cellY(bs.boat.box.min_y) == bs.cy0 &&
      g.cellY(bs.boat.box.max_y) == bs.cy1 && beyondGrid(bs.boat.box) == bs.overhang)
    return;
  indexRemove(slot);
  indexInsert(slot);
}

BoatId World::addBoat(const BoatDef& def) {
  // the shape the geometry needs; the scenario's ranges are checked by whoever adds (loader, world edits)
  if (const auto err = validateBoatDef(def, nullptr, DefRules::kShape))
    throw std::invalid_argument("addBoat: " + err->field + ": " + err->message);
  if (def.hasRoute()) {
    for (std::size_t i = 0; i < def.route.points.size(); ++i) {
      const RoutePoint& p = def.route.points[i];
      if (!map_->inBounds({p.x_m, p.y_m}))
        throw std::invalid_argument("addBoat: route point " + std::to_string(i) + " (" + std::to_string(p.x_m) + ", " +
                                    std::to_string(p.y_m) + ") m is off the map");
    }
  } else if (!map_->inBounds({def.x_m, def.y_m})) {
    throw std::invalid_argument("addBoat: position (" + std::to_string(def.x_m) + ", " + std::to_string(def.y_m) + ") m is off the map");
  }
  std::uint32_t slot;
  if (!free_boats_.empty()) {
    slot = free_boats_.back();
    free_boats_.pop_back();
  } else {
    slot = static_cast<std::uint32_t>(boats_.size());
    boats_.emplace_back();
  }
  BoatSlot& bs = boats_[slot];
  bs.live = true;
  bs.boat.def = def;
  bs.boat.state = BoatState{def.x_m, def.y_m, wrapTwoPi(def.heading_rad), def.speed_mps, 0.0, RouteProgress{}, ColregsBoatState{}};
  if (def.hasRoute()) {
    // at the first point, heading along the first leg at its speed
    RoutePoint& first = bs.boat.def.route.points.front();
    bs.boat.def.x_m = first.x_m;
    bs.boat.def.y_m = first.y_m;
    RoutePose pose{first.x_m, first.y_m, bs.boat.state.heading_rad, 0.0};
    followRoute(bs.boat.def.route, bs.boat.state.route, pose, 0.0);
    bs.boat.def.heading_rad = pose.heading_rad;
    bs.boat.def.speed_mps = pose.speed_mps;
    bs.boat.state = BoatState{pose.x_m, pose.y_m, pose.heading_rad, pose.speed_mps, 0.0, bs.boat.state.route, ColregsBoatState{}};
  }
  if (def.conduct == BoatConduct::kColregs) {
    ColregsBoatState& c = bs.boat.state.colregs;
    c.nominal_heading_rad = c.steer_heading_rad = bs.boat.state.heading_rad;
    c.nominal_speed_mps = c.steer_speed_mps = bs.boat.state.speed_mps;
    ++colregs_count_;
  }
  updateHull(bs);
  indexInsert(slot);
  ++boat_count_;
  return BoatId{slot, bs.generation};
}

const World::BoatSlot& World::liveSlot(BoatId id) const {
  if (!contains(id)) {
    if (id.valid() && id.index < boats_.size())
      throw std::invalid_argument("stale " + describe("boat", id.index, id.generation) + ": the slot is now at generation " +
                                  std::to_string(boats_[id.index].generation) + (boats_[id.index].live ? "" : " and empty"));
    throw std::invalid_argument("unknown " + describe("boat", id.index, id.generation));
  }
  return boats_[id.index];
}
World::BoatSlot& World::liveSlot(BoatId id) { return const_cast<BoatSlot&>(static_cast<const World*>(this)->liveSlot(id)); }

bool World::contains(BoatId id) const {
  return id.valid() && id.index < boats_.size() && boats_[id.index].live && boats_[id.index].generation == id.generation;
}

bool World::removeBoat(BoatId id) {
  if (!contains(id)) return false;
  indexRemove(id.index);
  BoatSlot& bs = boats_[id.index];
  if (bs.boat.def.conduct == BoatConduct::kColregs) --colregs_count_;
  bs.live = false;
  ++bs.generation;
  free_boats_.push_back(id.index);
  --boat_count_;
  return true;
}

const Boat& World::boat(BoatId id) const { return liveSlot(id).boat; }

void World::moveBoat(BoatId id, double x_m, double y_m, double heading_rad) {
  BoatSlot& bs = liveSlot(id);
  if (!map_->inBounds({x_m, y_m}))
    throw std::invalid_argument("moveBoat: position (" + std::to_string(x_m) + ", " + std::to_string(y_m) + ") m is off the map");
  bs.boat.state.x_m = x_m;
  bs.boat.state.y_m = y_m;
  bs.boat.state.heading_rad = wrapTwoPi(heading_rad);
  // a COLREGS boat takes the new heading as its own course and decides again at the next step
  bs.boat.state.colregs.nominal_heading_rad = bs.boat.state.heading_rad;
  bs.boat.state.colregs.decided = false;
  updateHull(bs);
  reindex(id.index);
}

void World::setBoatSpeed(BoatId id, double speed_mps) {
  BoatSlot& bs = liveSlot(id);
  if (bs.boat.def.hasRoute())
    throw std::invalid_argument("setBoatSpeed: the boat follows a route: each leg's speed is the route's");
  bs.boat.state.speed_mps = speed_mps;
  bs.boat.state.colregs.nominal_speed_mps = speed_mps;
  bs.boat.state.colregs.decided = false;
}

std::vector<BoatId> World::boatIds() const {
  std::vector<BoatId> ids;
  ids.reserve(boat_count_);
  forEachBoat([&](const Boat&, BoatId id) { ids.push_back(id); });
  return ids;
}

void World::stepStraight(BoatSlot& bs, double dt_s) const {
  BoatState& st = bs.boat.state;
  if (!(bs.rotated_heading == st.heading_rad)) updateHull(bs);
  const double c = bs.cos_h, s = bs.sin_h;
  const double step = st.speed_mps * dt_s;
  const double nx = st.x_m + c * step, ny = st.y_m + s * step;
  // bow and shoulders at the new position, on the side the boat moves toward
  // (astern: the body's x mirrored, i.e. the rotated point reflected along the heading)
  const double dir = step >= 0.0 ? 1.0 : -1.0;
  bool blocked = false;
  for (int k : {0, 1, 6}) {
    Vec2 r = bs.rotated[static_cast<std::size_t>(k)];
    if (dir < 0.0) {
      const double along = c * r.x + s * r.y;
      r = {r.x - 2.0 * along * c, r.y - 2.0 * along * s};
    }
    const Vec2 p{nx + r.x, ny + r.y};
    if (!map_->inBounds(p) || map_->isLand(p)) {
      blocked = true;
      break;
    }
  }
  if (blocked) {
    st.heading_rad = wrapTwoPi(st.heading_rad + kPi);
  } else {
    st.x_m = nx;
    st.y_m = ny;
  }
}

void World::stepRoute(BoatSlot& bs, double dt_s) {
  // the route is the boat's whole motion: no land test (the loader keeps waypoints on water)
  BoatState& st = bs.boat.state;
  RoutePose pose{st.x_m, st.y_m, st.heading_rad, st.speed_mps};
  followRoute(bs.boat.def.route, st.route, pose, dt_s);
  st.x_m = pose.x_m;
  st.y_m = pose.y_m;
  st.heading_rad = pose.heading_rad;
  st.speed_mps = pose.speed_mps;
}

namespace {

// the course and speed a COLREGS boat would sail with nothing around: its route's leg, or its own
TrackPoint nominalTrack(const Boat& b) {
  const BoatState& st = b.state;
  TrackPoint own{st.x_m, st.y_m, st.colregs.nominal_heading_rad, st.colregs.nominal_speed_mps};
  if (b.def.hasRoute()) {
    own.heading_rad = st.heading_rad;
    own.speed_mps = 0.0;
    if (!st.route.finished) {
      const RoutePoint& next = b.def.route.points[st.route.next];
      const double dx = next.x_m - st.x_m, dy = next.y_m - st.y_m;
      if (dx != 0.0 || dy != 0.0) own.heading_rad = wrapTwoPi(std::atan2(dy, dx));
      own.speed_mps = next.speed_mps;
    }
  }
  return own;
}

}  // namespace

void World::decideColregs(std::uint32_t slot, std::span<const ColregsTarget> vessels, std::vector<ColregsTarget>& scratch) {
  BoatSlot& bs = boats_[slot];
  const TrackPoint own = nominalTrack(bs.boat);
  const double range = traffic_.colregs.detection_range_m;
  scratch.assign(vessels.begin(), vessels.end());
  const Box2 around{own.x_m - range, own.y_m - range, own.x_m + range, own.y_m + range};
  forEachBoatInBox(around, [&](const Boat& b, BoatId id) {
    if (id.index != slot) scratch.push_back({id.index, {b.state.x_m, b.state.y_m, b.state.heading_rad, b.state.speed_mps}});
  });
  ColregsBoatState& c = bs.boat.state.colregs;
  const ColregsDecision d = asvsim::decideColregs(own, scratch, traffic_.colregs, c.memory);
  c.steer_heading_rad = d.heading_rad;
  c.steer_speed_mps = d.speed_mps;
  c.action = d.action;
  c.decided = true;
  c.since_decision_s = 0.0;
}

void World::stepColregs(BoatSlot& bs, double dt_s) const {
  BoatState& st = bs.boat.state;
  ColregsBoatState& c = st.colregs;
  if (c.action == ColregsAction::kNominal) {
    if (bs.boat.def.hasRoute()) {
      stepRoute(bs, dt_s);
      return;
    }
    st.heading_rad = c.nominal_heading_rad;
    st.speed_mps = c.nominal_speed_mps;
    stepStraight(bs, dt_s);
    c.nominal_heading_rad = st.heading_rad;  // turned back at land: its course is the new one
    return;
  }
  // avoiding: the decision's course and speed
  st.heading_rad = c.steer_heading_rad;
  st.speed_mps = c.steer_speed_mps;
  if (bs.boat.def.hasRoute()) {
    // off its route for a while (no land test, as on the route); it heads for its waypoint again after
    st.x_m += std::cos(st.heading_rad) * st.speed_mps * dt_s;
    st.y_m += std::sin(st.heading_rad) * st.speed_mps * dt_s;
    return;
  }
  stepStraight(bs, dt_s);
  if (st.heading_rad != c.steer_heading_rad) {
    // turned back at land while avoiding: its own course turns too, and it decides again
    c.nominal_heading_rad = wrapTwoPi(c.nominal_heading_rad + kPi);
    c.decided = false;
    c.action = ColregsAction::kNominal;
  }
}

void World::stepTraffic(const WaveState& waves, double dt_s, std::span<const ColregsTarget> vessels) {
  const bool wavy = waves.period_s > 0.0 && waves.amplitude_m != 0.0;
  if (colregs_count_ > 0) {
    // every COLREGS boat due decides on the picture before anyone moves
    std::vector<ColregsTarget> scratch;
    for (std::uint32_t slot = 0; slot < boats_.size(); ++slot) {
      BoatSlot& bs = boats_[slot];
      if (!bs.live || bs.boat.def.conduct != BoatConduct::kColregs) continue;
      ColregsBoatState& c = bs.boat.state.colregs;
      c.since_decision_s += dt_s;
      if (!c.decided || c.since_decision_s >= traffic_.decision_period_s - 1e-9) decideColregs(slot, vessels, scratch);
    }
  }
  for (std::uint32_t slot = 0; slot < boats_.size(); ++slot) {
    BoatSlot& bs = boats_[slot];
    if (!bs.live) continue;
    if (bs.boat.def.conduct == BoatConduct::kColregs) {
      stepColregs(bs, dt_s);
    } else if (bs.boat.def.hasRoute()) {
      stepRoute(bs, dt_s);
    } else {
      stepStraight(bs, dt_s);
    }
    BoatState& st = bs.boat.state;
    st.heave_m = wavy ? waveElevation(waves, st.x_m, st.y_m) : 0.0;
    updateHull(bs);
    reindex(slot);
  }
}

// ---------------------------------------------------------------- shallows

ShallowId World::addShallow(const ShallowDef& def) {
  if (const auto err = validateShallowDef(def, DefRules::kShape))
    throw std::invalid_argument("addShallow: " + err->field + ": " + err->message);
  std::uint32_t slot;
  if (!free_shallows_.empty()) {
    slot = free_shallows_.back();
    free_shallows_.pop_back();
  } else {
    slot = static_cast<std::uint32_t>(shallows_.size());
    shallows_.emplace_back();
  }
  shallows_[slot].def = def;
  shallows_[slot].live = true;
  return ShallowId{slot, shallows_[slot].generation};
}

bool World::contains(ShallowId id) const {
  return id.valid() && id.index < shallows_.size() && shallows_[id.index].live && shallows_[id.index].generation == id.generation;
}

bool World::removeShallow(ShallowId id) {
  if (!contains(id)) return false;
  shallows_[id.index].live = false;
  ++shallows_[id.index].generation;
  free_shallows_.push_back(id.index);
  return true;
}

const ShallowDef& World::shallow(ShallowId id) const {
  if (!contains(id)) throw std::invalid_argument("stale or unknown " + describe("shallow", id.index, id.generation));
  return shallows_[id.index].def;
}

void World::setShallow(ShallowId id, const ShallowDef& def) {
  if (!contains(id)) throw std::invalid_argument("stale or unknown " + describe("shallow", id.index, id.generation));
  if (const auto err = validateShallowDef(def, DefRules::kShape))
    throw std::invalid_argument("setShallow: " + err->field + ": " + err->message);
  shallows_[id.index].def = def;
}

std::vector<ShallowId> World::shallowIds() const {
  std::vector<ShallowId> ids;
  forEachShallow([&](const ShallowDef&, ShallowId id) { ids.push_back(id); });
  return ids;
}

}  // namespace asvsim

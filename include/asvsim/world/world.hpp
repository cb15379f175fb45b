#pragma once
/// \file
/// The world the vessel sails in (docs/world.md): the static map, the
/// traffic boats and the shallows. Boats and shallows are made from definition
/// structs and named by value ids that carry a generation, so an id kept
/// after its object was removed is caught:
///
///     BoatDef def;  def.length_m = 12;  def.x_m = 100;
///     BoatId id = world.addBoat(def);
///     world.moveBoat(id, 120, 0, 0.5);   // GUI drag
///     world.removeBoat(id);              // world.boat(id) now throws
///
/// World is a plain copyable value: the map is shared and immutable
/// (std::shared_ptr<const LandMap>), everything else is copied, so snapshots,
/// resets and batch runs cost a copy. Boats are indexed in a blocked uniform
/// grid (cells of cell_m, blocks of block_cells^2 cells) that is updated
/// incrementally as they move; ray queries walk it like the coast index.

#include <array>
#include <cstdint>
#include <limits>
#include <memory>
#include <stdexcept>
#include <vector>

#include <span>

#include "asvsim/environment/environment.hpp"
#include "asvsim/traffic/colregs.hpp"
#include "asvsim/world/boat_route.hpp"
#include "asvsim/world/geometry.hpp"
#include "asvsim/world/grid.hpp"
#include "asvsim/world/land_map.hpp"

namespace asvsim {

/// Id of a boat: slot index plus the generation of that slot.
struct BoatId {
  std::uint32_t index = 0xFFFFFFFFu;
  std::uint32_t generation = 0;
  bool valid() const { return index != 0xFFFFFFFFu; }
  friend bool operator==(BoatId, BoatId) = default;
};

/// Id of a shallow: slot index plus the generation of that slot.
struct ShallowId {
  std::uint32_t index = 0xFFFFFFFFu;
  std::uint32_t generation = 0;
  bool valid() const { return index != 0xFFFFFFFFu; }
  friend bool operator==(ShallowId, ShallowId) = default;
};

/// How a boat meets the vessels and boats around it (docs/traffic.md).
enum class BoatConduct : std::uint8_t {
  kPlain,    ///< the thesis's traffic: its course and speed (or its route) whatever comes
  kColregs,  ///< keeps COLREGS rules 13-17 toward every vessel and boat (traffic/colregs.hpp)
  kReckless, ///< ignores the rules: sails as a plain boat (named so in scenarios of encounters)
};
/// "plain", "colregs", "reckless".
const char* boatConductName(BoatConduct c);

/// Definition of a traffic boat: its shape (fixed) and its initial motion.
struct BoatDef {
  double length_m = 8.0;       ///< overall length [m]
  double width_m = 2.5;        ///< beam [m]
  double height_m = 1.2;       ///< freeboard: top of the hull above its waterline [m] (the laser's wall)
  double draft_m = 0.6;        ///< depth of the hull below the waterline [m] (the sonar sees it)
  double x_m = 0.0;            ///< initial position, north [m]
  double y_m = 0.0;            ///< initial position, east [m]
  double heading_rad = 0.0;    ///< initial heading from north, clockwise [rad]
  double speed_mps = 0.0;      ///< speed over ground, along the heading [m/s]
  /// Waypoints to follow (docs/world.md, "Traffic"); empty: sail straight and
  /// turn back at land (the thesis's traffic). With a route the boat starts
  /// at its first point (x_m, y_m are that point), heading for the second at
  /// that leg's speed, and the heading and speed above are the route's.
  BoatRoute route;
  BoatConduct conduct = BoatConduct::kPlain;
  bool hasRoute() const { return !route.points.empty(); }
};

/// What a COLREGS boat keeps between steps.
struct ColregsBoatState {
  ColregsMemory memory;
  double nominal_heading_rad = 0.0;  ///< a straight boat's own course (a route boat's is its leg's) [rad]
  double nominal_speed_mps = 0.0;    ///< a straight boat's own speed [m/s]
  double steer_heading_rad = 0.0;    ///< the last decision's course [rad]
  double steer_speed_mps = 0.0;      ///< the last decision's speed [m/s]
  ColregsAction action = ColregsAction::kNominal;
  double since_decision_s = 0.0;     ///< time since the last decision [s]
  bool decided = false;              ///< a decision has been taken
};

/// Motion state of a boat.
struct BoatState {
  double x_m = 0.0;          ///< north [m], written by stepTraffic / moveBoat
  double y_m = 0.0;          ///< east [m], written by stepTraffic / moveBoat
  double heading_rad = 0.0;  ///< [rad], written by stepTraffic (turns 180 deg at land and map edge) / moveBoat
  double speed_mps = 0.0;    ///< [m/s], written by setBoatSpeed
  double heave_m = 0.0;      ///< elevation of the waterline (wave elevation at the boat, up) [m], written by stepTraffic
  RouteProgress route;       ///< where a boat with a route is on it (unused without one), written by stepTraffic
  ColregsBoatState colregs;  ///< a COLREGS boat's decisions (unused otherwise), written by stepTraffic
};

/// A boat as the world holds it.
struct Boat {
  BoatDef def;                ///< as added (shape; the pose fields are the initial pose)
  BoatState state;
  std::array<Vec2, 7> hull;   ///< heptagon in the world frame, derived from def and state
  Box2 box;                   ///< bounding box of hull
  double topElevation() const { return state.heave_m + def.height_m; }
};

/// The heptagon hull (thesis 3.3.2.3: "boats have seven vertices") in the body
/// frame (x forward, y starboard): bow point (L/2, 0), shoulders (L/6, +-W/2),
/// quarters (-L/3, +-W/2), transom corners (-L/2, +-0.4 W). Convex.
std::array<Vec2, 7> heptagonHull(double length_m, double width_m);

/// A shallow: an ellipse whose top lies depth_m below the surface.
struct ShallowDef {
  double x_m = 0.0;          ///< centre, north [m]
  double y_m = 0.0;          ///< centre, east [m]
  double axis_rad = 0.0;     ///< direction of the long axis from north, clockwise [rad]
  double length_m = 20.0;    ///< long axis [m]
  double width_m = 10.0;     ///< short axis [m]
  double depth_m = 0.5;      ///< depth of its top below the surface [m]
  Ellipse ellipse() const { return {{x_m, y_m}, axis_rad, 0.5 * length_m, 0.5 * width_m}; }
};

/// Index parameters of the world.
struct WorldParams {
  double boat_cell_m = 20.0;  ///< fine cell of the boat grid [m]
  int boat_block_cells = 8;   ///< cells per block side
};

/// How the COLREGS boats decide (scenario `world.traffic`, docs/traffic.md).
struct TrafficParams {
  ColregsParams colregs;
  double decision_period_s = 1.0;  ///< a COLREGS boat decides this often [s]
};

/// Key of a vessel among a COLREGS boat's targets (a boat's key is its slot).
inline constexpr std::uint64_t vesselTargetKey(std::size_t vessel) { return (std::uint64_t{1} << 63) | vessel; }

class World {
 public:
  explicit World(std::shared_ptr<const LandMap> map, WorldParams params = {});

  const LandMap& map() const { return *map_; }
  const std::shared_ptr<const LandMap>& mapPtr() const { return map_; }

  // ---- boats
  /// Adds a boat; throws std::invalid_argument if the definition is not
  /// usable (non-positive size, position off the map).
  BoatId addBoat(const BoatDef& def);
  /// Removes a boat; false (and nothing changes) for a stale or unknown id.
  bool removeBoat(BoatId id);
  bool contains(BoatId id) const;
  /// The boat; throws std::invalid_argument for a stale or unknown id.
  const Boat& boat(BoatId id) const;
  /// Places a boat (run-time edit, GUI drag). Throws for a stale id. A boat
  /// on a route goes on from there toward the waypoint it was heading for
  /// (its heading turns to that leg's at the next step).
  void moveBoat(BoatId id, double x_m, double y_m, double heading_rad);
  /// Sets a straight boat's speed. A boat on a route sails each leg at the
  /// leg's speed: throws std::invalid_argument for one.
  void setBoatSpeed(BoatId id, double speed_mps);
  std::size_t boatCount() const { return boat_count_; }
  /// Ids of the live boats, in slot order.
  std::vector<BoatId> boatIds() const;

  // ---- shallows
  ShallowId addShallow(const ShallowDef& def);
  bool removeShallow(ShallowId id);
  bool contains(ShallowId id) const;
  const ShallowDef& shallow(ShallowId id) const;
  /// Replaces a shallow's definition (run-time edit). Throws for a stale id.
  void setShallow(ShallowId id, const ShallowDef& def);
  std::vector<ShallowId> shallowIds() const;

  // ---- queries (used by sensors and the collision test)

  /// Calls f(const Boat&, BoatId) for boats listed in the grid cells that the
  /// ray o + t d (d unit), t in [0, t_limit], crosses, walking outward. f may
  /// lower t_limit (e.g. to the nearest hit so far); the walk stops at it.
  /// A boat may be offered more than once.
  template <class F>
  void forEachBoatAlongRay(Vec2 o, Vec2 d, double& t_limit, F&& f) const;

  /// Calls f(const Boat&, BoatId) once for each boat whose box overlaps b.
  template <class F>
  void forEachBoatInBox(const Box2& b, F&& f) const;

  /// Calls f(const ShallowDef&, ShallowId) for every shallow (there are few;
  /// a linear pass with a bounding-circle test is cheaper than an index).
  template <class F>
  void forEachShallow(F&& f) const {
    for (std::uint32_t i = 0; i < shallows_.size(); ++i)
      if (shallows_[i].live) f(shallows_[i].def, ShallowId{i, shallows_[i].generation});
  }

  /// Copy-visible internals for tests and the benchmark baseline.
  template <class F>
  void forEachBoat(F&& f) const {
    for (std::uint32_t i = 0; i < boats_.size(); ++i)
      if (boats_[i].live) f(boats_[i].boat, BoatId{i, boats_[i].generation});
  }

  /// Calls f(std::uint64_t) with each number of the slot bookkeeping that the
  /// live boats and shallows do not show: the slot counts, each slot's
  /// generation and liveness (a removed slot's generation makes the next id),
  /// the free lists in order. For stateHash; the boat grid is derived from the
  /// boats and left out.
  template <class F>
  void forEachSlotNumber(F&& f) const {
    f(boats_.size());
    for (const BoatSlot& s : boats_) {
      f(s.generation);
      f(s.live ? 1u : 0u);
    }
    f(free_boats_.size());
    for (const std::uint32_t i : free_boats_) f(i);
    f(shallows_.size());
    for (const ShallowSlot& s : shallows_) {
      f(s.generation);
      f(s.live ? 1u : 0u);
    }
    f(free_shallows_.size());
    for (const std::uint32_t i : free_shallows_) f(i);
  }

  /// Moves every boat straight on for dt_s; a boat whose bow or shoulders
  /// would reach land or leave the map turns by 180 deg instead and keeps its
  /// speed (thesis 3.3.2.2). A boat with a route follows it (followRoute)
  /// instead. Then each boat's heave follows the wave elevation at its
  /// position. The traffic stage of the tick (docs/architecture.md).
  void stepTraffic(const WaveState& waves, double dt_s) { stepTraffic(waves, dt_s, {}); }
  /// The same, with the vessels the COLREGS boats also give way to or stand
  /// on for (each with vesselTargetKey). Every COLREGS boat due for a
  /// decision decides on the same picture (the boats and vessels as they
  /// were before this step), then all boats move.
  void stepTraffic(const WaveState& waves, double dt_s, std::span<const ColregsTarget> vessels);
  /// Boats with BoatConduct::kColregs.
  std::size_t colregsBoatCount() const { return colregs_count_; }
  void setTrafficParams(const TrafficParams& p) { traffic_ = p; }
  const TrafficParams& trafficParams() const { return traffic_; }

 private:
  struct BoatSlot {
    Boat boat;
    std::uint32_t generation = 0;
    bool live = false;
    int cx0 = 0, cy0 = 0, cx1 = -1, cy1 = -1;  ///< cells the boat is listed in
    bool overhang = false;                     ///< its box reaches beyond the grid: listed in overhang_ too
    // the hull rotated to the heading, kept until the heading changes (boats
    // sail straight: no trigonometry per step)
    std::array<Vec2, 7> rotated{};
    double rotated_heading = std::numeric_limits<double>::quiet_NaN();
    double cos_h = 1.0, sin_h = 0.0;
  };
  struct ShallowSlot {
    ShallowDef def;
    std::uint32_t generation = 0;
    bool live = false;
  };
  struct BoatBlock {
    std::vector<std::vector<std::uint32_t>> cells;  ///< block^2 lists of boat slots
    std::uint32_t count = 0;                        ///< entries in all cells
  };

  BoatSlot& liveSlot(BoatId id);
  const BoatSlot& liveSlot(BoatId id) const;
  void updateHull(BoatSlot& bs) const;
  void stepStraight(BoatSlot& bs, double dt_s) const;
  static void stepRoute(BoatSlot& bs, double dt_s);
  void decideColregs(std::uint32_t slot, std::span<const ColregsTarget> vessels, std::vector<ColregsTarget>& scratch);
  void stepColregs(BoatSlot& bs, double dt_s) const;
  void indexInsert(std::uint32_t slot);
  void indexRemove(std::uint32_t slot);
  void reindex(std::uint32_t slot);
  std::vector<std::uint32_t>& cellList(int ix, int iy);
  bool beyondGrid(const Box2& b) const;  ///< b reaches outside the boat grid's box
  bool insideGrid(Vec2 p) const;
  const std::vector<std::uint32_t>* cellListIfAny(int ix, int iy) const;

  std::shared_ptr<const LandMap> map_;
  WorldParams params_;
  BlockedGrid boat_grid_;
  std::vector<std::int32_t> block_slot_;  ///< per block of the boat grid: index into blocks_ or -1
  std::vector<BoatBlock> blocks_;
  std::vector<BoatSlot> boats_;
  std::vector<std::uint32_t> free_boats_;
  /// Boats whose box reaches beyond the grid's box (their cells are clamped
  /// to its edge): a ray that leaves the grid is offered them too.
  std::vector<std::uint32_t> overhang_;
  std::size_t boat_count_ = 0;
  std::size_t colregs_count_ = 0;
  TrafficParams traffic_;
  std::vector<ShallowSlot> shallows_;
  std::vector<std::uint32_t> free_shallows_;
};

template <class F>
void World::forEachBoatAlongRay(Vec2 o, Vec2 d, double& t_limit, F&& f) const {
  if (boat_count_ == 0) return;
  const double t_end = t_limit;  // f may shorten t_limit; the segment to check is the one asked for
  std::uint32_t offered[16];
  int n_offered = 0;
  boat_grid_.traverse(
      o, d, 0.0, t_limit,
      [&](int b) {
        const std::int32_t s = block_slot_[static_cast<std::size_t>(b)];
        return s >= 0 && blocks_[static_cast<std::size_t>(s)].count > 0;
      },
      [&](int ix, int iy, double te, double) {
        if (te > t_limit) return true;
        const std::vector<std::uint32_t>* list = cellListIfAny(ix, iy);
        if (list == nullptr) return false;
        for (const std::uint32_t slot : *list) {
          bool seen = false;
          for (int i = 0; i < n_offered && i < 16; ++i) seen = seen || offered[i] == slot;
          if (seen) continue;
          offered[n_offered % 16] = slot;
          ++n_offered;
          f(boats_[slot].boat, BoatId{slot, boats_[slot].generation});
        }
        return false;
      });
  // the traversal stops at the grid's edge: a ray that leaves it may still
  // cross the part of a hull that hangs over the edge
  if (!overhang_.empty() && !(insideGrid(o) && insideGrid(o + t_end * d))) {
    for (const std::uint32_t slot : overhang_) {
      bool seen = false;
      for (int i = 0; i < n_offered && i < 16; ++i) seen = seen || offered[i] == slot;
      if (!seen) f(boats_[slot].boat, BoatId{slot, boats_[slot].generation});
    }
  }
}

template <class F>
void World::forEachBoatInBox(const Box2& b, F&& f) const {
  if (boat_count_ == 0 || b.empty()) return;
  const GridGeometry& g = boat_grid_.cells;
  std::vector<std::uint32_t> seen;
  for (int ix = g.cellX(b.min_x); ix <= g.cellX(b.max_x); ++ix)
    for (int iy = g.cellY(b.min_y); iy <= g.cellY(b.max_y); ++iy) {
      const std::vector<std::uint32_t>* list = cellListIfAny(ix, iy);
      if (list == nullptr) continue;
      for (const std::uint32_t slot : *list) {
        if (std::find(seen.begin(), seen.end(), slot) != seen.end()) continue;
        seen.push_back(slot);
        const Boat& boat = boats_[slot].boat;
        if (boat.box.max_x < b.min_x || boat.box.min_x > b.max_x || boat.box.max_y < b.min_y || boat.box.min_y > b.max_y) continue;
        f(boat, BoatId{slot, boats_[slot].generation});
      }
    }
}

}  // namespace asvsim

#pragma once
/// \file
/// The one place a Snapshot is put together, for both sources: the
/// in-process worker (sim_worker.hpp) and the attach client
/// (remote_source.hpp). The builder keeps what a snapshot shows of the past
/// (each vessel's track, vessel 0's plotted history, the event list, which
/// mission legs were reported reached) with one set of limits, named below;
/// each source fills in what it alone knows (the run's clock, boats, fields,
/// sensors, mission) and the builder adds the rest in build().

#include <cstddef>
#include <cstdint>
#include <set>
#include <string>
#include <vector>

#include "asvsim/navigation/navigation_controller.hpp"
#include "snapshot.hpp"

namespace asvsim::gui {

/// A new track point once the vessel is this far from the last one [m].
inline constexpr double kTrackSpacingM = 0.5;
/// Vessel 0's plotted history: one point about every this many simulated seconds.
inline constexpr double kHistoryPeriodS = 0.25;
/// History points kept; past this the oldest half is dropped.
inline constexpr std::size_t kHistoryKept = 20000;
/// History points a snapshot carries (the newest; 10 simulated minutes).
inline constexpr std::size_t kHistoryShown = 2400;
/// Events a snapshot carries (the newest, in time order).
inline constexpr std::size_t kEventsShown = 500;
/// A waypoint's tolerance radius when the moveTo gave none and the source
/// does not know the navigation's default [m] (NavigationParams' default).
inline constexpr double kDefaultToleranceM = MoveToParams{}.tolerance_m;

/// The uniform manual value of a current or wind field at its grid points.
std::vector<Arrow> manualFieldArrows(const VectorFieldParams& p);

/// A boat as drawn: its heptagon hull placed at the pose.
BoatView boatView(BoatId id, const BoatDef& def, const BoatState& state);

/// A moveTo as drawn (not reached, not active yet).
WaypointView waypointView(const MoveTo& m, const Georef& georef, double default_tolerance_m);
/// A leg of a navigation's mission as drawn.
WaypointView waypointView(const MissionLeg& leg);

class SnapshotBuilder {
 public:
  /// Starts over: a new run (no vessels until setVessel()), or a new served
  /// run behind the same address.
  void reset();
  /// Forgets the tracks and the history (the served time went back).
  void clearTracks();

  /// Name and hull size of vessel `v` (vessels up to v are added).
  void setVessel(std::size_t v, std::string name, double length_m, double beam_m);
  void setVesselName(std::size_t v, std::string name);
  std::size_t vessels() const { return vessels_.size(); }
  /// The latest sample of vessel `v` (the one a snapshot shows).
  void setSample(std::size_t v, const Sample& s);
  const Sample& sample(std::size_t v) const { return vessels_[v].sample; }
  /// A position of vessel `v`: a track point when it moved kTrackSpacingM.
  void addPosition(std::size_t v, double x_m, double y_m);
  /// True when vessel 0's history takes a point at `t_s` (addHistory).
  bool historyDue(double t_s) const { return t_s + 1e-9 >= next_history_s_; }
  /// A point of vessel 0's history, when due.
  void addHistory(const Sample& s);

  /// A run event; the list stays in time order (an event at the same time
  /// as others goes after them) and keeps the newest kEventsShown.
  void addEvent(SimEvent e);
  /// Leg `index` of vessel 0's mission was reached: its event, once per leg.
  void legReached(std::size_t index, double t_s, const PointNed& wp2);
  /// A new navigation took vessel 0 over: its legs count from 0 again.
  void forgetReachedLegs() { legs_reached_.clear(); }

  /// The snapshot: `s` as the source filled it (clock, world, fields,
  /// sensors, waypoints), with the serial, vessels, events and history added.
  SnapshotPtr build(Snapshot s);
  std::uint64_t serial() const { return serial_; }

 private:
  struct Vessel {
    std::string name;
    double length_m = 2.0, beam_m = 1.0;
    Sample sample;
    std::vector<Vec2> track;
  };
  void grow(std::size_t v);

  std::vector<Vessel> vessels_;
  std::vector<HistoryPoint> history_;
  double next_history_s_ = 0.0;
  std::vector<SimEvent> events_;
  std::set<std::size_t> legs_reached_;
  std::uint64_t serial_ = 0;
};

}  // namespace asvsim::gui

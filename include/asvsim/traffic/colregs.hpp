#pragma once
/// \file
/// What a traffic boat that keeps the COLREGS (rules 13-17) does about the
/// vessels and boats around it (issue 17 item 1; docs/traffic.md): for each
/// target inside its detection range it takes the situation the encounter
/// metrics would (classifyEncounter, at first detection, kept until the
/// target is out of range), judges the risk of collision on its own nominal
/// course, and
///
/// - gives way (head-on, crossing with the other on its starboard side,
///   overtaking): alters course to starboard by at least `alteration_deg`,
///   more in 5 deg steps up to `max_alteration_deg`, to the first heading on
///   which every target at risk passes at `risk_cpa_m` or more; if none does,
///   it takes the largest alteration and slows to `slow_factor` of its speed;
/// - stands on (crossing with the other on its port side, being overtaken):
///   holds course and speed, unless a target at risk comes within
///   `last_moment_range_m` (rule 17(b)): then it alters to starboard as a
///   give-way boat would (rule 17(c): not to port);
/// - goes back to its nominal course once that course has no target at risk.
///
///     ColregsMemory memory;
///     const ColregsDecision d = decideColregs(own, targets, params, memory);
///
/// Pure and Qt-free; the caller moves the boat (the world's traffic stage).

#include <cstdint>
#include <span>
#include <vector>

#include "asvsim/encounters/encounters.hpp"

namespace asvsim {

/// The thresholds of a COLREGS boat (scenario `world.traffic`, docs/scenarios.md).
struct ColregsParams {
  double detection_range_m = 200.0;    ///< looks at targets inside this range [m]
  double risk_cpa_m = 50.0;            ///< risk of collision: predicted CPA below this [m]
  double alteration_deg = 30.0;        ///< smallest alteration to starboard [deg] (rule 8(b): readily apparent)
  double max_alteration_deg = 90.0;    ///< largest alteration [deg]
  double last_moment_range_m = 50.0;   ///< a stand-on boat acts on its own inside this range [m] (rule 17(b))
  double slow_factor = 0.5;            ///< speed factor when no alteration clears every target (rule 8(e))
  double head_on_course_deg = 6.0;     ///< head-on tolerances: the encounter metrics' (EncounterParams)
  double head_on_bearing_deg = 10.0;
};

/// A target as the boat sees it: its track point and a key that names it
/// from one decision to the next (a boat's slot, a vessel's index).
struct ColregsTarget {
  std::uint64_t key = 0;
  TrackPoint point;
};

/// The situations the boat has classified, one per target in range.
struct ColregsMemory {
  struct Entry {
    std::uint64_t key = 0;
    EncounterClass kind = EncounterClass::kCrossingGiveWay;  ///< from the boat's side, at first detection
  };
  std::vector<Entry> entries;
};

enum class ColregsAction {
  kNominal,   ///< no target at risk: the nominal course and speed
  kGiveWay,   ///< altered to starboard (maybe slowed) as the give-way vessel (rules 13-16)
  kLastMoment ///< stand-on, altered to starboard inside last_moment_range_m (rule 17(b))
};

struct ColregsDecision {
  double heading_rad = 0.0;  ///< to steer [rad]
  double speed_mps = 0.0;    ///< to sail [m/s]
  ColregsAction action = ColregsAction::kNominal;
};

/// The course and speed for a boat whose nominal track point (where it is,
/// the course and speed it would sail) is `own`, among `targets`. Updates
/// `memory` (situations classified on first detection, forgotten beyond
/// 1.1 x detection_range_m, as the encounter metrics do).
ColregsDecision decideColregs(const TrackPoint& own, std::span<const ColregsTarget> targets, const ColregsParams& params,
                              ColregsMemory& memory);

}  // namespace asvsim

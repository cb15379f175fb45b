#pragma once
/// \file
/// How much a scenario may hold: the one table of its limits (docs/scenarios.md,
/// "Limits"). The loader checks them while it reads, before a tree of the
/// file is built or any output is created: the file's size before it is
/// parsed, the nesting, the number of YAML nodes and each list's length as the
/// parser meets them. A limit broken is a located ScenarioError
/// ("file:line:col: world.boats: 12000 boats, at most 10000").
///
/// The same constants bound what a run may grow to at run time: the service's
/// add_boat / add_shallow (sim/world_edit.hpp) and injected faults (the runner).

#include <cstddef>
#include <cstdint>
#include <string_view>

#include "asvsim/world/boat_route.hpp"

namespace asvsim {

// the text
inline constexpr std::uint64_t kMaxScenarioFileBytes = std::uint64_t{8} << 20;  ///< 8 MiB, checked before parsing
inline constexpr std::size_t kMaxYamlDepth = 32;          ///< maps and lists nested in one another
inline constexpr std::size_t kMaxYamlNodes = 1'000'000;   ///< scalars, maps and lists of a file (~0.5 GB parsed)
inline constexpr std::size_t kMaxListItems = 10'000;      ///< any list the table below does not name

// the lists of the schema
/// Vessels: each has its own time-series file, open for the whole run, so
/// this keeps a run (and the service, with its clients) well inside the
/// default 1024 file descriptors (`ulimit -n`), and the time series' 4 MiB
/// mapped chunk per vessel at 400 MiB.
inline constexpr std::size_t kMaxVessels = 100;
inline constexpr std::size_t kMaxBoats = 10'000;           ///< world.boats, and what add_boat may bring the world to
inline constexpr std::size_t kMaxShallows = 1'000;         ///< world.shallows, and what add_shallow may bring it to
/// faults: the scenario's list, and with the ones a service client injects
/// at run time (each is checked every physics step)
inline constexpr std::size_t kMaxFaults = 1'000;
inline constexpr std::size_t kMaxMissionLegs = 1'000;      ///< a vessel's control.mission (moveTo entries)
inline constexpr std::size_t kMaxScheduleEntries = 10'000; ///< a vessel's control.schedule

// the map file a scenario names (world.map)
inline constexpr std::uint64_t kMaxMapFileBytes = std::uint64_t{32} << 20;  ///< a .geojson/.json or .png, 32 MiB
inline constexpr std::uint64_t kMaxWorldFileBytes = 4096;    ///< the .pgw beside a .png (six numbers)
inline constexpr std::size_t kMaxMapPoints = 1'000'000;      ///< positions of all the polygons of a GeoJSON map
inline constexpr std::uint64_t kMaxMapPixels = 100'000'000;  ///< width x height of a .png map

/// A list of the schema and its limit; `path` has `*` for a list index.
struct ListLimit {
  std::string_view path;
  std::size_t max;
  std::string_view items;  ///< what the list holds, for messages ("boats")
};

inline constexpr ListLimit kListLimits[] = {
    {"vessels", kMaxVessels, "vessels"},
    {"world.boats", kMaxBoats, "boats"},
    {"world.boats.*.route.points", kMaxRoutePoints, "route points"},
    {"world.shallows", kMaxShallows, "shallows"},
    {"faults", kMaxFaults, "faults"},
    {"vessel.control.mission", kMaxMissionLegs, "mission legs"},
    {"vessels.*.control.mission", kMaxMissionLegs, "mission legs"},
    {"vessel.control.schedule", kMaxScheduleEntries, "schedule entries"},
    {"vessels.*.control.schedule", kMaxScheduleEntries, "schedule entries"},
};

}  // namespace asvsim

#include "asvsim/scenario/scenario.hpp"

#include <array>
#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <map>
#include <memory>
#include <mutex>
#include <set>
#include <span>
#include <sstream>
#include <string_view>

#include <yaml-cpp/eventhandler.h>
#include <yaml-cpp/parser.h>

#include "asvsim/core/data_dir.hpp"
#include "asvsim/core/units.hpp"
#include "asvsim/environment/limits.hpp"
#include "asvsim/world/validate.hpp"
#include "scenario/yaml_reader.hpp"

// The scenario schema (docs/scenarios.md documents every key). Units are in
// the key names and converted to SI here, once (docs/architecture.md, "Frames and units").

namespace asvsim {

namespace {

std::string composeMessage(const std::string& file, int line, int column, const std::string& key_path,
                           const std::string& message) {
  std::string s = file;
  if (line > 0) {
    s += ":" + std::to_string(line);
    if (column > 0) s += ":" + std::to_string(column);
  }
  s += ": ";
  if (!key_path.empty()) s += key_path + ": ";
  return s + message;
}

}  // namespace

ScenarioError::ScenarioError(std::string file, int line, int column, std::string key_path, std::string message)
    : std::runtime_error(composeMessage(file, line, column, key_path, message)),
      file_(std::move(file)),
      line_(line),
      column_(column),
      key_path_(std::move(key_path)),
      message_(std::move(message)) {}

namespace {

using scenario_detail::Context;
using scenario_detail::describe;
using scenario_detail::formatNumber;
using scenario_detail::MapView;
using scenario_detail::Override;
using scenario_detail::Range;

constexpr double kMaxDurationS = 1e7;
constexpr double kMaxControlPeriodS = 10.0;
// shared with the run-time world edits (environment/limits.hpp, world/validate.hpp)
constexpr double kMaxCurrentKn = kMaxCurrentSpeedKn;
constexpr double kMaxWindKn = kMaxWindSpeedKn;
constexpr double kMaxAutopilotSpeedMps = 10.0;
constexpr int kMaxFieldArrows = 200;  // per side

// ---------------------------------------------------------------------------
// model coefficients: one row per field of the model's params struct

template <class P>
struct CoefficientRow {
  std::string_view name;  ///< the struct field's name, also the scenario key
  double P::*member;
  std::string_view unit;
  Range range;
};

constexpr std::array<CoefficientRow<SurgeYawParams>, 12> kSurgeYawCoefficients{{
    {"mass_kg", &SurgeYawParams::mass_kg, "kg", Range::positive()},
    {"Xu", &SurgeYawParams::Xu, "N s/m", Range::any()},
    {"Xuu", &SurgeYawParams::Xuu, "N s^2/m^2", Range::any()},
    {"Xuuu", &SurgeYawParams::Xuuu, "N s^3/m^3", Range::any()},
    {"Xuuuu", &SurgeYawParams::Xuuuu, "N s^4/m^4", Range::any()},
    {"Knn", &SurgeYawParams::Knn, "N/rpm^2", Range::any()},
    {"Xu2d2", &SurgeYawParams::Xu2d2, "N s^2/(m^2 rad^2)", Range::any()},
    {"Iz", &SurgeYawParams::Iz, "kg m^2", Range::positive()},
    {"Krr", &SurgeYawParams::Krr, "N m s/rad", Range::any()},
    {"Kr", &SurgeYawParams::Kr, "N m s^2/rad^2", Range::any()},
    {"Kud", &SurgeYawParams::Kud, "N m s/(m rad)", Range::any()},
    {"Kdiff", &SurgeYawParams::Kdiff, "N m/rpm^2", Range::any()},
}};

// to add a field of Fossen3DofParams to scenarios, add its row here
constexpr std::array<CoefficientRow<Fossen3DofParams>, 19> kFossen3DofCoefficients{{
    {"mass_kg", &Fossen3DofParams::mass_kg, "kg", Range::positive()},
    {"xg_m", &Fossen3DofParams::xg_m, "m", Range::any()},
    {"Iz_kgm2", &Fossen3DofParams::Iz_kgm2, "kg m^2", Range::positive()},
    {"Xudot", &Fossen3DofParams::Xudot, "kg", Range::nonNegative()},
    {"Yvdot", &Fossen3DofParams::Yvdot, "kg", Range::nonNegative()},
    {"Nrdot", &Fossen3DofParams::Nrdot, "kg m^2", Range::nonNegative()},
    {"Xu", &Fossen3DofParams::Xu, "N s/m", Range::nonNegative()},
    {"Yv", &Fossen3DofParams::Yv, "N s/m", Range::nonNegative()},
    {"Nr", &Fossen3DofParams::Nr, "N m s", Range::nonNegative()},
    {"Nrr", &Fossen3DofParams::Nrr, "N m s^2", Range::nonNegative()},
    {"length_m", &Fossen3DofParams::length_m, "m", Range::positive()},
    {"draft_m", &Fossen3DofParams::draft_m, "m", Range::positive()},
    {"Cd_2d", &Fossen3DofParams::Cd_2d, "-", Range::nonNegative()},
    {"rho_kgm3", &Fossen3DofParams::rho_kgm3, "kg/m^3", Range::positive()},
    {"k_pos", &Fossen3DofParams::k_pos, "N s^2", Range::nonNegative()},
    {"k_neg", &Fossen3DofParams::k_neg, "N s^2", Range::nonNegative()},
    {"prop_y_m", &Fossen3DofParams::prop_y_m, "m", Range::nonNegative()},
    {"Yd", &Fossen3DofParams::Yd, "N s^2/(m^2 rad)", Range::any()},
    {"Nd", &Fossen3DofParams::Nd, "N s^2/(m rad)", Range::any()},
}};

template <class P, std::size_t N>
void readCoefficients(const MapView& m, const std::array<CoefficientRow<P>, N>& rows, std::string_view model,
                      P& params) {
  std::vector<std::string_view> names;
  for (const auto& row : rows) names.push_back(row.name);
  m.allow(names, "for model " + std::string(model));
  for (const auto& row : rows) params.*row.member = m.number(row.name, params.*row.member, row.range, row.unit);
}

// ---------------------------------------------------------------------------
// small shared pieces

/// An angle in degrees, any finite value, wrapped to [0, 2 pi).
std::optional<double> optionalAngle(const MapView& m, std::string_view key) {
  const auto deg = m.optionalNumber(key, Range::any());
  if (!deg) return std::nullopt;
  return degToRad(wrap360(*deg));
}

/// `toward_deg` or `from_deg` (not both) -> direction of travel [rad].
double readToward(const MapView& m) {
  if (m.has("toward_deg") && m.has("from_deg")) {
    m.fail("from_deg", "expected either toward_deg or from_deg, found both");
  }
  if (const auto from = optionalAngle(m, "from_deg")) return wrapTwoPi(*from + kPi);
  return optionalAngle(m, "toward_deg").value_or(0.0);
}

/// A list under `key`; absent -> an empty list.
std::vector<YAML::Node> readList(const MapView& m, std::string_view key, bool non_empty) {
  if (!m.has(key)) return {};
  const YAML::Node node = m.value(key);
  if (!node.IsSequence()) m.fail(key, "expected a list, found " + describe(node));
  if (non_empty && node.size() == 0) m.fail(key, "expected a non-empty list, found an empty list");
  std::vector<YAML::Node> items;
  for (const auto& item : node) items.push_back(item);
  return items;
}

// ---------------------------------------------------------------------------
// world: map, boats, shallows

/// A position {x_m, y_m} or {lat_deg, lon_deg} in the map `m` (not both), in the world frame.
PointNed readPosition(const MapView& m, const Georef& georef, const std::string& what) {
  const bool geo = m.has("lat_deg") || m.has("lon_deg");
  if (geo && (m.has("x_m") || m.has("y_m"))) {
    m.fail(m.has("lat_deg") ? "lat_deg" : "lon_deg", "expected either x_m/y_m or lat_deg/lon_deg, found both");
  }
  if (geo) {
    return georef.toNed({m.requiredNumber("lat_deg", Range::closed(-90.0, 90.0), "with lon_deg"),
                         m.requiredNumber("lon_deg", Range::closed(-180.0, 180.0), "with lat_deg")});
  }
  return {m.requiredNumber("x_m", Range::closed(-kMaxPositionM, kMaxPositionM), "(the " + what + "'s position, or lat_deg/lon_deg)"),
          m.requiredNumber("y_m", Range::closed(-kMaxPositionM, kMaxPositionM), "(the " + what + "'s position, or lat_deg/lon_deg)")};
}

std::filesystem::path resolveMapFile(const Context& ctx, const std::string& given) {
  const std::filesystem::path p(given);
  if (p.is_absolute()) return p;
  // relative to the scenario file first, then to the working directory
  const std::filesystem::path beside = std::filesystem::path(ctx.source()).parent_path() / p;
  std::error_code ec;
  if (std::filesystem::exists(beside, ec)) return beside;
  return p;
}

// maps are immutable once loaded: a process that loads many scenarios (a batch
// campaign) shares each map instead of building its index again for every run
std::shared_ptr<const LandMap> loadMapShared(const std::filesystem::path& file, const MapOptions& opt) {
  static std::mutex mutex;
  static std::map<std::string, std::weak_ptr<const LandMap>> cache;
  std::error_code ec;
  const std::filesystem::path canonical = std::filesystem::weakly_canonical(file, ec);
  char key_opts[160];
  std::snprintf(key_opts, sizeof key_opts, "|%.17g|%.17g|%.17g|%.17g|%.17g|%d|%d", opt.origin ? opt.origin->lat_deg : 1e9,
                opt.origin ? opt.origin->lon_deg : 1e9, opt.coast_height_m, opt.uniform_depth_m, opt.cell_m,
                opt.block_cells, opt.land_below);
  const std::string key = (ec ? file : canonical).string() + key_opts;
  const auto mtime = std::filesystem::last_write_time(file, ec);
  const std::string full_key = key + "|" + std::to_string(ec ? 0 : mtime.time_since_epoch().count());
  std::lock_guard<std::mutex> lock(mutex);
  if (auto it = cache.find(full_key); it != cache.end()) {
    if (auto map = it->second.lock()) return map;
  }
  auto map = std::make_shared<const LandMap>(loadMap(file, opt));
  cache[full_key] = map;
  return map;
}

void rejectLand(const MapView& m, const LandMap& map, const PointNed& p, const std::string& key, const std::string& what) {
  if (map.isLand({p.x_m, p.y_m})) {
    m.fail(key, "expected " + what + " on water, found a point on land of the map (x " + formatNumber(p.x_m) +
                    " m, y " + formatNumber(p.y_m) + " m)");
  }
}

// a row of the boat or shallow table as the reader's range
template <class Def>
Range limitRange(const DefLimit<Def>& l) {
  return l.lo_open ? Range::openClosed(l.lo, l.hi) : Range::closed(l.lo, l.hi);
}

WorldConfig readWorld(const MapView& m, const Context& ctx, const LatLon& origin) {
  m.allow({"map", "coast_height_m", "depth_m", "boats", "shallows"});
  WorldConfig w;
  MapOptions opt;
  opt.origin = origin;
  opt.coast_height_m = m.number("coast_height_m", opt.coast_height_m, Range::closed(0.0, 1000.0));
  opt.uniform_depth_m = m.number("depth_m", opt.uniform_depth_m, Range::openClosed(0.0, 11000.0));
  w.map_source = m.string("map", w.map_source);
  const Georef georef(origin);
  if (w.map_source == "none") {
    LandMap open = makeMapFromRings({}, Box2{-20000.0, -20000.0, 20000.0, 20000.0}, opt, georef);
    open.source = "none (open sea)";
    w.map = std::make_shared<const LandMap>(std::move(open));
  } else {
    const std::filesystem::path file = w.map_source == "livorno" ? livornoMapPath() : resolveMapFile(ctx, w.map_source);
    try {
      w.map = loadMapShared(file, opt);
    } catch (const std::exception& e) {
      if (m.has("map")) m.fail("map", std::string("expected livorno, none or a readable map file, found an error: ") + e.what());
      m.failHere(std::string("the default map (livorno) could not be loaded: ") + e.what());
    }
  }

  const std::vector<YAML::Node> boats = readList(m, "boats", false);
  for (std::size_t i = 0; i < boats.size(); ++i) {
    const MapView b(ctx, boats[i], scenario_detail::joinPath(m.path("boats"), i));
    b.allow({"x_m", "y_m", "lat_deg", "lon_deg", "heading_deg", "speed_mps", "length_m", "width_m", "height_m",
             "draft_m"});
    BoatDef d;
    const PointNed p = readPosition(b, georef, "boat");
    d.x_m = p.x_m;
    d.y_m = p.y_m;
    d.heading_rad = optionalAngle(b, "heading_deg").value_or(0.0);
    // the ranges of the one boat table (world/validate.hpp), read here so a bad value is located in the file
    for (const DefLimit<BoatDef>& l : kBoatLimits)
      if (l.value != &BoatDef::x_m && l.value != &BoatDef::y_m) d.*l.value = b.number(l.field, d.*l.value, limitRange(l));
    if (const auto err = validateBoatDef(d, w.map.get()))
      b.fail(err->field == "x_m" && !b.has("x_m") ? "lat_deg" : err->field, err->message);
    w.boats.push_back(d);
  }

  const std::vector<YAML::Node> shallows = readList(m, "shallows", false);
  for (std::size_t i = 0; i < shallows.size(); ++i) {
    const MapView sh(ctx, shallows[i], scenario_detail::joinPath(m.path("shallows"), i));
    sh.allow({"x_m", "y_m", "lat_deg", "lon_deg", "axis_deg", "length_m", "width_m", "depth_m"});
    ShallowDef d;
    const PointNed p = readPosition(sh, georef, "shallow");
    d.x_m = p.x_m;
    d.y_m = p.y_m;
    d.axis_rad = optionalAngle(sh, "axis_deg").value_or(0.0);
    for (const DefLimit<ShallowDef>& l : kShallowLimits)
      if (l.value != &ShallowDef::x_m && l.value != &ShallowDef::y_m) d.*l.value = sh.number(l.field, d.*l.value, limitRange(l));
    if (const auto err = validateShallowDef(d)) sh.fail(err->field, err->message);
    w.shallows.push_back(d);
  }
  return w;
}

// ---------------------------------------------------------------------------
// sensors

SensorSuiteParams readSensors(const MapView& m) {
  m.allow({"laser", "sonar", "gps", "compass", "depth"});
  SensorSuiteParams s;
  if (m.has("laser")) {
    const MapView l = m.map("laser");
    l.allow({"preset", "max_range_m", "rate_hz", "mount_x_m", "mount_y_m", "mount_height_m", "range_noise_std_m"});
    LaserParams p = l.choice("preset", std::string("utm30lx"), {{"utm30lx", std::string("utm30lx")}, {"seed", std::string("seed")}}) == "seed"
                        ? seedLaser()
                        : hokuyoUtm30lx();
    p.max_range_m = l.number("max_range_m", p.max_range_m, Range::openClosed(0.0, 1000.0));
    p.rate_hz = l.number("rate_hz", p.rate_hz, Range::openClosed(0.0, 1000.0));
    p.mount_x_m = l.number("mount_x_m", p.mount_x_m, Range::closed(-100.0, 100.0));
    p.mount_y_m = l.number("mount_y_m", p.mount_y_m, Range::closed(-100.0, 100.0));
    p.mount_height_m = l.number("mount_height_m", p.mount_height_m, Range::closed(0.0, 100.0));
    p.range_noise_std_m = l.number("range_noise_std_m", p.range_noise_std_m, Range::closed(0.0, 10.0));
    s.laser = p;
  }
  if (m.has("sonar")) {
    const MapView so = m.map("sonar");
    so.allow({"sector_deg", "scanlines", "bins", "range_slow_m", "range_fast_m", "speed_threshold_mps", "sound_speed_mps"});
    SonarParams p;
    if (const auto deg = so.optionalNumber("sector_deg", Range::openClosed(0.0, 360.0))) p.sector_rad = degToRad(*deg);
    p.scanlines = so.integer("scanlines", p.scanlines, 1, 10000);
    p.bins = so.integer("bins", p.bins, 1, 10000);
    p.range_slow_m = so.number("range_slow_m", p.range_slow_m, Range::openClosed(0.0, 1000.0));
    p.range_fast_m = so.number("range_fast_m", p.range_fast_m, Range::openClosed(0.0, 1000.0));
    p.speed_threshold_mps = so.number("speed_threshold_mps", p.speed_threshold_mps, Range::nonNegative());
    p.sound_speed_mps = so.number("sound_speed_mps", p.sound_speed_mps, Range::closed(1000.0, 2000.0));
    s.sonar = p;
  }
  if (m.has("gps")) {
    const MapView g = m.map("gps");
    g.allow({"rate_hz", "position_std_m", "sog_std_mps", "cog_std_deg"});
    GpsParams p;
    p.rate_hz = g.number("rate_hz", p.rate_hz, Range::openClosed(0.0, 1000.0));
    p.position_std_m = g.number("position_std_m", p.position_std_m, Range::closed(0.0, 1000.0));
    p.sog_std_mps = g.number("sog_std_mps", p.sog_std_mps, Range::closed(0.0, 100.0));
    if (const auto d = g.optionalNumber("cog_std_deg", Range::closed(0.0, 180.0))) p.cog_std_rad = degToRad(*d);
    s.gps = p;
  }
  if (m.has("compass")) {
    const MapView c = m.map("compass");
    c.allow({"rate_hz", "heading_std_deg"});
    CompassParams p;
    p.rate_hz = c.number("rate_hz", p.rate_hz, Range::openClosed(0.0, 1000.0));
    if (const auto d = c.optionalNumber("heading_std_deg", Range::closed(0.0, 180.0))) p.heading_std_rad = degToRad(*d);
    s.compass = p;
  }
  if (m.has("depth")) {
    const MapView d = m.map("depth");
    d.allow({"rate_hz", "transducer_depth_m", "std_m", "max_depth_m"});
    DepthSounderParams p;
    p.rate_hz = d.number("rate_hz", p.rate_hz, Range::openClosed(0.0, 1000.0));
    p.transducer_depth_m = d.number("transducer_depth_m", p.transducer_depth_m, Range::closed(0.0, 100.0));
    p.std_m = d.number("std_m", p.std_m, Range::closed(0.0, 100.0));
    p.max_depth_m = d.number("max_depth_m", p.max_depth_m, Range::openClosed(0.0, 11000.0));
    s.depth = p;
  }
  return s;
}

// ---------------------------------------------------------------------------
// vessel

enum class Model { kSurgeYaw, kFossen3Dof };

ActuatorParams presetActuators(Model model) {
  ActuatorParams a;  // hydronet: the struct's defaults
  if (model == Model::kFossen3Dof) {
    // otter: propeller limits and lag after Fossen's otter.py (T_n = 0.1 s)
    a.rpm_max = kOtterRpmMax;
    a.rpm_min = kOtterRpmMin;
    a.rudder_max_rad = degToRad(30.0);
    a.dynamic = true;
    a.rpm_time_constant_s = 0.1;
  }
  return a;
}

HullParams presetHull(Model model) {
  if (model == Model::kFossen3Dof) {
    // otter.py: L = 2.0 m, B = 1.08 m; draft T = (m + mp) / rho / (2 Cb B_pont L)
    // = 80 / 1026 / (2 * 0.4 * 0.25 * 2.0) = 0.195 m with the 25 kg payload
    return {2.0, 1.08, 0.195};
  }
  // hydronet: the thesis's 1.991 m x 1.164 m catamaran (thesis 2.1)
  return {1.991, 1.164, 0.3};
}

ActuatorParams readActuators(const MapView& m, Model model) {
  m.allow({"rpm_max", "rpm_min", "rudder_max_deg", "dynamic_motors", "rpm_time_constant_s", "rudder_rate_dps"});
  ActuatorParams a = presetActuators(model);
  a.rpm_max = m.number("rpm_max", a.rpm_max, Range::openClosed(0.0, 1e5));
  a.rpm_min = m.number("rpm_min", a.rpm_min, Range::closed(-1e5, 0.0));
  if (const auto deg = m.optionalNumber("rudder_max_deg", Range::closed(0.0, 90.0))) {
    a.rudder_max_rad = degToRad(*deg);
  }
  a.dynamic = m.boolean("dynamic_motors", a.dynamic);
  a.rpm_time_constant_s = m.number("rpm_time_constant_s", a.rpm_time_constant_s, Range::openClosed(0.0, 100.0));
  if (const auto dps = m.optionalNumber("rudder_rate_dps", Range::openClosed(0.0, 1000.0))) {
    a.rudder_rate_radps = degToRad(*dps);
  }
  return a;
}

FlowmeterParams readFlowmeter(const MapView& m) {
  m.allow({"distance_per_reading_m", "min_interval_s", "max_interval_s"});
  FlowmeterParams f;
  f.distance_per_reading_m = m.number("distance_per_reading_m", f.distance_per_reading_m, Range::openClosed(0.0, 1000.0));
  f.min_interval_s = m.number("min_interval_s", f.min_interval_s, Range::openClosed(0.0, 3600.0));
  f.max_interval_s = m.number("max_interval_s", f.max_interval_s, Range::openClosed(0.0, 3600.0));
  if (f.max_interval_s < f.min_interval_s) {
    const std::string key = m.has("max_interval_s") ? "max_interval_s" : "min_interval_s";
    m.fail(key, "expected min_interval_s <= max_interval_s, found " + formatNumber(f.min_interval_s) + " > " +
                    formatNumber(f.max_interval_s));
  }
  return f;
}

HullParams readHull(const MapView& m, Model model) {
  m.allow({"length_m", "beam_m", "draft_m"});
  HullParams h = presetHull(model);
  h.length_m = m.number("length_m", h.length_m, Range::openClosed(0.0, 500.0));
  h.beam_m = m.number("beam_m", h.beam_m, Range::openClosed(0.0, 200.0));
  h.draft_m = m.number("draft_m", h.draft_m, Range::openClosed(0.0, 50.0));
  return h;
}

InitialPose readInitial(const MapView& m, const Georef& georef) {
  m.allow({"x_m", "y_m", "lat_deg", "lon_deg", "heading_deg", "speed_mps"});
  InitialPose p;
  const bool ned = m.has("x_m") || m.has("y_m");
  const bool geo = m.has("lat_deg") || m.has("lon_deg");
  if (ned && geo) {
    m.fail(m.has("lat_deg") ? "lat_deg" : "lon_deg", "expected either x_m/y_m or lat_deg/lon_deg, found both");
  }
  if (geo) {
    const double lat = m.requiredNumber("lat_deg", Range::closed(-90.0, 90.0), "with lon_deg");
    const double lon = m.requiredNumber("lon_deg", Range::closed(-180.0, 180.0), "with lat_deg");
    const PointNed q = georef.toNed({lat, lon});
    p.x_m = q.x_m;
    p.y_m = q.y_m;
  } else {
    p.x_m = m.number("x_m", 0.0, Range::closed(-1e7, 1e7));
    p.y_m = m.number("y_m", 0.0, Range::closed(-1e7, 1e7));
  }
  p.heading_rad = optionalAngle(m, "heading_deg").value_or(0.0);
  p.u_mps = m.number("speed_mps", 0.0, Range::closed(-10.0, 10.0));
  return p;
}

// the fields of each control mode, for the mode map and its schedule entries
const std::vector<std::string_view> kDirectFields{"rudder_deg", "nL_rpm", "nR_rpm"};
const std::vector<std::string_view> kAutopilotFields{"heading_deg", "speed_mps", "speed_reference"};

std::vector<std::string_view> withKeys(std::vector<std::string_view> front, const std::vector<std::string_view>& fields,
                                       std::vector<std::string_view> back = {}) {
  front.insert(front.end(), fields.begin(), fields.end());
  front.insert(front.end(), back.begin(), back.end());
  return front;
}

/// The direct-mode fields in `m`, each absent one keeping its value in `prev`.
ActuatorCommand readCommand(const MapView& m, const ActuatorParams& a, ActuatorCommand prev) {
  // rounded so that 30 deg reads back as 30, not 29.999999999999996
  const double rudder_max_deg = std::round(radToDeg(a.rudder_max_rad) * 1e9) / 1e9;
  if (const auto deg = m.optionalNumber("rudder_deg", Range::closed(-rudder_max_deg, rudder_max_deg))) {
    prev.rudder_rad = degToRad(*deg);
  }
  const Range rpm = Range::closed(a.rpm_min, a.rpm_max);
  prev.nL_rpm = m.number("nL_rpm", prev.nL_rpm, rpm);
  prev.nR_rpm = m.number("nR_rpm", prev.nR_rpm, rpm);
  return prev;
}

/// The autopilot fields in `m`, each absent one keeping its value in `prev`.
AutopilotSetpoint readSetpoint(const MapView& m, AutopilotSetpoint prev) {
  prev.heading_rad = optionalAngle(m, "heading_deg").value_or(prev.heading_rad);
  prev.speed_mps = m.number("speed_mps", prev.speed_mps, Range::closed(0.0, kMaxAutopilotSpeedMps));
  prev.speed_over_ground =
      m.choice("speed_reference", prev.speed_over_ground, {{"water", false}, {"ground", true}});
  return prev;
}

AutopilotParams readGains(const MapView& m, Model model, const ActuatorParams& a) {
  m.allow({"speed_kp", "speed_ki", "heading_k", "max_yaw_rate_dps", "yaw_rate_kp", "yaw_rate_ki", "steering",
           "differential_rpm"});
  AutopilotParams g;
  g.speed_kp = m.number("speed_kp", g.speed_kp, Range::nonNegative());
  g.speed_ki = m.number("speed_ki", g.speed_ki, Range::nonNegative());
  g.heading_k = m.number("heading_k", g.heading_k, Range::nonNegative());
  if (const auto dps = m.optionalNumber("max_yaw_rate_dps", Range::openClosed(0.0, 180.0))) {
    g.max_yaw_rate_radps = degToRad(*dps);
  }
  g.yaw_rate_kp = m.number("yaw_rate_kp", g.yaw_rate_kp, Range::nonNegative());
  g.yaw_rate_ki = m.number("yaw_rate_ki", g.yaw_rate_ki, Range::nonNegative());
  const SteeringMode def = model == Model::kSurgeYaw ? SteeringMode::kRudder : SteeringMode::kDifferential;
  g.steering = m.choice("steering", def,
                        {{"rudder", SteeringMode::kRudder},
                         {"differential", SteeringMode::kDifferential},
                         {"both", SteeringMode::kBoth}});
  g.differential_rpm = m.number("differential_rpm", g.differential_rpm, Range::closed(0.0, a.rpm_max - a.rpm_min));
  // a steering mode whose actuator cannot move would leave the heading loop without effect
  if (g.steering == SteeringMode::kRudder && a.rudder_max_rad == 0.0) {
    m.fail("steering", std::string("expected differential or both when actuators.rudder_max_deg is 0, found rudder") +
                           (m.has("steering") ? "" : " (the default of this model)"));
  }
  if (g.steering == SteeringMode::kDifferential && g.differential_rpm == 0.0) {
    m.fail("differential_rpm", "expected a number > 0 with steering differential, found 0");
  }
  return g;
}

/// A waypoint: {x_m, y_m} (world frame) or {lat_deg, lon_deg}, kept as given
/// (the navigation converts lat/lon with the scenario's georeference).
Waypoint readWaypoint(const MapView& m) {
  m.allow({"x_m", "y_m", "lat_deg", "lon_deg"});
  const bool geo = m.has("lat_deg") || m.has("lon_deg");
  if (geo && (m.has("x_m") || m.has("y_m"))) {
    m.fail(m.has("lat_deg") ? "lat_deg" : "lon_deg", "expected either x_m/y_m or lat_deg/lon_deg, found both");
  }
  if (geo) {
    return LatLon{m.requiredNumber("lat_deg", Range::closed(-90.0, 90.0), "with lon_deg"),
                  m.requiredNumber("lon_deg", Range::closed(-180.0, 180.0), "with lat_deg")};
  }
  return PointNed{m.requiredNumber("x_m", Range::closed(-kMaxPositionM, kMaxPositionM), "with y_m"),
                  m.requiredNumber("y_m", Range::closed(-kMaxPositionM, kMaxPositionM), "with x_m")};
}

const std::vector<std::string_view> kMoveToParamKeys{"cruise_speed_mps", "min_speed_mps", "speed_reference",
                                                     "max_yaw_rate_dps", "tolerance_m", "arrival_heading_deg",
                                                     "arrival_heading_tolerance_deg"};

/// The moveTo parameters present in `m`, each absent one keeping its value in `p`.
MoveToParams readMoveToParams(const MapView& m, MoveToParams p) {
  p.cruise_speed_mps = m.number("cruise_speed_mps", p.cruise_speed_mps, Range::openClosed(0.0, kMoveToMaxSpeedMps));
  p.min_speed_mps = m.number("min_speed_mps", p.min_speed_mps, Range::closed(0.0, kMoveToMaxSpeedMps));
  if (p.min_speed_mps > p.cruise_speed_mps) {
    m.fail(m.has("min_speed_mps") ? "min_speed_mps" : "cruise_speed_mps",
           "expected min_speed_mps <= cruise_speed_mps, found min " + formatNumber(p.min_speed_mps) + " > cruise " +
               formatNumber(p.cruise_speed_mps));
  }
  p.speed_reference = m.choice("speed_reference", p.speed_reference,
                               {{"water", SpeedReference::kWater}, {"ground", SpeedReference::kGround}});
  if (const auto dps = m.optionalNumber("max_yaw_rate_dps", Range::closed(0.0, kMoveToMaxYawRateDps)))
    p.max_yaw_rate_radps = degToRad(*dps);
  p.tolerance_m = m.number("tolerance_m", p.tolerance_m, Range::openClosed(0.0, kMoveToMaxToleranceM));
  if (const auto h = optionalAngle(m, "arrival_heading_deg")) p.arrival_heading_rad = *h;
  if (const auto tol = m.optionalNumber("arrival_heading_tolerance_deg", Range::closed(0.0, kMoveToMaxHeadingToleranceDeg))) {
    p.arrival_heading_tolerance_rad = degToRad(*tol);
  }
  return p;
}

NavigationParams readNavigation(const MapView& m) {
  m.allow({"lookahead_m", "compensation", "ilos_sigma", "current_filter_time_s", "slowdown_distance_m",
           "approach_distance_m", "defaults"});
  NavigationParams n;
  n.lookahead_m = m.number("lookahead_m", n.lookahead_m, Range::openClosed(0.0, 1e4));
  n.compensation = m.choice("compensation", n.compensation,
                            {{"course", CurrentCompensation::kCourse},
                             {"integral_los", CurrentCompensation::kIntegralLos},
                             {"none", CurrentCompensation::kNone}});
  n.ilos_sigma = m.number("ilos_sigma", n.ilos_sigma, Range::nonNegative());
  n.current_filter_time_s = m.number("current_filter_time_s", n.current_filter_time_s, Range::openClosed(0.0, 1e4));
  n.slowdown_distance_m = m.number("slowdown_distance_m", n.slowdown_distance_m, Range::closed(0.0, 1e4));
  n.approach_distance_m = m.number("approach_distance_m", n.approach_distance_m, Range::closed(0.0, 1e4));
  const MapView d = m.map("defaults");
  d.allow(kMoveToParamKeys);
  n.defaults = readMoveToParams(d, n.defaults);
  return n;
}

/// One moveTo of a mission. Parameters given in the entry are the user's
/// values (the popup's "user defined"); none given means the navigation's defaults.
MoveTo readMoveTo(const MapView& m, const NavigationParams& nav, const LandMap& map, const Georef& georef) {
  m.allow(withKeys({"mode", "flag", "wp1", "wp2"}, kMoveToParamKeys));
  MoveTo mv;
  mv.mode = m.choice("mode", MoveToMode::kWaypoint,
                     {{"waypoint", MoveToMode::kWaypoint}, {"follow_line", MoveToMode::kFollowLine}});
  mv.flag = m.choice("flag", MoveToFlag::kAddWp, {{"add_wp", MoveToFlag::kAddWp}, {"new_wp", MoveToFlag::kNewWp}});
  if (!m.has("wp2")) m.failHere("expected key 'wp2' (the goal), found none");
  mv.wp2 = readWaypoint(m.map("wp2"));
  if (mv.mode == MoveToMode::kFollowLine) {
    if (!m.has("wp1")) m.failHere("expected key 'wp1' (the start of the line) in mode follow_line, found none");
    mv.wp1 = readWaypoint(m.map("wp1"));
  } else if (m.has("wp1")) {
    m.fail("wp1", "expected no wp1 in mode waypoint (the leg starts where the vessel is), found one");
  }
  bool user = false;
  for (std::string_view k : kMoveToParamKeys) user = user || m.has(k);
  if (user) mv.params = readMoveToParams(m, nav.defaults);
  const IsWater is_water = [&map](double x_m, double y_m) { return !map.isLand({x_m, y_m}); };
  if (const std::string err = validateMoveTo(mv, is_water, &georef); !err.empty()) {
    m.failHere("expected a valid moveTo: " + err);
  }
  return mv;
}

ControlConfig readControl(const MapView& m, Model model, const ActuatorParams& a, const LandMap& map,
                          const Georef& georef) {
  ControlConfig c;
  c.mode = m.choice("mode", ControlConfig::Mode::kDirect,
                    {{"direct", ControlConfig::Mode::kDirect},
                     {"autopilot", ControlConfig::Mode::kAutopilot},
                     {"navigation", ControlConfig::Mode::kNavigation}});
  if (c.mode == ControlConfig::Mode::kNavigation) {
    m.allow({"mode", "gains", "navigation", "mission"}, "in mode navigation");
    c.gains = readGains(m.map("gains"), model, a);
    c.navigation = readNavigation(m.map("navigation"));
    const std::vector<YAML::Node> mission = readList(m, "mission", false);
    for (std::size_t i = 0; i < mission.size(); ++i) {
      c.mission.push_back(readMoveTo(MapView(m.context(), mission[i], scenario_detail::joinPath(m.path("mission"), i)),
                                     c.navigation, map, georef));
    }
    return c;
  }
  const bool direct = c.mode == ControlConfig::Mode::kDirect;
  const std::vector<std::string_view>& fields = direct ? kDirectFields : kAutopilotFields;
  const std::string note = direct ? "in mode direct" : "in mode autopilot";
  m.allow(withKeys({"mode"}, fields, direct ? std::vector<std::string_view>{"schedule"}
                                            : std::vector<std::string_view>{"schedule", "gains"}),
          note);

  if (direct) {
    c.direct.push_back({0.0, readCommand(m, a, {})});
  } else {
    c.setpoints.push_back({0.0, readSetpoint(m, {})});
    c.gains = readGains(m.map("gains"), model, a);
  }

  const std::vector<YAML::Node> schedule = readList(m, "schedule", false);
  double prev_t = 0.0;
  for (std::size_t i = 0; i < schedule.size(); ++i) {
    const MapView e(m.context(), schedule[i], scenario_detail::joinPath(m.path("schedule"), i));
    e.allow(withKeys({"t_s"}, fields), "in a schedule of " + note.substr(3));
    const double t = e.requiredNumber("t_s", Range::positive());
    if (t <= prev_t) {
      e.fail("t_s", "expected a number > " + formatNumber(prev_t) + " (later than the entry before), found " +
                        describe(e.value("t_s")));
    }
    prev_t = t;
    if (direct) {
      c.direct.push_back({t, readCommand(e, a, c.direct.back().command)});
    } else {
      c.setpoints.push_back({t, readSetpoint(e, c.setpoints.back().setpoint)});
    }
  }
  return c;
}

VesselConfig readVessel(const MapView& m, const std::string& default_name, const Georef& georef, const LandMap& map) {
  m.allow({"name", "model", "preset", "coefficients", "actuators", "flowmeter", "hull", "initial", "control", "sensors"});
  VesselConfig v;
  v.params.name = m.string("name", default_name);
  if (v.params.name.empty()) m.fail("name", "expected a non-empty string, found an empty string");
  // the name becomes part of output file names (timeseries_<i>_<name>.csv): no path separators
  for (const char c : v.params.name) {
    if (c == '/' || c == '\\' || static_cast<unsigned char>(c) < 0x20 || c == 0x7f) {
      std::string shown = v.params.name;
      for (char& s : shown) s = static_cast<unsigned char>(s) < 0x20 || s == 0x7f ? '?' : s;
      m.fail("name", "expected a name without '/', '\\' or control characters (it names output files), found '" +
                         shown + "'");
    }
  }

  const Model model = m.choice("model", Model::kSurgeYaw, {{"surge_yaw", Model::kSurgeYaw}, {"fossen3dof", Model::kFossen3Dof}});
  const std::string_view model_name = model == Model::kSurgeYaw ? "surge_yaw" : "fossen3dof";
  const std::string_view preset_name = model == Model::kSurgeYaw ? "hydronet" : "otter";
  if (m.has("preset")) {
    const YAML::Node preset = m.value("preset");
    if (!preset.IsScalar() || preset.Scalar() != preset_name) {
      m.fail("preset", "expected " + std::string(preset_name) + " (the only preset of model " + std::string(model_name) +
                           "), found " + describe(preset));
    }
  }

  if (model == Model::kSurgeYaw) {
    SurgeYawParams p;  // hydronet: the struct's defaults
    readCoefficients(m.map("coefficients"), kSurgeYawCoefficients, model_name, p);
    v.params.dynamics = p;
  } else {
    Fossen3DofParams p = otterParams();
    readCoefficients(m.map("coefficients"), kFossen3DofCoefficients, model_name, p);
    v.params.dynamics = p;
  }
  v.params.actuators = readActuators(m.map("actuators"), model);
  v.params.flowmeter = readFlowmeter(m.map("flowmeter"));
  v.params.hull = readHull(m.map("hull"), model);
  v.initial = readInitial(m.map("initial"), georef);
  {
    const MapView init = m.map("initial");
    rejectLand(init, map, {v.initial.x_m, v.initial.y_m}, init.has("lat_deg") ? "lat_deg" : "x_m",
               "the vessel's initial position");
  }
  v.control = readControl(m.map("control"), model, v.params.actuators, map, georef);
  v.sensors = readSensors(m.map("sensors"));
  return v;
}

// ---------------------------------------------------------------------------
// environment

struct FieldDefaults {
  int cols;
  int rows;
  double speed_bound_kn;  ///< upper end of every speed of this kind
  double speed_sigma_kn;
};

void readField(const MapView& m, const FieldDefaults& d, VectorFieldParams& p) {
  m.allow({"cols", "rows", "spacing_m", "origin_x_m", "origin_y_m", "speed_min_kn", "speed_max_kn", "speed_sigma_kn",
           "direction_sigma_deg", "mu_per_s", "update_period_s"});
  p.cols = m.integer("cols", d.cols, 2, kMaxFieldArrows);
  p.rows = m.integer("rows", d.rows, 2, kMaxFieldArrows);
  p.spacing_m = m.number("spacing_m", 500.0, Range::openClosed(0.0, 1e5));
  // default: the grid centred on the world origin
  p.origin_x_m = m.number("origin_x_m", -(p.rows - 1) * p.spacing_m / 2.0, Range::closed(-1e7, 1e7));
  p.origin_y_m = m.number("origin_y_m", -(p.cols - 1) * p.spacing_m / 2.0, Range::closed(-1e7, 1e7));
  const Range speed = Range::closed(0.0, d.speed_bound_kn);
  const double min_kn = m.number("speed_min_kn", 0.0, speed);
  const double max_kn = m.number("speed_max_kn", d.speed_bound_kn, speed);
  if (max_kn < min_kn) {
    const std::string key = m.has("speed_max_kn") ? "speed_max_kn" : "speed_min_kn";
    m.fail(key, "expected speed_min_kn <= speed_max_kn, found " + formatNumber(min_kn) + " > " + formatNumber(max_kn));
  }
  const double sigma_kn = m.number("speed_sigma_kn", d.speed_sigma_kn, Range::closed(0.0, d.speed_bound_kn), "kn/sqrt(s)");
  const double dir_sigma_deg = m.number("direction_sigma_deg", 0.5, Range::closed(0.0, 360.0), "deg/sqrt(s)");
  const double mu = m.number("mu_per_s", 0.0, Range::closed(0.0, 100.0));
  p.update_period_s = m.number("update_period_s", 1.0, Range::openClosed(0.0, 3600.0));
  p.speed = {knotsToMps(min_kn), knotsToMps(max_kn), mu, knotsToMps(sigma_kn), false};
  p.direction = {0.0, kTwoPi, mu, degToRad(dir_sigma_deg), true};
}

VectorFieldParams readFlow(const MapView& m, const FieldDefaults& d) {
  m.allow({"mode", "speed_kn", "toward_deg", "from_deg", "field"});
  VectorFieldParams p;
  p.manual = m.choice("mode", false, {{"auto", false}, {"manual", true}});
  // the manual values and the field are both checked whatever the mode, so
  // `--set ...mode=` can switch between them
  p.manual_speed_mps = knotsToMps(m.number("speed_kn", 0.0, Range::closed(0.0, d.speed_bound_kn)));
  p.manual_toward_rad = readToward(m);
  readField(m.map("field"), d, p);
  return p;
}

WaveParams readWaves(const MapView& m) {
  m.allow({"mode", "depth_m", "amplitude_m", "period_s", "length_m", "toward_deg", "from_deg"});
  WaveParams w;
  w.mode = m.choice("mode", WaveParams::Mode::kFromWind,
                    {{"from_wind", WaveParams::Mode::kFromWind},
                     {"manual", WaveParams::Mode::kManual},
                     {"off", WaveParams::Mode::kOff}});
  w.depth_m = m.number("depth_m", w.depth_m, Range::openClosed(0.0, 11000.0));
  const Range amplitude = Range::closed(0.0, kMaxWaveAmplitudeM);
  const Range period = Range::openClosed(0.0, kMaxWavePeriodS);
  const Range length = Range::openClosed(0.0, kMaxWaveLengthM);
  if (w.mode == WaveParams::Mode::kManual) {
    w.amplitude_m = m.requiredNumber("amplitude_m", amplitude, "in mode manual");
    w.period_s = m.requiredNumber("period_s", period, "in mode manual");
    w.length_m = m.requiredNumber("length_m", length, "in mode manual");
  } else {
    w.amplitude_m = m.number("amplitude_m", 0.0, amplitude);
    w.period_s = m.number("period_s", 0.0, period);
    w.length_m = m.number("length_m", 0.0, length);
  }
  w.toward_rad = readToward(m);
  return w;
}

EnvironmentParams readEnvironment(const MapView& m) {
  m.allow({"current", "wind", "waves"});
  EnvironmentParams e;
  e.current = readFlow(m.map("current"), {8, 5, kMaxCurrentKn, 0.01});
  e.wind = readFlow(m.map("wind"), {9, 6, kMaxWindKn, 0.1});
  e.waves = readWaves(m.map("waves"));
  return e;
}

// ---------------------------------------------------------------------------
// faults: injected hardware failures (faults/faults.hpp)

FaultDef readFault(const MapView& m, const std::vector<VesselConfig>& vessels, const SensorSuiteParams* suites,
                   double duration_s) {
  FaultDef f;
  // the words of the fault-name table (faults/faults.hpp)
  static const std::vector<std::pair<std::string_view, FaultKind>> kinds = [] {
    std::vector<std::pair<std::string_view, FaultKind>> v;
    for (const FaultKindInfo& k : kFaultKinds) v.emplace_back(k.name, k.kind);
    return v;
  }();
  static const std::vector<std::pair<std::string_view, FaultSensor>> sensors = [] {
    std::vector<std::pair<std::string_view, FaultSensor>> v;
    for (const auto& [sensor, name] : kFaultSensors) v.emplace_back(name, sensor);
    return v;
  }();
  f.kind = m.choice("kind", FaultKind::kPropellerLost, kinds);
  if (!m.has("kind")) m.failHere("expected a fault with a kind, found none");
  const FaultTarget target = faultKindInfo(f.kind).target;
  const std::vector<std::string_view> keys = faultKeys(f.kind);
  m.allow(keys, std::string("for kind ") + faultKindName(f.kind));
  f.t_s = m.requiredNumber("t_s", Range::closed(0.0, duration_s));
  f.duration_s = m.number("duration_s", f.duration_s, Range::positive());
  // a vessel by index or by name; the only vessel by default
  if (m.has("vessel")) {
    const YAML::Node v = m.value("vessel");
    bool found = false;
    if (v.IsScalar()) {
      for (std::size_t i = 0; i < vessels.size() && !found; ++i) {
        if (v.Scalar() == vessels[i].params.name || v.Scalar() == std::to_string(i)) {
          f.vessel = i;
          found = true;
        }
      }
    }
    if (!found) {
      std::string names;
      for (std::size_t i = 0; i < vessels.size(); ++i) names += (i ? ", " : "") + vessels[i].params.name;
      m.fail("vessel", "expected a vessel index in [0, " + std::to_string(vessels.size() - 1) + "] or name (" + names +
                           "), found " + describe(v));
    }
  } else if (vessels.size() > 1) {
    m.failHere("expected a vessel (index or name) in a scenario with several vessels, found none");
  }
  const ActuatorParams& a = vessels[f.vessel].params.actuators;
  if (m.has("propeller")) {
    f.propeller = m.choice("propeller", f.propeller, {{"left", FaultPropeller::kLeft}, {"right", FaultPropeller::kRight}});
  } else if (target == FaultTarget::kPropeller) {
    m.failHere("expected a propeller (left or right), found none");
  }
  f.rpm = m.optionalNumber("rpm", Range::closed(a.rpm_min, a.rpm_max), "rpm");
  if (const auto deg = m.optionalNumber("angle_deg", Range::closed(-radToDeg(a.rudder_max_rad), radToDeg(a.rudder_max_rad)), "deg")) {
    f.angle_rad = degToRad(*deg);
  }
  if (target == FaultTarget::kSensor) {
    std::vector<std::string_view> words;
    for (const auto& w : sensors) words.push_back(w.first);
    if (!m.has("sensor")) m.failHere("expected a sensor (" + scenario_detail::wordList(words) + "), found none");
    f.sensor = m.choice("sensor", f.sensor, sensors);
  }
  if (f.kind == FaultKind::kCanNodeSilent)
    f.can_direction = m.choice("direction", f.can_direction,
                               {{"tx", FaultCanDirection::kTx}, {"rx", FaultCanDirection::kRx}, {"both", FaultCanDirection::kBoth}});
  if (f.kind == FaultKind::kGpsNoiseBurst) f.extra_std_m = m.requiredNumber("std_m", Range::openClosed(0.0, 1e5));
  // a fault of a sensor the vessel does not carry would silently do nothing
  const SensorSuiteParams& ss = suites[f.vessel];
  const bool fitted = [&] {
    switch (target) {
      case FaultTarget::kGps: return ss.gps.has_value();
      case FaultTarget::kLaser: return ss.laser.has_value();
      case FaultTarget::kSensor: break;
      case FaultTarget::kPropeller:
      case FaultTarget::kRudder:
      case FaultTarget::kCanNode: return true;
    }
    switch (f.sensor) {
      case FaultSensor::kLaser: return ss.laser.has_value();
      case FaultSensor::kSonar: return ss.sonar.has_value();
      case FaultSensor::kGps: return ss.gps.has_value();
      case FaultSensor::kCompass: return ss.compass.has_value();
      case FaultSensor::kDepth: return ss.depth.has_value();
    }
    return true;
  }();
  if (!fitted) {
    const std::string which = target == FaultTarget::kGps     ? "gps"
                              : target == FaultTarget::kLaser ? "laser"
                                                              : faultSensorName(f.sensor);
    m.fail(m.has("sensor") ? "sensor" : "kind",
           "expected a sensor vessel '" + vessels[f.vessel].params.name + "' carries, found " + which +
               " (not in its sensors)");
  }
  return f;
}

std::vector<FaultDef> readFaults(const MapView& m, const std::vector<VesselConfig>& vessels, double duration_s) {
  const std::vector<YAML::Node> items = readList(m, "faults", false);
  if (items.size() > kMaxFaults) {
    m.fail("faults", "expected at most " + std::to_string(kMaxFaults) + " faults, found " + std::to_string(items.size()));
  }
  std::vector<SensorSuiteParams> suites;
  for (const VesselConfig& v : vessels) suites.push_back(v.sensors);
  std::vector<FaultDef> faults;
  for (std::size_t i = 0; i < items.size(); ++i) {
    const std::string path = scenario_detail::joinPath("faults", i);
    if (!items[i].IsMap()) m.context().fail(items[i], path, "expected a fault map, found " + describe(items[i]));
    faults.push_back(readFault(MapView(m.context(), items[i], path), vessels, suites.data(), duration_s));
  }
  return faults;
}

// ---------------------------------------------------------------------------
// top level

Scenario readScenario(Context& ctx, const YAML::Node& root) {
  if (!root.IsDefined() || root.IsNull()) ctx.fail(root, "", "expected a map of scenario keys, found an empty document");
  if (!root.IsMap()) ctx.fail(root, "", "expected a map of scenario keys, found " + describe(root));
  const MapView m(ctx, root, "");
  m.allow({"name", "description", "duration_s", "seed", "physics_step_s", "control_period_s", "origin", "world",
           "vessel", "vessels", "environment", "outputs", "faults"});

  Scenario s;
  s.source = ctx.source();
  // the seed first: numbers given as distributions draw from it
  s.seed = m.uint64("seed", s.seed);
  ctx.setSeed(s.seed);
  s.name = m.string("name", std::filesystem::path(ctx.source()).stem().string());
  if (s.name.empty()) m.fail("name", "expected a non-empty string, found an empty string");
  s.description = m.string("description", "");
  s.duration_s = m.number("duration_s", s.duration_s, Range::openClosed(0.0, kMaxDurationS));
  s.physics_step_s = m.number("physics_step_s", s.physics_step_s, Range::openClosed(0.0, 1.0));
  s.control_period_s =
      m.number("control_period_s", s.control_period_s, Range::openClosed(0.0, kMaxControlPeriodS));
  {
    const double ratio = s.control_period_s / s.physics_step_s;
    const double whole = std::round(ratio);
    if (whole < 1.0 || std::abs(ratio - whole) > 1e-9 * ratio) {
      const std::string key = m.has("control_period_s") ? "control_period_s" : "physics_step_s";
      m.fail(key, "expected control_period_s to be a whole multiple of physics_step_s (" +
                      formatNumber(s.physics_step_s) + " s), found " + formatNumber(s.control_period_s) + " s");
    }
  }
  {
    const MapView o = m.map("origin");
    o.allow({"lat_deg", "lon_deg"});
    if (m.has("origin")) {
      s.origin.lat_deg = o.requiredNumber("lat_deg", Range::closed(-90.0, 90.0));
      s.origin.lon_deg = o.requiredNumber("lon_deg", Range::closed(-180.0, 180.0));
    }
  }
  const Georef georef(s.origin);
  s.world = readWorld(m.map("world"), ctx, s.origin);
  const LandMap& map = *s.world.map;

  if (m.has("vessel") && m.has("vessels")) m.fail("vessels", "expected either vessel or vessels, found both");
  if (m.has("vessel")) {
    s.vessels.push_back(readVessel(m.map("vessel"), VesselParams{}.name, georef, map));
  } else if (m.has("vessels")) {
    const std::vector<YAML::Node> items = readList(m, "vessels", true);
    for (std::size_t i = 0; i < items.size(); ++i) {
      const MapView v(ctx, items[i], scenario_detail::joinPath("vessels", i));
      s.vessels.push_back(readVessel(v, VesselParams{}.name + std::to_string(i), georef, map));
      // vessels are told apart by name in outputs and messages
      for (std::size_t j = 0; j < i; ++j) {
        if (s.vessels[j].params.name == s.vessels[i].params.name) {
          v.fail("name", "expected a name no other vessel has, found '" + s.vessels[i].params.name +
                             "' (also the name of vessels." + std::to_string(j) + ")");
        }
      }
    }
  } else {
    ctx.fail(root, "vessel", "expected a vessel map (or a vessels list), found neither");
  }

  s.environment = readEnvironment(m.map("environment"));
  s.environment.seed = s.seed;
  s.faults = readFaults(m, s.vessels, s.duration_s);

  const MapView out = m.map("outputs");
  out.allow({"timeseries", "summary", "steady_fraction", "record", "track_plot"});
  s.outputs.timeseries = out.boolean("timeseries", s.outputs.timeseries);
  s.outputs.summary = out.boolean("summary", s.outputs.summary);
  s.outputs.track_plot = out.boolean("track_plot", s.outputs.track_plot);
  const std::vector<YAML::Node> record = readList(out, "record", false);
  for (std::size_t i = 0; i < record.size(); ++i) {
    const std::string what = record[i].IsScalar() ? record[i].Scalar() : "";
    if (what == "laser") {
      s.outputs.record_laser = true;
    } else if (what == "sonar") {
      s.outputs.record_sonar = true;
    } else {
      ctx.fail(record[i], scenario_detail::joinPath(out.path("record"), i),
               "expected laser or sonar, found " + describe(record[i]));
    }
  }
  s.outputs.steady_fraction = out.number("steady_fraction", s.outputs.steady_fraction, Range::openClosed(0.0, 1.0));
  return s;
}

int lineOf(const YAML::Mark& mark) { return mark.is_null() ? 0 : mark.line + 1; }
int columnOf(const YAML::Mark& mark) { return mark.is_null() ? 0 : mark.column + 1; }

}  // namespace

FaultDef parseFault(const Scenario& scenario, const std::vector<std::pair<std::string, std::string>>& fields,
                    const std::string& source) {
  // a map of plain scalars built node by node: no YAML text is parsed
  YAML::Node node(YAML::NodeType::Map);
  std::set<std::string> seen;
  for (const auto& [key, value] : fields) {
    if (!seen.insert(key).second)
      throw ScenarioError(source, 0, 0, scenario_detail::joinPath("fault", key), "expected each key once, found it twice");
    node[key] = value;
  }
  Context ctx(source, {});
  std::vector<SensorSuiteParams> suites;
  for (const VesselConfig& v : scenario.vessels) suites.push_back(v.sensors);
  try {
    return readFault(MapView(ctx, node, "fault"), scenario.vessels, suites.data(), scenario.duration_s);
  } catch (const YAML::Exception& e) {
    throw ScenarioError(source, 0, 0, "fault", std::string("YAML error: ") + e.msg);
  }
}

namespace {

// Sees where each YAML document starts and nothing else.
class DocumentStarts final : public YAML::EventHandler {
 public:
  void OnDocumentStart(const YAML::Mark& mark) override { starts.push_back(mark); }
  void OnDocumentEnd() override {}
  void OnNull(const YAML::Mark&, YAML::anchor_t) override {}
  void OnAlias(const YAML::Mark&, YAML::anchor_t) override {}
  void OnScalar(const YAML::Mark&, const std::string&, YAML::anchor_t, const std::string&) override {}
  void OnSequenceStart(const YAML::Mark&, const std::string&, YAML::anchor_t, YAML::EmitterStyle::value) override {}
  void OnSequenceEnd() override {}
  void OnMapStart(const YAML::Mark&, const std::string&, YAML::anchor_t, YAML::EmitterStyle::value) override {}
  void OnMapEnd() override {}
  std::vector<YAML::Mark> starts;
};

// The one YAML document of a scenario file. Not YAML::LoadAll: in yaml-cpp
// 0.7 it loops without end, allocating, on some malformed text (upstream
// jbeder/yaml-cpp#1319, fixed after 0.8; docs/reliability.md finding 3).
// The parser is asked for at most two documents, so it always ends.
YAML::Node loadOneDocument(const std::string& yaml_text, const std::string& source) {
  try {
    std::istringstream in(yaml_text);
    YAML::Parser parser(in);
    DocumentStarts seen;
    if (parser.HandleNextDocument(seen) && parser.HandleNextDocument(seen) && seen.starts.size() > 1) {
      const YAML::Mark mark = seen.starts[1];
      // a "second document" where the first began is yaml-cpp stuck on a token it cannot place
      if (mark.pos <= seen.starts[0].pos)
        throw ScenarioError(source, lineOf(mark), columnOf(mark), "",
                            "expected valid YAML, found a syntax error: a token that starts no node");
      throw ScenarioError(source, lineOf(mark), columnOf(mark), "",
                          "expected one YAML document, found a second one here");
    }
    return YAML::Load(yaml_text);
  } catch (const YAML::Exception& e) {
    throw ScenarioError(source, lineOf(e.mark), columnOf(e.mark), "",
                        "expected valid YAML, found a syntax error: " + e.msg);
  }
}

}  // namespace

Scenario parseScenario(const std::string& yaml_text, const std::string& source,
                       const std::vector<std::string>& overrides) {
  YAML::Node root = loadOneDocument(yaml_text, source);

  std::vector<Override> parsed;
  for (const std::string& text : overrides) {
    parsed.push_back(scenario_detail::parseOverride(text));
    scenario_detail::applyOverride(root, parsed.back());
  }
  Context ctx(source, std::move(parsed));
  try {
    return readScenario(ctx, root);
  } catch (const YAML::Exception& e) {
    // not expected: every read above checks the node type first
    throw ScenarioError(source, lineOf(e.mark), columnOf(e.mark), "", std::string("YAML error: ") + e.msg);
  }
}

Scenario loadScenario(const std::string& path, const std::vector<std::string>& overrides) {
  std::FILE* f = std::fopen(path.c_str(), "rb");
  if (f == nullptr) {
    throw ScenarioError(path, 0, 0, "", std::string("cannot open scenario file: ") + std::strerror(errno));
  }
  std::string text;
  char buf[65536];
  std::size_t n = 0;
  while ((n = std::fread(buf, 1, sizeof buf, f)) > 0) text.append(buf, n);
  const bool failed = std::ferror(f) != 0;
  const int err = errno;
  std::fclose(f);
  if (failed) throw ScenarioError(path, 0, 0, "", std::string("cannot open scenario file: ") + std::strerror(err));
  return parseScenario(text, path, overrides);
}

}  // namespace asvsim

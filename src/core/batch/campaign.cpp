#include "asvsim/batch/campaign.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <limits>
#include <stdexcept>

#include <nlohmann/json.hpp>

#include "asvsim/core/units.hpp"
#include "asvsim/scenario/scenario.hpp"
#include "asvsim/sim/runner.hpp"

namespace asvsim {
namespace {

std::uint64_t parseUint(const std::string& t, const std::string& what) {
  std::uint64_t v = 0;
  const auto res = std::from_chars(t.data(), t.data() + t.size(), v);
  if (res.ec != std::errc() || res.ptr != t.data() + t.size() || t.empty()) {
    throw std::invalid_argument(what + ": expected a whole number, found '" + t + "'");
  }
  return v;
}

std::string num(double v) {
  if (!std::isfinite(v)) return "";
  char buf[32];
  const auto res = std::to_chars(buf, buf + sizeof buf, v);
  return std::string(buf, res.ptr);
}

std::string num(std::uint64_t v) { return std::to_string(v); }

// the distance from p to the nearest coast edge, searched out to `radius_m`
double landDistance(const LandMap& map, Vec2 p, double radius_m, std::vector<std::uint32_t>& scratch) {
  if (map.isLand(p)) return 0.0;
  map.coast.edgesInBox(Box2{p.x - radius_m, p.y - radius_m, p.x + radius_m, p.y + radius_m}, scratch);
  double best = radius_m;
  for (std::uint32_t e : scratch) {
    const Segment& s = map.coast.edges()[e];
    best = std::min(best, norm(p - closestOnSegment(p, s.a, s.b)));
  }
  return best;
}

bool nearBox(const Box2& b, Vec2 p, double margin) {
  return p.x >= b.min_x - margin && p.x <= b.max_x + margin && p.y >= b.min_y - margin && p.y <= b.max_y + margin;
}

constexpr double kLandSearchM = 1000.0;

}  // namespace

void parseSeeds(const std::string& text, std::uint64_t& first, std::uint64_t& last) {
  const auto dots = text.find("..");
  if (dots == std::string::npos) {
    first = last = parseUint(text, "--seeds");
    return;
  }
  first = parseUint(text.substr(0, dots), "--seeds");
  last = parseUint(text.substr(dots + 2), "--seeds");
  if (last < first) throw std::invalid_argument("--seeds: expected A..B with A <= B, found '" + text + "'");
  if (last - first >= 10'000'000) throw std::invalid_argument("--seeds: at most 10,000,000 seeds, found '" + text + "'");
}

SweepAxis parseSweep(const std::string& text) {
  const auto eq = text.find('=');
  if (eq == std::string::npos || eq == 0 || eq + 1 == text.size()) {
    throw std::invalid_argument("--sweep: expected key=v1,v2,..., found '" + text + "'");
  }
  SweepAxis a;
  a.key = text.substr(0, eq);
  std::string rest = text.substr(eq + 1);
  std::size_t start = 0;
  while (start <= rest.size()) {
    const auto comma = rest.find(',', start);
    const std::string v = rest.substr(start, comma == std::string::npos ? std::string::npos : comma - start);
    if (v.empty()) throw std::invalid_argument("--sweep " + text + ": an empty value");
    a.values.push_back(v);
    if (comma == std::string::npos) break;
    start = comma + 1;
  }
  return a;
}

void parseShard(const std::string& text, int& index, int& count) {
  const auto slash = text.find('/');
  if (slash == std::string::npos) throw std::invalid_argument("--shard: expected i/N, found '" + text + "'");
  const std::uint64_t i = parseUint(text.substr(0, slash), "--shard");
  const std::uint64_t n = parseUint(text.substr(slash + 1), "--shard");
  if (n == 0 || i >= n || n > 1'000'000) {
    throw std::invalid_argument("--shard: expected i/N with 0 <= i < N, found '" + text + "'");
  }
  index = static_cast<int>(i);
  count = static_cast<int>(n);
}

std::vector<RunSpec> enumerateRuns(const CampaignSpec& spec) {
  std::size_t combos = 1;
  for (const SweepAxis& a : spec.sweeps) combos *= a.values.size();
  const std::uint64_t seeds = spec.seed_last - spec.seed_first + 1;
  std::vector<RunSpec> runs;
  runs.reserve(combos * seeds);
  for (std::size_t c = 0; c < combos; ++c) {
    // the combination: the last axis varies fastest
    std::vector<std::string> values(spec.sweeps.size());
    std::size_t rest = c;
    for (std::size_t k = spec.sweeps.size(); k-- > 0;) {
      values[k] = spec.sweeps[k].values[rest % spec.sweeps[k].values.size()];
      rest /= spec.sweeps[k].values.size();
    }
    for (std::uint64_t s = 0; s < seeds; ++s) runs.push_back({c * seeds + s, spec.seed_first + s, values});
  }
  return runs;
}

std::vector<RunSpec> shardRuns(const CampaignSpec& spec) {
  std::vector<RunSpec> all = enumerateRuns(spec);
  std::vector<RunSpec> mine;
  for (RunSpec& r : all) {
    if (r.index % static_cast<std::uint64_t>(spec.shard_count) == static_cast<std::uint64_t>(spec.shard_index)) {
      mine.push_back(std::move(r));
    }
  }
  return mine;
}

TableShape tableShape(const CampaignSpec& spec) {
  std::vector<std::string> overrides = spec.overrides;
  overrides.push_back("seed=" + std::to_string(spec.seed_first));
  const Scenario base = loadScenario(spec.scenario_path, overrides);
  TableShape shape;
  for (const SweepAxis& a : spec.sweeps) shape.sweep_keys.push_back(a.key);
  shape.legs = base.vessels.front().control.mission.size();
  shape.boats = base.world.boats.size();
  shape.shallows = base.world.shallows.size();
  return shape;
}

std::vector<std::string> resultColumns(const TableShape& shape) {
  std::vector<std::string> c = {"run", "seed"};
  for (const std::string& k : shape.sweep_keys) c.push_back(k);
  for (const char* k : {"status", "error", "sim_time_s", "mission_success", "legs_reached"}) c.push_back(k);
  for (std::size_t i = 0; i < shape.legs; ++i) c.push_back("t_wp" + std::to_string(i) + "_s");
  for (const char* k : {"path_length_m", "mean_xte_m", "max_xte_m", "energy_rpm3_s", "min_land_distance_m",
                        "groundings", "collisions", "final_position_error_m"}) {
    c.push_back(k);
  }
  for (std::size_t j = 0; j < shape.boats; ++j) c.push_back("cpa_boat" + std::to_string(j) + "_m");
  for (std::size_t j = 0; j < shape.boats; ++j) c.push_back("laser_first_range_boat" + std::to_string(j) + "_m");
  for (std::size_t j = 0; j < shape.boats; ++j) c.push_back("sonar_first_range_boat" + std::to_string(j) + "_m");
  for (std::size_t k = 0; k < shape.shallows; ++k) c.push_back("sonar_first_range_shallow" + std::to_string(k) + "_m");
  return c;
}

std::optional<std::vector<std::string>> runCampaignRun(const CampaignSpec& spec, const TableShape& shape,
                                                       const RunSpec& run, const std::atomic<bool>* stop,
                                                       std::vector<Vec2>* track, double track_interval_s) {
  const std::size_t ncols = resultColumns(shape).size();
  std::vector<std::string> row;
  row.push_back(num(run.index));
  row.push_back(num(run.seed));
  for (const std::string& v : run.sweep_values) row.push_back(v);
  auto failed = [&](const std::string& message) {
    std::vector<std::string> r = row;
    r.push_back("error");
    r.push_back(message);
    r.resize(ncols);
    return r;
  };

  Scenario sc;
  try {
    std::vector<std::string> overrides = spec.overrides;
    for (std::size_t k = 0; k < spec.sweeps.size(); ++k) overrides.push_back(spec.sweeps[k].key + "=" + run.sweep_values[k]);
    overrides.push_back("seed=" + std::to_string(run.seed));
    sc = loadScenario(spec.scenario_path, overrides);
  } catch (const std::exception& e) {
    return failed(e.what());
  }
  if (sc.world.boats.size() != shape.boats || sc.world.shallows.size() != shape.shallows ||
      sc.vessels.front().control.mission.size() != shape.legs) {
    return failed("this run's scenario has another number of legs, boats or shallows than the campaign's base scenario");
  }
  const bool has_laser = sc.vessels.front().sensors.laser.has_value();
  const bool has_sonar = sc.vessels.front().sensors.sonar.has_value();
  sc.outputs.record_laser = has_laser;
  sc.outputs.record_sonar = has_sonar;

  // metrics of the first vessel, taken after every control period
  double path_m = 0.0, energy = 0.0, min_land = kLandSearchM;
  std::vector<double> cpa(shape.boats, std::numeric_limits<double>::infinity());
  std::vector<double> laser_first(shape.boats, NAN), sonar_boat_first(shape.boats, NAN),
      sonar_shallow_first(shape.shallows, NAN);
  std::vector<std::uint32_t> scratch;
  const double dt = sc.control_period_s;
  double next_land_check = 0.0, next_track = 0.0;

  std::optional<ScenarioRun> run_opt;
  try {
    run_opt.emplace(sc);
  } catch (const std::exception& e) {
    return failed(e.what());
  }
  ScenarioRun& r = *run_opt;
  // the metrics need the first vessel's laser scans and sonar pings (from t = 0 on), not the samples
  r.setOutputOptions({.samples = false, .laser = has_laser, .sonar = has_sonar});
  const World& world = r.state().world;

  // which boat or shallow a return came from: the one whose outline holds its end point
  auto boatAt = [&](Vec2 end, double margin, std::vector<double>& first, double range) {
    std::size_t j = 0;
    world.forEachBoat([&](const Boat& b, BoatId) {
      if (j < first.size() && std::isnan(first[j]) && nearBox(b.box, end, margin)) first[j] = range;
      ++j;
    });
  };
  auto laserReturns = [&](const VesselState& v, const LaserScan& scan) {
    const LaserParams& lp = *sc.vessels.front().sensors.laser;
    for (std::size_t i = 0; i < scan.hits.size(); ++i) {
      if (scan.hits[i] != LaserHit::kBoat) continue;
      const double range = scan.ranges_mm[i] * 1e-3;
      // beam angles are counter-clockwise positive: the bearing from north is psi - angle
      const double bearing = v.psi_rad - laserBeamAngle(lp, static_cast<int>(i));
      boatAt({v.x_m + range * std::cos(bearing), v.y_m + range * std::sin(bearing)}, 0.5, laser_first, range);
    }
  };
  auto sonarReturns = [&](const VesselState& v, const SonarPing& ping) {
    const double bin_m = ping.range_m / static_cast<double>(ping.bins.size());
    const double bearing = v.psi_rad + ping.bearing_rad;
    for (std::size_t b = 0; b < ping.bins.size(); ++b) {
      if (ping.bins[b] == 0) continue;
      const double range = (static_cast<double>(b) + 0.5) * bin_m;
      const Vec2 end{v.x_m + range * std::cos(bearing), v.y_m + range * std::sin(bearing)};
      boatAt(end, bin_m, sonar_boat_first, range);
      std::size_t k = 0;
      world.forEachShallow([&](const ShallowDef& sd, ShallowId) {
        if (k < sonar_shallow_first.size() && std::isnan(sonar_shallow_first[k])) {
          const Ellipse e = sd.ellipse();
          const Vec2 d = end - e.centre;
          const double c = std::cos(e.axis_rad), sn = std::sin(e.axis_rad);
          const double u = (d.x * c + d.y * sn) / (e.semi_long_m + bin_m);
          const double w = (-d.x * sn + d.y * c) / (e.semi_short_m + bin_m);
          if (u * u + w * w <= 1.0) sonar_shallow_first[k] = range;
        }
        ++k;
      });
    }
  };

  // the metrics read each period's outputs (the first vessel's readings) and the run after it
  Vec2 prev{r.state().vessels.front().x_m, r.state().vessels.front().y_m};
  if (track != nullptr) track->push_back(prev);
  FunctionObserver metrics([&](const ScenarioRun& sim, const StepOutputs& out) {
    const VesselState& v = sim.state().vessels.front();
    for (const LaserScanRecord& scan : out.sensors.laser_scans)
      if (scan.vessel == 0) laserReturns(v, scan.scan);
    for (const SonarPingRecord& ping : out.sensors.sonar_pings)
      if (ping.vessel == 0) sonarReturns(v, ping.ping);
    if (out.period == 0) return;  // the initial readings; the track starts here
    const Vec2 p{v.x_m, v.y_m};
    path_m += norm(p - prev);
    prev = p;
    energy += (std::pow(std::abs(v.actuators.nL_rpm), 3) + std::pow(std::abs(v.actuators.nR_rpm), 3)) * dt;
    const double t = sim.timeSeconds();
    if (t >= next_land_check) {
      min_land = std::min(min_land, landDistance(*sim.model().map, p, kLandSearchM, scratch));
      next_land_check = t + 1.0;
    }
    if (track != nullptr && t >= next_track) {
      track->push_back(p);
      next_track = t + track_interval_s;
    }
    std::size_t j = 0;
    world.forEachBoat([&](const Boat& b, BoatId) {
      if (j < cpa.size()) cpa[j] = std::min(cpa[j], std::hypot(b.state.x_m - v.x_m, b.state.y_m - v.y_m));
      ++j;
    });
  });
  try {
    metrics.onOutputs(r, r.outputs());
    while (!r.done()) {
      if (stop != nullptr && stop->load(std::memory_order_relaxed)) return std::nullopt;
      r.stepControlPeriod();
      metrics.onOutputs(r, r.outputs());
    }
  } catch (const std::exception& e) {
    return failed(e.what());
  }

  std::size_t groundings = 0, collisions = 0;
  for (const SimEvent& e : r.state().events) {
    if (e.vessel != 0) continue;
    if (e.kind == "grounding") ++groundings;
    if (e.kind == "collision") ++collisions;
  }
  std::size_t reached = 0;
  double xte_sum = 0.0, xte_max = 0.0;
  std::vector<double> t_wp(shape.legs, NAN);
  const auto* nav = dynamic_cast<const NavigationController*>(r.controller(0));
  std::size_t nlegs = 0;
  if (nav != nullptr) {
    const std::vector<LegResult> legs = nav->legResults();
    nlegs = legs.size();
    for (std::size_t i = 0; i < legs.size(); ++i) {
      if (legs[i].reached) ++reached;
      if (i < t_wp.size() && legs[i].reached) t_wp[i] = legs[i].t_reached_s;
      xte_sum += legs[i].rms_xte_m;
      xte_max = std::max(xte_max, legs[i].max_xte_m);
    }
  }
  const VesselState& v = r.state().vessels.front();
  double final_error = NAN;
  if (!sc.vessels.front().control.mission.empty()) {
    const PointNed goal = resolveWaypoint(sc.vessels.front().control.mission.back().wp2, &r.model().georef);
    final_error = std::hypot(v.x_m - goal.x_m, v.y_m - goal.y_m);
  }

  row.push_back("ok");
  row.push_back("");
  row.push_back(num(r.timeSeconds()));
  row.push_back(shape.legs == 0 ? "" : (reached == shape.legs && groundings + collisions == 0 ? "1" : "0"));
  row.push_back(num(static_cast<std::uint64_t>(reached)));
  for (double t : t_wp) row.push_back(num(t));
  row.push_back(num(path_m));
  row.push_back(nlegs ? num(xte_sum / static_cast<double>(nlegs)) : "");
  row.push_back(nlegs ? num(xte_max) : "");
  row.push_back(num(energy));
  row.push_back(num(min_land));
  row.push_back(num(static_cast<std::uint64_t>(groundings)));
  row.push_back(num(static_cast<std::uint64_t>(collisions)));
  row.push_back(num(final_error));
  for (double c : cpa) row.push_back(num(c));
  for (double d : laser_first) row.push_back(num(d));
  for (double d : sonar_boat_first) row.push_back(num(d));
  for (double d : sonar_shallow_first) row.push_back(num(d));
  return row;
}

std::string csvLine(const std::vector<std::string>& fields) {
  std::string out;
  for (std::size_t i = 0; i < fields.size(); ++i) {
    if (i) out += ',';
    const std::string& f = fields[i];
    if (f.find_first_of(",\"\n\r") == std::string::npos) {
      out += f;
    } else {
      out += '"';
      for (char c : f) {
        if (c == '"') out += '"';
        out += (c == '\n' || c == '\r') ? ' ' : c;
      }
      out += '"';
    }
  }
  return out;
}

std::vector<std::string> parseCsvLine(const std::string& line) {
  std::vector<std::string> out;
  std::string cur;
  bool quoted = false;
  for (std::size_t i = 0; i < line.size(); ++i) {
    const char c = line[i];
    if (quoted) {
      if (c == '"' && i + 1 < line.size() && line[i + 1] == '"') {
        cur += '"';
        ++i;
      } else if (c == '"') {
        quoted = false;
      } else {
        cur += c;
      }
    } else if (c == '"') {
      quoted = true;
    } else if (c == ',') {
      out.push_back(std::move(cur));
      cur.clear();
    } else {
      cur += c;
    }
  }
  out.push_back(std::move(cur));
  return out;
}

std::string campaignSummaryJson(const std::vector<std::string>& columns, const std::vector<std::vector<std::string>>& rows) {
  nlohmann::ordered_json j;
  std::size_t status_col = columns.size();
  for (std::size_t c = 0; c < columns.size(); ++c)
    if (columns[c] == "status") status_col = c;
  std::map<std::string, std::size_t> by_status;
  for (const auto& r : rows) ++by_status[status_col < r.size() ? r[status_col] : ""];
  j["runs"] = rows.size();
  j["by_status"] = by_status;
  nlohmann::ordered_json stats = nlohmann::ordered_json::object();
  for (std::size_t c = 0; c < columns.size(); ++c) {
    if (columns[c] == "run" || columns[c] == "seed" || c == status_col || columns[c] == "error") continue;
    std::vector<double> v;
    bool numeric = true;
    for (const auto& r : rows) {
      if (status_col < r.size() && r[status_col] != "ok") continue;
      if (c >= r.size() || r[c].empty()) continue;
      double x = 0.0;
      const auto res = std::from_chars(r[c].data(), r[c].data() + r[c].size(), x);
      if (res.ec != std::errc() || res.ptr != r[c].data() + r[c].size()) {
        numeric = false;
        break;
      }
      v.push_back(x);
    }
    if (!numeric || v.empty()) continue;
    std::sort(v.begin(), v.end());
    double sum = 0.0;
    for (double x : v) sum += x;
    const double mean = sum / static_cast<double>(v.size());
    double ss = 0.0;
    for (double x : v) ss += (x - mean) * (x - mean);
    auto pct = [&](double q) {
      const double pos = q * static_cast<double>(v.size() - 1);
      const std::size_t lo = static_cast<std::size_t>(std::floor(pos));
      const std::size_t hi = std::min(lo + 1, v.size() - 1);
      return v[lo] + (pos - static_cast<double>(lo)) * (v[hi] - v[lo]);
    };
    stats[columns[c]] = {{"count", v.size()},
                         {"mean", mean},
                         {"std", v.size() > 1 ? std::sqrt(ss / static_cast<double>(v.size() - 1)) : 0.0},
                         {"min", v.front()},
                         {"p5", pct(0.05)},
                         {"p25", pct(0.25)},
                         {"p50", pct(0.5)},
                         {"p75", pct(0.75)},
                         {"p95", pct(0.95)},
                         {"max", v.back()}};
  }
  j["metrics"] = stats;
  return j.dump(2) + "\n";
}

}  // namespace asvsim

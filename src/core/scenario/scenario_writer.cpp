#include "asvsim/scenario/scenario_writer.hpp"

#include <stdexcept>

#include <yaml-cpp/yaml.h>

#include "asvsim/core/units.hpp"

namespace asvsim {
namespace {

YAML::Node flowMap(YAML::Node node, const VectorFieldParams& p) {
  if (!node.IsMap()) node = YAML::Node(YAML::NodeType::Map);
  node["mode"] = p.manual ? "manual" : "auto";
  node["speed_kn"] = mpsToKnots(p.manual_speed_mps);
  node.remove("from_deg");
  node["toward_deg"] = wrap360(radToDeg(p.manual_toward_rad));
  return node;
}

YAML::Node wavesMap(YAML::Node node, const WaveParams& w) {
  if (!node.IsMap()) node = YAML::Node(YAML::NodeType::Map);
  switch (w.mode) {
    case WaveParams::Mode::kOff: node["mode"] = "off"; break;
    case WaveParams::Mode::kFromWind: node["mode"] = "from_wind"; break;
    case WaveParams::Mode::kManual: node["mode"] = "manual"; break;
    case WaveParams::Mode::kIrregular: return node;  // the base's irregular sea stands as written
  }
  node["depth_m"] = w.depth_m;
  // outside manual mode a zero period or length is out of range (0, max]: leave them out
  const bool manual = w.mode == WaveParams::Mode::kManual;
  const auto put = [&](const char* key, double v) {
    if (manual || v > 0.0) node[key] = v;
    else node.remove(key);
  };
  put("amplitude_m", w.amplitude_m);
  put("period_s", w.period_s);
  put("length_m", w.length_m);
  node.remove("from_deg");
  node["toward_deg"] = wrap360(radToDeg(w.toward_rad));
  return node;
}

}  // namespace

std::string writeScenarioYaml(const std::string& base_yaml, const ScenarioEdits& edits) {
  YAML::Node root = base_yaml.empty() ? YAML::Node(YAML::NodeType::Map) : YAML::Load(base_yaml);
  if (root.IsNull()) root = YAML::Node(YAML::NodeType::Map);
  if (!root.IsMap()) throw std::invalid_argument("writeScenarioYaml: the base scenario is not a YAML map");

  YAML::Node world = root["world"];
  if (!world.IsMap()) world = YAML::Node(YAML::NodeType::Map);
  if (edits.map) world["map"] = *edits.map;
  YAML::Node boats(YAML::NodeType::Sequence);
  for (const BoatDef& b : edits.boats) {
    YAML::Node n(YAML::NodeType::Map);
    n.SetStyle(YAML::EmitterStyle::Flow);
    if (b.hasRoute()) {
      // the route as defined: the boat starts at its first point again
      YAML::Node route(YAML::NodeType::Map);
      YAML::Node points(YAML::NodeType::Sequence);
      for (const RoutePoint& p : b.route.points) {
        YAML::Node pn(YAML::NodeType::Map);
        pn["x_m"] = p.x_m;
        pn["y_m"] = p.y_m;
        pn["speed_mps"] = p.speed_mps;
        points.push_back(pn);
      }
      route["points"] = points;
      route["loop"] = b.route.loop;
      n["route"] = route;
    } else {
      n["x_m"] = b.x_m;
      n["y_m"] = b.y_m;
      n["heading_deg"] = wrap360(radToDeg(b.heading_rad));
      n["speed_mps"] = b.speed_mps;
    }
    n["length_m"] = b.length_m;
    n["width_m"] = b.width_m;
    n["height_m"] = b.height_m;
    n["draft_m"] = b.draft_m;
    if (b.conduct != BoatConduct::kPlain) n["conduct"] = boatConductName(b.conduct);
    boats.push_back(n);
  }
  world["boats"] = boats;
  YAML::Node shallows(YAML::NodeType::Sequence);
  for (const ShallowDef& s : edits.shallows) {
    YAML::Node n(YAML::NodeType::Map);
    n.SetStyle(YAML::EmitterStyle::Flow);
    n["x_m"] = s.x_m;
    n["y_m"] = s.y_m;
    n["axis_deg"] = wrap360(radToDeg(s.axis_rad));
    n["length_m"] = s.length_m;
    n["width_m"] = s.width_m;
    n["depth_m"] = s.depth_m;
    shallows.push_back(n);
  }
  world["shallows"] = shallows;
  root["world"] = world;

  YAML::Node env = root["environment"];
  if (!env.IsMap()) env = YAML::Node(YAML::NodeType::Map);
  env["current"] = flowMap(env["current"], edits.environment.current);
  env["wind"] = flowMap(env["wind"], edits.environment.wind);
  env["waves"] = wavesMap(env["waves"], edits.environment.waves);
  root["environment"] = env;

  if (!edits.vessel_starts.empty()) {
    const auto putInitial = [](YAML::Node vessel, const InitialPose& p) {
      YAML::Node n(YAML::NodeType::Map);
      n.SetStyle(YAML::EmitterStyle::Flow);
      n["x_m"] = p.x_m;
      n["y_m"] = p.y_m;
      n["heading_deg"] = wrap360(radToDeg(p.heading_rad));
      n["speed_mps"] = p.u_mps;
      vessel["initial"] = n;  // replaces lat_deg/lon_deg too
    };
    YAML::Node one = root["vessel"];
    YAML::Node list = root["vessels"];
    if (one.IsMap()) {
      putInitial(one, edits.vessel_starts.front());
    } else if (list.IsSequence()) {
      if (list.size() != edits.vessel_starts.size())
        throw std::invalid_argument("writeScenarioYaml: " + std::to_string(edits.vessel_starts.size()) +
                                    " vessel starts for a scenario with " + std::to_string(list.size()) + " vessels");
      for (std::size_t i = 0; i < list.size(); ++i) putInitial(list[i], edits.vessel_starts[i]);
    } else {
      // all defaults: the one vessel
      YAML::Node v(YAML::NodeType::Map);
      putInitial(v, edits.vessel_starts.front());
      root["vessel"] = v;
    }
  }

  YAML::Emitter out;
  out.SetDoublePrecision(17);
  out << root;
  return std::string(out.c_str()) + "\n";
}

}  // namespace asvsim

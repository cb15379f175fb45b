#include "asvsim/sim/simulation.hpp"

#include <algorithm>
#include <bit>
#include <cmath>
#include <stdexcept>

#include "asvsim/core/units.hpp"
#include "asvsim/scenario/scenario.hpp"
#include "asvsim/world/collision.hpp"

namespace asvsim {

std::shared_ptr<const LandMap> openSeaMap(const Georef& georef, double half_size_m) {
  return std::make_shared<const LandMap>(
      makeMapFromRings({}, Box2{-half_size_m, -half_size_m, half_size_m, half_size_m}, MapOptions{}, georef));
}

namespace {
const std::shared_ptr<const LandMap>& placeholderMap() {
  static const std::shared_ptr<const LandMap> map = openSeaMap(Georef{}, 100.0);
  return map;
}
}  // namespace

SimState::SimState() : world(placeholderMap()) {}

VesselPose vesselPose(const VesselState& s) {
  return {s.x_m, s.y_m, s.psi_rad, s.roll_rad, s.pitch_rad, s.heave_m, s.vn_mps, s.ve_mps};
}

SimModel makeModel(const Scenario& scenario) {
  SimModel m;
  m.physics_step_ns = secondsToNs(scenario.physics_step_s);
  m.control_period_ns = secondsToNs(scenario.control_period_s);
  if (m.physics_step_ns <= 0 || m.control_period_ns % m.physics_step_ns != 0) {
    throw std::invalid_argument("control period must be a whole multiple of the physics step");
  }
  m.georef = Georef(scenario.origin);
  m.environment = scenario.environment;
  m.environment.seed = scenario.seed;
  m.map = scenario.world.map ? scenario.world.map : openSeaMap(m.georef);
  for (const VesselConfig& v : scenario.vessels) {
    m.vessels.push_back(v.params);
    m.sensors.push_back(v.sensors);
  }
  m.record_laser = scenario.outputs.record_laser;
  m.record_sonar = scenario.outputs.record_sonar;
  return m;
}

namespace {
void waveResponse(const WaveState& waves, VesselState& s);
}  // namespace

SimState makeInitialState(const SimModel& model, const Scenario& scenario) {
  SimState s;
  s.environment = makeEnvironmentState(model.environment);
  s.world = World(model.map);
  for (const BoatDef& b : scenario.world.boats) s.world.addBoat(b);
  for (const ShallowDef& sh : scenario.world.shallows) s.world.addShallow(sh);
  for (const VesselConfig& v : scenario.vessels) {
    VesselState vs;
    vs.x_m = v.initial.x_m;
    vs.y_m = v.initial.y_m;
    vs.psi_rad = wrapTwoPi(v.initial.heading_rad);
    vs.nu_r.u = v.initial.u_mps;
    vs.uflow_mps = v.initial.u_mps;
    s.vessels.push_back(vs);
  }
  s.commands.resize(s.vessels.size());
  // the wave system and the derived velocities are valid from t = 0
  const double x0 = s.vessels.empty() ? 0.0 : s.vessels.front().x_m;
  const double y0 = s.vessels.empty() ? 0.0 : s.vessels.front().y_m;
  stepEnvironment(model.environment, s.environment, 0.0, 0.0, x0, y0);
  for (std::size_t i = 0; i < s.vessels.size(); ++i) {
    VesselState& vs = s.vessels[i];
    const VelocityNed c = currentAt(model, s, vs.x_m, vs.y_m);
    const VesselDerivative d = vesselDerivative(model.vessels[i], vs, c);
    vs.vn_mps = d.dx;
    vs.ve_mps = d.dy;
    waveResponse(s.environment.waves, vs);
    s.sensors.push_back(makeSensorSuiteState(model.sensors[i], model.environment.seed, i));
    stepSensors(model.sensors[i], s.sensors.back(), s.world, s.environment.waves, vesselPose(vs), 0,
                model.record_laser || model.record_sonar);
  }
  s.world.stepTraffic(s.environment.waves, 0.0);
  return s;
}

VelocityNed currentAt(const SimModel& model, const SimState& state, double x_m, double y_m) {
  return sampleField(model.environment.current, state.environment.current_arrows, x_m, y_m);
}

VelocityNed windAt(const SimModel& model, const SimState& state, double x_m, double y_m) {
  return sampleField(model.environment.wind, state.environment.wind_arrows, x_m, y_m);
}

VesselDerivative vesselDerivative(const VesselParams& p, const VesselState& s, const VelocityNed& current) {
  const double c = std::cos(s.psi_rad), sn = std::sin(s.psi_rad);
  VesselDerivative d;
  // kinematics in NED: body velocity through the water rotated to the world, plus the current
  d.dx = c * s.nu_r.u - sn * s.nu_r.v + current.vn_mps;
  d.dy = sn * s.nu_r.u + c * s.nu_r.v + current.ve_mps;
  d.dpsi = s.nu_r.r;
  d.dnu = accelerations(p.dynamics, s.nu_r, s.actuators);
  return d;
}

namespace {

void waveResponse(const WaveState& waves, VesselState& s) {
  double gx = 0.0, gy = 0.0;
  waveSlope(waves, s.x_m, s.y_m, gx, gy);
  // slope along the body axes; the hull lies on the surface (seed 3.3.2.2)
  const double c = std::cos(s.psi_rad), sn = std::sin(s.psi_rad);
  const double slope_fwd = c * gx + sn * gy;
  const double slope_stbd = -sn * gx + c * gy;
  s.pitch_rad = std::atan(slope_fwd);   // surface rising ahead lifts the bow
  s.roll_rad = -std::atan(slope_stbd);  // surface rising to starboard lifts starboard: port down
  s.heave_m = waveElevation(waves, s.x_m, s.y_m);
}

void flowmeter(const FlowmeterParams& p, double t_s, VesselState& s) {
  if (t_s + 1e-12 < s.flow_next_s) return;
  s.uflow_mps = s.nu_r.u;
  const double speed = std::abs(s.nu_r.u);
  const double interval = speed > 1e-9 ? p.distance_per_reading_m / speed : p.max_interval_s;
  s.flow_next_s = t_s + std::clamp(interval, p.min_interval_s, p.max_interval_s);
}

// a hull that touches land, a boat or a shallow stops there; the first contact is logged
void checkContacts(const VesselParams& p, std::size_t vessel, double t_s, const World& world, VesselState& s,
                   std::vector<SimEvent>& events) {
  const HullFootprint hull{p.hull.length_m, p.hull.beam_m, p.hull.draft_m};
  const std::vector<Contact> contacts = hullContacts(world, hull, s.x_m, s.y_m, s.psi_rad);
  if (contacts.empty()) return;
  const Contact& c = contacts.front();
  SimEvent e;
  e.t_s = t_s;
  e.vessel = vessel;
  e.x_m = c.point.x;
  e.y_m = c.point.y;
  switch (c.kind) {
    case ContactKind::kLand:
      e.kind = "grounding";
      e.other = "land";
      break;
    case ContactKind::kShallow:
      e.kind = "grounding";
      e.other = "shallow " + std::to_string(c.shallow.index);
      break;
    case ContactKind::kBoat:
      e.kind = "collision";
      e.other = "boat " + std::to_string(c.boat.index);
      break;
  }
  events.push_back(std::move(e));
  s.stopped = true;
  s.nu_r = {};
  s.nu_r_dot = {};
  s.vn_mps = s.ve_mps = 0.0;
}

}  // namespace

void step(const SimModel& model, SimState& state) {
  const double dt = nsToSeconds(model.physics_step_ns);
  const SimTimeNs t_next = state.t_ns + model.physics_step_ns;
  const double t_next_s = nsToSeconds(t_next);

  // environment: fields advance, the wave system follows the wind at the first vessel
  const double xr = state.vessels.empty() ? 0.0 : state.vessels.front().x_m;
  const double yr = state.vessels.empty() ? 0.0 : state.vessels.front().y_m;
  stepEnvironment(model.environment, state.environment, t_next_s, dt, xr, yr);

  for (std::size_t i = 0; i < state.vessels.size(); ++i) {
    const VesselParams& p = model.vessels[i];
    VesselState& s = state.vessels[i];
    // actuators, then the hull with the actuators held over the step
    stepActuators(p.actuators, state.commands[i], dt, s.actuators);
    if (s.stopped) {
      s.nu_r = {};
      s.nu_r_dot = {};
      s.vn_mps = s.ve_mps = 0.0;
    } else {
      // a manual current is uniform: one evaluation serves every RK4 stage
      const bool uniform = model.environment.current.manual;
      const VelocityNed uniform_current = uniform ? currentAt(model, state, s.x_m, s.y_m) : VelocityNed{};
      auto current_at = [&](double x, double y) { return uniform ? uniform_current : currentAt(model, state, x, y); };
      integrateVesselRk4(p, s, dt, current_at);
      const VesselDerivative d = vesselDerivative(p, s, current_at(s.x_m, s.y_m));
      s.nu_r_dot = d.dnu;
      s.vn_mps = d.dx;
      s.ve_mps = d.dy;
    }
    waveResponse(state.environment.waves, s);
    flowmeter(p.flowmeter, t_next_s, s);
  }

  // traffic, then what the vessels touch and see
  state.world.stepTraffic(state.environment.waves, dt);
  for (std::size_t i = 0; i < state.vessels.size(); ++i) {
    VesselState& s = state.vessels[i];
    if (!s.stopped) checkContacts(model.vessels[i], i, t_next_s, state.world, s, state.events);
    stepSensors(model.sensors[i], state.sensors[i], state.world, state.environment.waves, vesselPose(s), t_next,
                model.record_laser || model.record_sonar);
  }
  state.t_ns = t_next;
  ++state.steps;
}

namespace {

struct Fnv {
  std::uint64_t h = 1469598103934665603ull;
  void bytes(std::uint64_t v) {
    for (int i = 0; i < 8; ++i) {
      h ^= (v >> (8 * i)) & 0xffu;
      h *= 1099511628211ull;
    }
  }
  void num(double d) { bytes(std::bit_cast<std::uint64_t>(d)); }
  void num(std::int64_t i) { bytes(static_cast<std::uint64_t>(i)); }
};

}  // namespace

std::uint64_t stateHash(const SimState& state) {
  Fnv f;
  f.num(state.t_ns);
  for (const Arrow& a : state.environment.current_arrows) {
    f.num(a.speed_mps);
    f.num(a.toward_rad);
  }
  for (const Arrow& a : state.environment.wind_arrows) {
    f.num(a.speed_mps);
    f.num(a.toward_rad);
  }
  const WaveState& w = state.environment.waves;
  for (double d : {w.amplitude_m, w.period_s, w.length_m, w.toward_rad, w.phase_rad}) f.num(d);
  for (const VesselState& s : state.vessels) {
    for (double d : {s.x_m, s.y_m, s.psi_rad, s.nu_r.u, s.nu_r.v, s.nu_r.r, s.nu_r_dot.u, s.nu_r_dot.v, s.nu_r_dot.r,
                     s.vn_mps, s.ve_mps, s.actuators.rudder_rad, s.actuators.nL_rpm, s.actuators.nR_rpm, s.uflow_mps,
                     s.flow_next_s, s.pitch_rad, s.roll_rad, s.heave_m}) {
      f.num(d);
    }
    f.num(static_cast<std::int64_t>(s.stopped));
  }
  state.world.forEachBoat([&](const Boat& b, BoatId) {
    for (double d : {b.state.x_m, b.state.y_m, b.state.heading_rad, b.state.heave_m}) f.num(d);
  });
  for (const SensorSuiteState& ss : state.sensors) {
    f.num(static_cast<std::int64_t>(ss.laser_scans));
    for (std::uint32_t r : ss.laser.ranges_mm) f.num(static_cast<std::int64_t>(r));
    f.num(static_cast<std::int64_t>(ss.sonar_pings));
    for (std::uint8_t b : ss.sonar.matrix) f.num(static_cast<std::int64_t>(b));
    for (double d : {ss.gps.position.lat_deg, ss.gps.position.lon_deg, ss.compass_rad, ss.depth_m}) f.num(d);
  }
  for (const SimEvent& e : state.events) {
    f.num(e.t_s);
    f.num(e.x_m);
    f.num(e.y_m);
  }
  return f.h;
}

}  // namespace asvsim

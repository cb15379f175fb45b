#include "sim_worker.hpp"

#include <algorithm>
#include <cmath>
#include <exception>

#include <QTimer>

#include "asvsim/core/units.hpp"

namespace asvsim::gui {
namespace {

using Clock = std::chrono::steady_clock;

double secondsBetween(Clock::time_point a, Clock::time_point b) { return std::chrono::duration<double>(b - a).count(); }

/// The arrows as drawn: the state's automatic field, or the uniform manual
/// value at the field's grid points.
std::vector<Arrow> fieldArrows(const VectorFieldParams& p, const std::vector<Arrow>& state_arrows) {
  if (!p.manual) return state_arrows;
  std::vector<Arrow> out;
  out.reserve(static_cast<std::size_t>(p.rows * p.cols));
  for (int r = 0; r < p.rows; ++r)
    for (int c = 0; c < p.cols; ++c)
      out.push_back({p.origin_x_m + r * p.spacing_m, p.origin_y_m + c * p.spacing_m, p.manual_speed_mps, p.manual_toward_rad});
  return out;
}

}  // namespace

SimWorker::SimWorker(Scenario scenario, std::string yaml_text)
    : scenario_(std::move(scenario)), yaml_text_(std::move(yaml_text)), commands_(new CallQueue(this)) {
  rebuild();
  publish();
}

SimWorker::~SimWorker() = default;

void SimWorker::rebuild() {
  run_ = std::make_unique<ScenarioRun>(scenario_);
  const std::size_t n = run_->model().vessels.size();
  gui_nav_.clear();
  gui_nav_.resize(n);
  tracks_.assign(n, {});
  history_.clear();
  next_history_s_ = 0.0;
  moves_.clear();
  moves_received_ = 0;
  leg_reported_.clear();
  gui_events_.clear();
  // the scenario's own mission (vessel 0) is drawn from the start
  if (!scenario_.vessels.empty() && scenario_.vessels[0].control.mode == ControlConfig::Mode::kNavigation) {
    for (const MoveTo& m : scenario_.vessels[0].control.mission) {
      if (m.flag == MoveToFlag::kNewWp) moves_.clear();
      WaypointView v;
      v.mode = m.mode;
      v.wp1 = resolveWaypoint(m.wp1, &run_->model().georef);
      v.wp2 = resolveWaypoint(m.wp2, &run_->model().georef);
      v.tolerance_m = m.params ? m.params->tolerance_m : scenario_.vessels[0].control.navigation.defaults.tolerance_m;
      moves_.push_back({moves_received_++, v});
    }
  }
  running_ = false;
  dirty_ = true;
}

void SimWorker::post(std::function<void(SimWorker&)> command) {
  commands_->post([this, c = std::move(command)] {
    c(*this);
    dirty_ = true;
  });
}

void SimWorker::postAndWait(std::function<void(SimWorker&)> command) {
  commands_->postAndWait([this, c = std::move(command)] {
    c(*this);
    dirty_ = true;
  });
}

void SimWorker::say(const QString& text) {
  if (message_sink_) message_sink_(text);
}

SnapshotPtr SimWorker::latest() const {
  std::lock_guard<std::mutex> lock(snapshot_mutex_);
  return snapshot_;
}

void SimWorker::addBoat(const BoatDef& def) {
  post([def](SimWorker& w) {
    try {
      w.run().mutableState().world.addBoat(def);
    } catch (const std::exception& e) {
      w.say(QString("boat not added: %1").arg(e.what()));
    }
  });
}

void SimWorker::moveBoat(BoatId id, double x_m, double y_m) {
  post([id, x_m, y_m](SimWorker& w) {
    World& world = w.run().mutableState().world;
    if (!world.contains(id)) return;
    const Boat& b = world.boat(id);
    if (!world.map().inBounds({x_m, y_m})) return;
    world.moveBoat(id, x_m, y_m, b.state.heading_rad);
  });
}

void SimWorker::addShallow(const ShallowDef& def) {
  post([def](SimWorker& w) {
    try {
      w.run().mutableState().world.addShallow(def);
    } catch (const std::exception& e) {
      w.say(QString("shallow not added: %1").arg(e.what()));
    }
  });
}

void SimWorker::setWind(const FieldEdit& e) {
  post([e](SimWorker& w) {
    if (auto err = w.run().applyWindEdit(e)) w.say(QString::fromStdString(err->field + ": " + err->message));
  });
}

void SimWorker::setCurrent(const FieldEdit& e) {
  post([e](SimWorker& w) {
    if (auto err = w.run().applyCurrentEdit(e)) w.say(QString::fromStdString(err->field + ": " + err->message));
  });
}

void SimWorker::setWaves(const WaveEdit& e) {
  post([e](SimWorker& w) {
    if (auto err = w.run().applyWaveEdit(e)) w.say(QString::fromStdString(err->field + ": " + err->message));
  });
}

void SimWorker::sendMoveTo(std::size_t vessel, const MoveTo& m) {
  post([vessel, m](SimWorker& w) {
    ScenarioRun& run = w.run();
    if (vessel >= run.model().vessels.size()) return;
    auto* nav = dynamic_cast<NavigationController*>(run.mutableController(vessel));
    if (nav == nullptr) {
      // the scenario steers this vessel otherwise: the GUI's navigation takes it over
      if (!w.gui_nav_[vessel]) {
        const VesselConfig& vc = w.scenario_.vessels[vessel];
        std::shared_ptr<const LandMap> map = run.model().map;
        w.gui_nav_[vessel] = std::make_unique<NavigationController>(
            vc.control.navigation, vc.control.gains, std::vector<MoveTo>{}, run.model().georef,
            [map](double x, double y) { return !map->isLand({x, y}); });
        if (vessel == 0) {
          w.moves_.clear();
          w.moves_received_ = 0;
          w.leg_reported_.clear();
        }
      }
      nav = w.gui_nav_[vessel].get();
    }
    try {
      nav->send(m);
    } catch (const std::exception& e) {
      w.say(QString("moveTo rejected: %1").arg(e.what()));
      return;
    }
    if (vessel == 0) {
      if (m.flag == MoveToFlag::kNewWp) w.moves_.clear();
      WaypointView v;
      v.mode = m.mode;
      v.wp1 = resolveWaypoint(m.wp1, &run.model().georef);
      v.wp2 = resolveWaypoint(m.wp2, &run.model().georef);
      v.tolerance_m = m.params ? m.params->tolerance_m : w.scenario_.vessels[0].control.navigation.defaults.tolerance_m;
      w.moves_.push_back({w.moves_received_++, v});
    }
  });
}

void SimWorker::setRecording(const std::string& csv_path) {
  post([csv_path](SimWorker& w) {
    if (w.recorder_) {
      w.recorder_->flush();
      w.recorder_.reset();
      w.say(QString("recording stopped: %1").arg(QString::fromStdString(w.recording_path_)));
      w.recording_path_.clear();
    }
    if (csv_path.empty()) return;
    try {
      w.recorder_ = std::make_unique<CsvTimeseriesWriter>(csv_path);
      w.recording_path_ = csv_path;
      for (std::size_t i = 0; i < std::min<std::size_t>(1, w.run().model().vessels.size()); ++i)
        w.recorder_->write(w.run().sample(i));
      w.say(QString("recording to %1").arg(QString::fromStdString(csv_path)));
    } catch (const std::exception& e) {
      w.say(QString("recording failed: %1").arg(e.what()));
    }
  });
}

void SimWorker::load(Scenario scenario, std::string yaml_text) {
  auto holder = std::make_shared<std::pair<Scenario, std::string>>(std::move(scenario), std::move(yaml_text));
  post([holder](SimWorker& w) {
    w.scenario_ = std::move(holder->first);
    w.yaml_text_ = std::move(holder->second);
    w.rebuild();
  });
}

void SimWorker::init() {
  if (timer_ != nullptr) return;
  timer_ = new QTimer(this);
  timer_->setTimerType(Qt::PreciseTimer);
  connect(timer_, &QTimer::timeout, this, &SimWorker::tick);
  timer_->start(5);
  last_publish_ = Clock::now();
}

void SimWorker::shutdown() {
  if (timer_ != nullptr) timer_->stop();
  if (recorder_) recorder_->flush();
}

void SimWorker::reanchor() {
  anchor_wall_ = Clock::now();
  anchor_sim_s_ = run_->timeSeconds();
}

void SimWorker::start() {
  if (run_->done()) return;
  running_ = true;
  reanchor();
  rt_wall_s_ = 0.0;
  rt_sim_s_ = 0.0;
  dirty_ = true;
}

void SimWorker::pause() {
  running_ = false;
  dirty_ = true;
}

void SimWorker::stepOnce() {
  running_ = false;
  applyCommands();
  if (!run_->done()) stepOne();
  publish();
}

void SimWorker::setSpeed(double factor) {
  speed_ = std::max(0.0, factor);
  reanchor();
  dirty_ = true;
}

void SimWorker::reset() {
  if (recorder_) recorder_->flush();
  rebuild();
  publish();
}

void SimWorker::runFor(double seconds) {
  applyCommands();
  const double until = run_->timeSeconds() + seconds;
  while (!run_->done() && run_->timeSeconds() + 1e-9 < until) {
    stepOne();
    applyCommands();
  }
  publish();
}

void SimWorker::applyCommands() { commands_->drain(); }

void SimWorker::stepOne() {
  ScenarioRun& run = *run_;
  const double dt = nsToSeconds(run.model().control_period_ns);
  for (std::size_t v = 0; v < gui_nav_.size(); ++v) {
    if (!gui_nav_[v]) continue;
    const ControllerInput in{run.timeSeconds(), dt, &run.model().vessels[v], &run.state().vessels[v]};
    run.setCommandOverride(v, gui_nav_[v]->update(in));
  }
  run.stepControlPeriod();
  dirty_ = true;
  const double t = run.timeSeconds();
  for (std::size_t v = 0; v < tracks_.size(); ++v) {
    const VesselState& s = run.state().vessels[v];
    const Vec2 p{s.x_m, s.y_m};
    if (tracks_[v].empty() || std::hypot(p.x - tracks_[v].back().x, p.y - tracks_[v].back().y) > 0.5) tracks_[v].push_back(p);
  }
  if (!run.model().vessels.empty()) {
    if (recorder_) recorder_->write(run.sample(0));
    if (t + 1e-9 >= next_history_s_) {
      const Sample s = run.sample(0);
      history_.push_back({s.t_s, s.sog_mps, s.u_mps, s.heading_deg, s.course_deg, s.nl_rpm, s.nr_rpm, s.rudder_deg});
      if (history_.size() > 20000) history_.erase(history_.begin(), history_.begin() + 10000);
      next_history_s_ = t + 0.25;
    }
  }
}

void SimWorker::tick() {
  applyCommands();
  const Clock::time_point now = Clock::now();
  if (running_) {
    const double sim0 = run_->timeSeconds();
    const Clock::time_point budget_end = now + std::chrono::milliseconds(25);
    if (speed_ > 0.0) {
      double target = anchor_sim_s_ + speed_ * secondsBetween(anchor_wall_, now);
      // more than a second behind: the CPU cannot keep up, drop the debt rather than race
      if (target - sim0 > std::max(1.0, speed_)) {
        reanchor();
        target = sim0;
      }
      while (!run_->done() && run_->timeSeconds() + 1e-9 < target && Clock::now() < budget_end) stepOne();
    } else {
      while (!run_->done() && Clock::now() < budget_end) stepOne();
    }
    const Clock::time_point after = Clock::now();
    rt_wall_s_ += secondsBetween(now, after) + 0.005;
    rt_sim_s_ += run_->timeSeconds() - sim0;
    if (rt_wall_s_ > 1.0) {
      realtime_factor_ = rt_sim_s_ / rt_wall_s_;
      rt_wall_s_ = rt_sim_s_ = 0.0;
    }
    if (run_->done()) {
      running_ = false;
      say(QString("end of the run at t = %1 s").arg(run_->timeSeconds(), 0, 'f', 1));
    }
  }
  if (dirty_ && (!running_ || secondsBetween(last_publish_, Clock::now()) >= 0.033)) publish();
}

void SimWorker::publish() {
  const ScenarioRun& run = *run_;
  const SimModel& model = run.model();
  const SimState& state = run.state();
  auto s = std::make_shared<Snapshot>();
  s->serial = ++serial_;
  s->scenario_name = scenario_.name;
  s->t_s = run.timeSeconds();
  s->duration_s = scenario_.duration_s;
  s->running = running_;
  s->speed_factor = speed_;
  s->realtime_factor = realtime_factor_;
  s->recording = recorder_ != nullptr;
  s->recording_path = recording_path_;
  s->map = model.map;
  s->georef = model.georef;
  for (std::size_t v = 0; v < model.vessels.size(); ++v) {
    VesselView vv;
    vv.name = model.vessels[v].name;
    vv.length_m = model.vessels[v].hull.length_m;
    vv.beam_m = model.vessels[v].hull.beam_m;
    vv.sample = run.sample(v);
    vv.track = tracks_[v];
    s->vessels.push_back(std::move(vv));
  }
  state.world.forEachBoat([&](const Boat& b, BoatId id) { s->boats.push_back({id, b.def, b.state, b.hull}); });
  state.world.forEachShallow([&](const ShallowDef& d, ShallowId id) { s->shallows.push_back({id, d}); });
  s->environment = model.environment;
  s->current_arrows = fieldArrows(model.environment.current, state.environment.current_arrows);
  s->wind_arrows = fieldArrows(model.environment.wind, state.environment.wind_arrows);
  s->waves = state.environment.waves;
  if (!model.sensors.empty()) {
    const SensorSuiteParams& sp = model.sensors[0];
    const SensorSuiteState& ss = state.sensors[0];
    s->laser = sp.laser;
    if (sp.laser) s->laser_scan = ss.laser;
    s->sonar = sp.sonar;
    if (sp.sonar) {
      s->sonar_matrix = ss.sonar.matrix;
      s->sonar_line = ss.sonar_pings > 0 ? ss.sonar_ping.line : -1;
      s->sonar_range_m = ss.sonar_pings > 0 ? ss.sonar_ping.range_m : sp.sonar->range_slow_m;
    }
  }

  // the mission of vessel 0 and its reached legs
  const NavigationController* nav = nullptr;
  if (!model.vessels.empty()) {
    nav = gui_nav_[0] ? gui_nav_[0].get() : dynamic_cast<const NavigationController*>(run.controller(0));
  }
  if (nav != nullptr) {
    const std::vector<LegResult> legs = nav->legResults();
    if (leg_reported_.size() < moves_received_) leg_reported_.resize(moves_received_, false);
    for (const LegResult& leg : legs) {
      for (MoveRecord& m : moves_)
        if (m.index == leg.index) {
          m.view.reached = leg.reached;
          m.view.active = !leg.finished;
        }
      if (leg.reached && leg.index < leg_reported_.size() && !leg_reported_[leg.index]) {
        leg_reported_[leg.index] = true;
        gui_events_.push_back(waypointReachedEvent(leg.index, leg.t_reached_s, leg.wp2));
      }
    }
  }
  for (const MoveRecord& m : moves_) s->waypoints.push_back(m.view);

  s->events = state.events;
  s->events.insert(s->events.end(), gui_events_.begin(), gui_events_.end());
  std::stable_sort(s->events.begin(), s->events.end(), [](const SimEvent& a, const SimEvent& b) { return a.t_s < b.t_s; });
  if (s->events.size() > 500) s->events.erase(s->events.begin(), s->events.end() - 500);
  const std::size_t hist_n = std::min<std::size_t>(history_.size(), 2400);
  s->history.assign(history_.end() - static_cast<std::ptrdiff_t>(hist_n), history_.end());

  {
    std::lock_guard<std::mutex> lock(snapshot_mutex_);
    snapshot_ = std::move(s);
  }
  dirty_ = false;
  last_publish_ = Clock::now();
}

}  // namespace asvsim::gui

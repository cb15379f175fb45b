#include "asvsim/sim/world_edit.hpp"

#include <cmath>
#include <cstdio>

#include "asvsim/core/format.hpp"
#include "asvsim/core/units.hpp"

namespace asvsim {
namespace {

std::string fmt(double v) { return formatNumber(v); }

std::optional<WorldEditError> checkRange(const char* field, const std::optional<double>& v, double lo, double hi,
                                         bool lo_open = false) {
  if (!v) return std::nullopt;
  const double x = *v;
  const bool ok = std::isfinite(x) && (lo_open ? x > lo : x >= lo) && x <= hi;
  if (ok) return std::nullopt;
  return WorldEditError{field, std::string("expected a number in ") + (lo_open ? "(" : "[") + fmt(lo) + ", " + fmt(hi) +
                                   "], found " + fmt(x)};
}

std::optional<WorldEditError> checkAngle(const char* field, const std::optional<double>& v) {
  if (!v || std::isfinite(*v)) return std::nullopt;
  return WorldEditError{field, "expected a finite angle in degrees"};
}

std::optional<WorldEditError> validateField(const FieldEdit& e, double max_kn) {
  if (auto err = checkRange("speed_kn", e.speed_kn, 0.0, max_kn)) return err;
  return checkAngle("toward_deg", e.toward_deg);
}

// an automatic field that started manual has no arrows: seed them as the scenario would have
void ensureArrows(const VectorFieldParams& p, std::vector<Arrow>& arrows, Rng& rng, double& next_update_s,
                  bool is_current, const EnvironmentParams& env, double t_s) {
  if (p.manual || !arrows.empty()) return;
  EnvironmentParams copy = env;
  EnvironmentState fresh = makeEnvironmentState(copy);
  arrows = is_current ? fresh.current_arrows : fresh.wind_arrows;
  rng = is_current ? fresh.current_rng : fresh.wind_rng;
  next_update_s = t_s + p.update_period_s;
}

}  // namespace

std::optional<WorldEditError> validateCurrentEdit(const FieldEdit& e) {
  return validateField(e, kMaxCurrentSpeedKn);
}
std::optional<WorldEditError> validateWindEdit(const FieldEdit& e) {
  return validateField(e, kMaxWindSpeedKn);
}

std::optional<WorldEditError> validateWaveEdit(const WaveEdit& e) {
  if (auto err = checkRange("amplitude_m", e.amplitude_m, 0.0, kMaxWaveAmplitudeM)) return err;
  if (auto err = checkRange("period_s", e.period_s, 0.0, kMaxWavePeriodS, true)) return err;
  if (auto err = checkRange("length_m", e.length_m, 0.0, kMaxWaveLengthM, true)) return err;
  if (auto err = checkAngle("toward_deg", e.toward_deg)) return err;
  if (e.length_m && !e.period_s) return WorldEditError{"period_s", "expected period_s with length_m, found none"};
  return std::nullopt;
}

std::optional<WorldEditError> applyCurrentEdit(SimModel& model, SimState& state, const FieldEdit& e) {
  if (auto err = validateCurrentEdit(e)) return err;
  VectorFieldParams& p = model.environment.current;
  p.manual = e.manual;
  if (e.speed_kn) p.manual_speed_mps = knotsToMps(*e.speed_kn);
  if (e.toward_deg) p.manual_toward_rad = degToRad(wrap360(*e.toward_deg));
  ensureArrows(p, state.environment.current_arrows, state.environment.current_rng,
               state.environment.next_current_update_s, true, model.environment, nsToSeconds(state.t_ns));
  return std::nullopt;
}

std::optional<WorldEditError> applyWindEdit(SimModel& model, SimState& state, const FieldEdit& e) {
  if (auto err = validateWindEdit(e)) return err;
  VectorFieldParams& p = model.environment.wind;
  p.manual = e.manual;
  if (e.speed_kn) p.manual_speed_mps = knotsToMps(*e.speed_kn);
  if (e.toward_deg) p.manual_toward_rad = degToRad(wrap360(*e.toward_deg));
  ensureArrows(p, state.environment.wind_arrows, state.environment.wind_rng, state.environment.next_wind_update_s,
               false, model.environment, nsToSeconds(state.t_ns));
  return std::nullopt;
}

std::optional<WorldEditError> applyWaveEdit(SimModel& model, SimState&, const WaveEdit& e) {
  if (auto err = validateWaveEdit(e)) return err;
  WaveParams& w = model.environment.waves;
  w.mode = e.mode;
  if (e.amplitude_m) w.amplitude_m = *e.amplitude_m;
  if (e.period_s) {
    w.period_s = *e.period_s;
    w.length_m = e.length_m ? *e.length_m : huntWaveLength(*e.period_s, w.depth_m);
  }
  if (e.toward_deg) w.toward_rad = degToRad(wrap360(*e.toward_deg));
  return std::nullopt;
}

}  // namespace asvsim

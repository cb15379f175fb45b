#include "asvsim/sim/faults.hpp"

#include "asvsim/core/format.hpp"
#include <cmath>
#include <cstdio>

namespace asvsim {

const char* faultKindName(FaultKind kind) {
  switch (kind) {
    case FaultKind::kPropellerStuck: return "propeller_stuck";
    case FaultKind::kPropellerLost: return "propeller_lost";
    case FaultKind::kRudderJammed: return "rudder_jammed";
    case FaultKind::kSensorDropout: return "sensor_dropout";
    case FaultKind::kSensorFrozen: return "sensor_frozen";
    case FaultKind::kGpsNoiseBurst: return "gps_noise_burst";
    case FaultKind::kLaserNoData: return "laser_no_data";
    case FaultKind::kCanNodeSilent: return "can_node_silent";
  }
  return "unknown";
}

const char* faultSensorName(FaultSensor sensor) {
  switch (sensor) {
    case FaultSensor::kLaser: return "laser";
    case FaultSensor::kSonar: return "sonar";
    case FaultSensor::kGps: return "gps";
    case FaultSensor::kCompass: return "compass";
    case FaultSensor::kDepth: return "depth";
  }
  return "unknown";
}

std::string describeFault(const FaultDef& f) {
  std::string s = faultKindName(f.kind);
  switch (f.kind) {
    case FaultKind::kPropellerStuck:
    case FaultKind::kPropellerLost:
      s += f.propeller == FaultPropeller::kLeft ? " left" : " right";
      break;
    case FaultKind::kSensorDropout:
    case FaultKind::kSensorFrozen:
      s += std::string(" ") + faultSensorName(f.sensor);
      break;
    case FaultKind::kGpsNoiseBurst: {
      s += " " + formatSignificant(f.extra_std_m) + " m";
      break;
    }
    case FaultKind::kCanNodeSilent:
      s += f.can_direction == FaultCanDirection::kTx ? " tx" : f.can_direction == FaultCanDirection::kRx ? " rx" : " both";
      break;
    case FaultKind::kRudderJammed:
    case FaultKind::kLaserNoData:
      break;
  }
  return s;
}

CanNodeFaults activeCanNodeFaults(const std::vector<FaultDef>& defs, const std::vector<FaultState>& states,
                                  std::size_t vessel) {
  CanNodeFaults out;
  for (std::size_t k = 0; k < defs.size() && k < states.size(); ++k) {
    const FaultDef& f = defs[k];
    if (f.kind != FaultKind::kCanNodeSilent || f.vessel != vessel || !states[k].active) continue;
    out.tx_silent = out.tx_silent || f.can_direction != FaultCanDirection::kRx;
    out.rx_deaf = out.rx_deaf || f.can_direction != FaultCanDirection::kTx;
  }
  return out;
}

}  // namespace asvsim

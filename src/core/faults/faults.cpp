#include "asvsim/faults/faults.hpp"

#include "asvsim/core/format.hpp"
#include <cmath>
#include <cstdio>
#include <iterator>

namespace asvsim {

namespace {
// the table holds every kind once, in the enum's order, so a kind is its row's index
constexpr bool kindsInEnumOrder() {
  for (std::size_t i = 0; i < std::size(kFaultKinds); ++i)
    if (kFaultKinds[i].kind != static_cast<FaultKind>(i)) return false;
  return std::size(kFaultKinds) == static_cast<std::size_t>(FaultKind::kCanNodeSilent) + 1;
}
static_assert(kindsInEnumOrder(), "kFaultKinds: one row per FaultKind, in its order");
}  // namespace

const FaultKindInfo& faultKindInfo(FaultKind kind) { return kFaultKinds[static_cast<std::size_t>(kind)]; }

std::optional<FaultKind> faultKindFromName(std::string_view name) {
  for (const FaultKindInfo& k : kFaultKinds)
    if (name == k.name) return k.kind;
  return std::nullopt;
}

const char* faultKindName(FaultKind kind) { return faultKindInfo(kind).name; }

const char* faultSensorName(FaultSensor sensor) {
  for (const auto& [s, name] : kFaultSensors)
    if (s == sensor) return name;
  return "unknown";
}

std::vector<std::string_view> faultKeys(FaultKind kind) {
  std::vector<std::string_view> keys(std::begin(kFaultCommonKeys), std::end(kFaultCommonKeys));
  for (const char* p : faultKindInfo(kind).params)
    if (p) keys.emplace_back(p);
  return keys;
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

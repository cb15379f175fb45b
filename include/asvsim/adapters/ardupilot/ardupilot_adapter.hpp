#pragma once
/// \file
/// ArduPilot SITL JSON backend (docs/ardupilot.md): a UDP server that answers
/// each servo packet with one JSON state line, in lock-step with ArduPilot's
/// frame counter. A new frame count applies the servos (PwmMapping) and
/// advances simulated time by 1/frame_rate; a repeated one is answered
/// without stepping; one that goes back means SITL restarted: the run is
/// reset. Replies go to the packet's source address and port. Packets with a
/// wrong size or magic are counted, logged and dropped.

#include <memory>
#include <string>
#include <string_view>

#include "asvsim/io/ardupilot/sim_json.hpp"
#include "asvsim/service/adapter.hpp"
#include "asvsim/scenario/scenario.hpp"

namespace asvsim::ardupilot {

struct ArduPilotOptions {
  std::string host = "127.0.0.1";
  std::uint16_t port = 9002;
  std::string text;               ///< as given
  PwmMapping mapping;
  std::size_t vessel = 0;
  bool bind_any = false;
  double rate_hz = 1200.0;        ///< physics rate = SITL's SIM_RATE_HZ (Adapter::prepareScenario applies it)
};

/// "udp://HOST:PORT"; throws service::ServiceError.
void parseArduPilotEndpoint(std::string_view text, ArduPilotOptions& o);

/// The physics follows ArduPilot: physics step = control period = 1/rate_hz
/// (SIM_RATE_HZ, 1200 Hz by default), so one frame is one control period.
void prepareScenarioForArduPilot(Scenario& scenario, double rate_hz);

std::shared_ptr<service::Adapter> makeArduPilotAdapter(const ArduPilotOptions& options);

}  // namespace asvsim::ardupilot

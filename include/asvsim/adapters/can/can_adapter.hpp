#pragma once
/// \file
/// The hybrid configuration's CAN bus (docs/can.md) through Qt SerialBus
/// (QCanBus): motor command frames in (rudder, left and right rpm) drive the
/// vessel through the service's command override; the state frames (position,
/// motion, attitude) go out after every control period. Commands older than
/// the layout's command_timeout_s (simulated time) stop the motors, with a
/// `command_timeout` event; frames with a wrong id or length are counted,
/// logged and dropped.

#include <memory>
#include <string>
#include <string_view>

#include "asvsim/io/can/can_codec.hpp"
#include "asvsim/service/adapter.hpp"

namespace asvsim::can {

/// "PLUGIN:INTERFACE": virtualcan:can0, socketcan:can0,
/// virtualcan:tcp://127.0.0.1:35468/can0 (Qt's virtual bus on another port).
struct CanEndpoint {
  std::string plugin;
  std::string interface_name;
  std::string text;
};
/// Throws service::ServiceError naming what is wrong.
CanEndpoint parseCanEndpoint(std::string_view text);

std::shared_ptr<service::Adapter> makeCanAdapter(const CanEndpoint& endpoint, const CanLayout& layout);

}  // namespace asvsim::can

// The ArduPilot SITL servo packet decoder (io/ardupilot/sim_json.hpp) on
// arbitrary datagrams: a packet or std::nullopt; a decoded packet encodes back
// to the same bytes.

#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <cstring>

#include "asvsim/io/ardupilot/sim_json.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  asvsim::ardupilot::PacketError why = asvsim::ardupilot::PacketError::kNone;
  const auto p = asvsim::ardupilot::decodeServoPacket(data, size, &why);
  if (p) {
    const std::vector<std::uint8_t> again = asvsim::ardupilot::encodeServoPacket(*p);
    if (again.size() != size || std::memcmp(again.data(), data, size) != 0) std::abort();
  }
  return 0;
}

// The CAN layout override (io/can/can_codec.hpp, docs/can.md) on arbitrary
// YAML text: a validated layout or a CanConfigError, nothing else; a layout
// that loads then decodes an arbitrary command frame (from the input's tail
// after a NUL) without crashing.

#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <exception>
#include <string_view>

#include "asvsim/io/can/can_codec.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const auto* nul = static_cast<const std::uint8_t*>(std::memchr(data, 0, size));
  const std::size_t yaml_size = nul ? static_cast<std::size_t>(nul - data) : size;
  const std::string_view yaml(reinterpret_cast<const char*>(data), yaml_size);
  try {
    asvsim::can::CanLayout layout = asvsim::can::parseCanLayout(yaml, "fuzz.yaml");
    asvsim::can::validate(layout);
    if (nul) {
      const std::uint8_t* frame = nul + 1;
      const std::size_t n = static_cast<std::size_t>(data + size - frame);
      if (n >= 4) {
        std::uint32_t id = 0;
        std::memcpy(&id, frame, 4);
        const asvsim::can::Payload payload(frame + 4, frame + std::min<std::size_t>(n, 4 + 64));
        (void)asvsim::can::decodeCommand(layout, id & 0x1fffffffu, (id >> 31) != 0, payload);
      }
    }
  } catch (const asvsim::can::CanConfigError&) {
  } catch (const std::exception& e) {
    std::fprintf(stderr, "unexpected exception: %s\n", e.what());
    std::abort();
  }
  return 0;
}

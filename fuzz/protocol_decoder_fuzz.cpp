// The native protocol decoder (io/protocol/codec.hpp) on arbitrary bytes: it
// must return a message or a DecodeError, never crash or throw; a decoded
// message must encode and decode again.

#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <string_view>
#include <variant>

#include "asvsim/io/protocol/codec.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view line(reinterpret_cast<const char*>(data), size);
  const auto decoded = asvsim::protocol::decodeClientMessage(line);
  if (const auto* m = std::get_if<asvsim::protocol::ClientMessage>(&decoded)) {
    std::string again = asvsim::protocol::encodeClientMessage(*m);
    if (!again.empty() && again.back() == '\n') again.pop_back();
    if (!std::holds_alternative<asvsim::protocol::ClientMessage>(asvsim::protocol::decodeClientMessage(again))) std::abort();
  }
  return 0;
}

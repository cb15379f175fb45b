#pragma once
// A minimal DBC reader for the tests: BO_ and SG_ lines of byte-aligned
// signal_defs, turned into asvsim::can frames, so the tests decode with the
// shipped docs/asvsim.dbc rather than with the codec's own defaults.

#include <fstream>
#include <regex>
#include <sstream>
#include <string>
#include <vector>

#include "asvsim/io/can/can_codec.hpp"

namespace asvsim::testing {

inline std::vector<can::FrameLayout> readDbc(const std::string& path) {
  std::ifstream in(path);
  std::vector<can::FrameLayout> frames;
  const std::regex bo(R"(^BO_\s+(\d+)\s+(\w+)\s*:\s*(\d+)\s+\w+)");
  const std::regex sg(R"(^\s*SG_\s+(\w+)\s*:\s*(\d+)\|(\d+)@([01])([+-])\s*\(([^,]+),([^)]+)\)\s*\[[^\]]*\]\s*\"([^\"]*)\")");
  std::smatch m;
  for (std::string line; std::getline(in, line);) {
    if (std::regex_search(line, m, bo)) {
      can::FrameLayout f;
      const unsigned long id = std::stoul(m[1]);
      f.extended = (id & 0x80000000UL) != 0;
      f.id = static_cast<std::uint32_t>(id & 0x1FFFFFFFUL);
      f.name = m[2];
      f.dlc = std::stoi(m[3]);
      frames.push_back(f);
    } else if (std::regex_search(line, m, sg) && !frames.empty()) {
      can::Signal s;
      s.name = m[1];
      const int start = std::stoi(m[2]), size = std::stoi(m[3]);
      s.big_endian = m[4] == "0";
      s.is_signed = m[5] == "-";
      s.scale = std::stod(m[6]);
      s.offset = std::stod(m[7]);
      s.unit = m[8];
      s.size_bytes = size / 8;
      // Intel: the start bit is the LSB; Motorola: the MSB (bit 7 of the first byte)
      s.start_byte = start / 8;
      frames.back().signal_defs.push_back(s);
    }
  }
  return frames;
}

inline const can::FrameLayout* findFrame(const std::vector<can::FrameLayout>& frames, std::uint32_t id) {
  for (const auto& f : frames)
    if (f.id == id) return &f;
  return nullptr;
}

}  // namespace asvsim::testing

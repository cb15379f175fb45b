// The PNG + world-file map loader (world/land_map.hpp) on arbitrary bytes:
// the input is the world file's text, a NUL byte, then the PNG's bytes. A
// LandMap or a MapLoadError, nothing else, never a crash.

#include <unistd.h>

#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <exception>
#include <filesystem>
#include <fstream>
#include <string>

#include "asvsim/world/land_map.hpp"

namespace {
void writeFile(const std::filesystem::path& p, const std::uint8_t* data, std::size_t size) {
  std::ofstream out(p, std::ios::binary | std::ios::trunc);
  out.write(reinterpret_cast<const char*>(data), static_cast<std::streamsize>(size));
}
}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static const std::filesystem::path stem =
      std::filesystem::temp_directory_path() / ("asvsim_fuzz_" + std::to_string(::getpid()));
  const auto* nul = static_cast<const std::uint8_t*>(std::memchr(data, 0, size));
  const std::size_t world_size = nul ? static_cast<std::size_t>(nul - data) : size;
  const std::uint8_t* png = nul ? nul + 1 : data + size;
  const std::filesystem::path png_file = std::filesystem::path(stem).replace_extension(".png");
  writeFile(std::filesystem::path(stem).replace_extension(".pgw"), data, world_size);
  writeFile(png_file, png, static_cast<std::size_t>(data + size - png));
  try {
    asvsim::MapOptions opt;
    opt.cell_m = 50.0;
    const asvsim::LandMap map = asvsim::loadRasterMap(png_file, opt);
    (void)map.isLand({0.0, 0.0});
  } catch (const asvsim::MapLoadError&) {
  } catch (const std::exception& e) {
    std::fprintf(stderr, "unexpected exception: %s\n", e.what());
    std::abort();
  }
  return 0;
}

// The GeoJSON map loader (world/land_map.hpp) on arbitrary text: a LandMap or
// a MapLoadError, nothing else, never a crash.

#include <unistd.h>

#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <filesystem>
#include <fstream>
#include <string>

#include "asvsim/world/land_map.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static const std::filesystem::path file =
      std::filesystem::temp_directory_path() / ("asvsim_fuzz_" + std::to_string(::getpid()) + ".geojson");
  {
    std::ofstream out(file, std::ios::binary | std::ios::trunc);
    out.write(reinterpret_cast<const char*>(data), static_cast<std::streamsize>(size));
  }
  try {
    asvsim::MapOptions opt;
    opt.cell_m = 50.0;  // a coarse index: the fuzzer's maps may be continents
    const asvsim::LandMap map = asvsim::loadGeoJsonMap(file, opt);
    (void)map.isLand({0.0, 0.0});
  } catch (const asvsim::MapLoadError&) {
  } catch (const std::exception& e) {
    std::fprintf(stderr, "unexpected exception: %s\n", e.what());
    std::abort();
  }
  return 0;
}

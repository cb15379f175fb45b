#include "asvsim/core/data_dir.hpp"

#include <cstdlib>

namespace asvsim {

std::filesystem::path dataDirectory() {
  if (const char* env = std::getenv("ASVSIM_DATA_DIR"); env != nullptr && *env != '\0') return env;
  return ASVSIM_SOURCE_DATA_DIR;
}

std::filesystem::path livornoMapPath() { return dataDirectory() / "maps" / "livorno" / "livorno_coast.geojson"; }

}  // namespace asvsim

#pragma once
/// \file
/// Where asvsim's shipped data (maps) lives: $ASVSIM_DATA_DIR if set, else
/// the source tree's data/ folder the programs were built from.

#include <filesystem>

namespace asvsim {

std::filesystem::path dataDirectory();

/// The default map: the Livorno coast from GSHHG (data/maps/livorno/).
std::filesystem::path livornoMapPath();

}  // namespace asvsim

#pragma once
/// \file
/// The static map (docs/world.md): land as closed boundaries in the NED
/// world frame, the map's extent, the coast height and the bathymetry. Loaded
/// once from a GeoJSON file (land polygons in lon/lat, RFC 7946) or a raster
/// land/water mask (8-bit PNG with an ESRI world file, lon/lat pixels, no
/// rotation), then immutable during a run.
///
/// A raster mask is vectorised once into the boundary edges between land and
/// water pixels (runs of pixel sides merged into straight edges), so both
/// kinds of map answer ray queries through the same edge index. Why not a DDA
/// through the pixels: a 1 m mask would cost one step per metre of every beam
/// and per pixel inside a cell, while the merged edges cost a few tests per
/// crossed 10 m cell and give the exact distance to the pixel side; the
/// vectorisation is a one-off at load time (tens of milliseconds for the
/// 14-megapixel Livorno mask).

#include <cstdint>
#include <filesystem>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "asvsim/geo/georef.hpp"
#include "asvsim/world/coast_index.hpp"
#include "asvsim/world/geometry.hpp"

namespace asvsim {

/// A map file that cannot be used; what() names the file and what is wrong.
class MapLoadError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// Depth grid, bilinear between nodes; outside it the uniform depth applies.
struct DepthGrid {
  Vec2 origin;            ///< world position of node (0, 0) [m] (its south-west node)
  double spacing_m = 10;  ///< node spacing [m]
  int nx = 0;             ///< nodes along x (north)
  int ny = 0;             ///< nodes along y (east)
  std::vector<double> depth_m;  ///< nx * ny depths below the surface [m], index ix * ny + iy
};

/// The land/water raster as loaded (kept for drawing and for the thesis's
/// pixel-scanning baseline in the benchmark).
struct RasterMask {
  int width = 0;
  int height = 0;
  std::vector<std::uint8_t> land;  ///< width * height, 1 = land, row 0 is north
  double west_deg = 0.0;           ///< longitude of the west edge of column 0
  double north_deg = 0.0;          ///< latitude of the north edge of row 0
  double dlon_deg = 0.0;           ///< pixel width [deg]
  double dlat_deg = 0.0;           ///< pixel height [deg] (positive)
  bool isLandPixel(int col, int row) const { return land[static_cast<std::size_t>(row) * static_cast<std::size_t>(width) + static_cast<std::size_t>(col)] != 0; }
};

/// Options of the map loaders.
struct MapOptions {
  std::optional<LatLon> origin;   ///< world origin; default: centre of the map's lon/lat box
  double coast_height_m = 1.0;    ///< height of the coast above the water (the laser's wall) [m]
  double uniform_depth_m = 20.0;  ///< depth where no depth grid applies [m]
  double cell_m = 10.0;           ///< fine cell of the coast index [m]
  int block_cells = 8;            ///< cells per block side of the coast index
  int land_below = 0xCF;          ///< raster: a pixel darker than this grey value is land (the thesis's 0xFFCFCFCF)
};

/// The static map. Immutable once built; share it as std::shared_ptr<const LandMap>.
struct LandMap {
  std::string source;             ///< file it came from (for messages), or "<built in code>"
  Georef georef;                  ///< world frame origin
  Box2 bounds;                    ///< extent of the map in the world frame [m]; outside is "off the map"
  double coast_height_m = 1.0;    ///< [m] above the water
  double uniform_depth_m = 20.0;  ///< [m]
  std::optional<DepthGrid> depth_grid;
  std::optional<RasterMask> raster;  ///< set for raster maps
  CoastIndex coast;               ///< land boundary edges and their grid

  bool inBounds(Vec2 p) const { return bounds.contains(p); }
  /// True on land; false on water and off the map.
  bool isLand(Vec2 p) const { return inBounds(p) && coast.isLand(p); }
  /// Water depth at p [m] (depth grid, else uniform).
  double depthAt(Vec2 p) const;
};

/// Builds a map from land rings already in the world frame (tests, synthetic maps).
LandMap makeMapFromRings(const std::vector<std::vector<Vec2>>& rings, const Box2& bounds, const MapOptions& opt = {},
                         Georef georef = Georef{});

/// Loads land polygons from a GeoJSON FeatureCollection (Polygon and
/// MultiPolygon geometries, [lon, lat] positions; other geometries such as
/// shoreline LineStrings are skipped). The map's extent is the file's "bbox"
/// if present, else the box around all positions. Throws MapLoadError.
LandMap loadGeoJsonMap(const std::filesystem::path& file, const MapOptions& opt = {});

/// Loads a raster land/water mask: an 8-bit (or any libpng-readable) PNG,
/// read as grey, with its world file beside it (same stem, .pgw, .pngw or
/// .wld). Throws MapLoadError.
LandMap loadRasterMap(const std::filesystem::path& png_file, const MapOptions& opt = {});

/// Picks the loader by extension (.geojson/.json or .png).
LandMap loadMap(const std::filesystem::path& file, const MapOptions& opt = {});

/// Writes an 8-bit grey PNG (used by tests and tools to make small masks).
void writeGreyPng(const std::filesystem::path& file, int width, int height, const std::vector<std::uint8_t>& grey);

}  // namespace asvsim

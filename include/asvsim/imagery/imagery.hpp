#pragma once
/// \file
/// Georeferenced imagery for the map view's imagery layer (the thesis's
/// "satellite view"): any raster GDAL reads with a georeference — a GeoTIFF
/// (in any coordinate reference system GDAL knows, e.g. UTM), a PNG or JPEG
/// with a world file (.pgw/.wld/.jgw; no CRS given: WGS84 longitude/latitude
/// is assumed), ... — as 8-bit RGBA pixels and the WGS84 positions of the
/// image's four outer corners. Drawing the image by the projective transform
/// of those corners onto the local tangent plane is exact for a
/// longitude/latitude image and for a projected one is within the projection's
/// curvature across the image (millimetres over a few kilometres).

#include <array>
#include <cstdint>
#include <filesystem>
#include <stdexcept>
#include <string>
#include <vector>

#include "asvsim/geo/georef.hpp"

namespace asvsim {

/// Thrown by loadGeoImage: the message names the file and what is wrong.
class ImageryError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

struct GeoImage {
  int width = 0, height = 0;          ///< pixels (after any reduction to ImageryOptions::max_side_px)
  int source_width = 0, source_height = 0;  ///< pixels in the file
  std::vector<std::uint8_t> rgba;     ///< width * height * 4 bytes, row 0 at the top, R G B A
  /// WGS84 positions of the outer corners of the image: top-left,
  /// top-right, bottom-right, bottom-left (pixel edges, not pixel centres).
  std::array<LatLon, 4> corners{};
  std::string crs;                    ///< the file's coordinate reference system, by name
  bool crs_assumed = false;           ///< the file gave none: WGS84 longitude/latitude was assumed
};

struct ImageryOptions {
  /// A larger image is read reduced (averaging) to this many pixels on its
  /// longer side, so a 40,000-pixel orthophoto does not take gigabytes.
  int max_side_px = 8192;
};

/// Reads a georeferenced raster. 1 band: grey (or a palette), 2: grey +
/// alpha, 3: RGB, 4: RGBA; 8-bit samples. Throws ImageryError.
GeoImage loadGeoImage(const std::filesystem::path& file, const ImageryOptions& options = {});

}  // namespace asvsim

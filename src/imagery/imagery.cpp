// Georeferenced imagery through GDAL: open, read 8-bit bands into RGBA
// (reduced when large), and the four corners of the image to WGS84.

#include "asvsim/imagery/imagery.hpp"

#include <algorithm>
#include <cmath>
#include <memory>
#include <mutex>

#include <cpl_error.h>
#include <gdal_priv.h>
#include <ogr_spatialref.h>

#include "asvsim/core/format.hpp"

namespace asvsim {
namespace {

[[noreturn]] void fail(const std::filesystem::path& file, const std::string& what) {
  throw ImageryError(file.string() + ": " + what);
}

std::string lastGdalError() {
  const char* m = CPLGetLastErrorMsg();
  return m != nullptr && *m != '\0' ? std::string(m) : std::string("GDAL could not open it");
}

struct DatasetCloser {
  void operator()(GDALDataset* d) const { GDALClose(GDALDataset::ToHandle(d)); }
};

/// GDAL's error handler prints to stderr by default; the loader reports its
/// errors itself, so they are collected quietly for this thread's calls.
struct QuietGdalErrors {
  QuietGdalErrors() {
    CPLPushErrorHandler(CPLQuietErrorHandler);
    CPLErrorReset();
  }
  ~QuietGdalErrors() { CPLPopErrorHandler(); }
  QuietGdalErrors(const QuietGdalErrors&) = delete;
  QuietGdalErrors& operator=(const QuietGdalErrors&) = delete;
};

}  // namespace

GeoImage loadGeoImage(const std::filesystem::path& file, const ImageryOptions& options) {
  static std::once_flag registered;
  std::call_once(registered, [] { GDALAllRegister(); });
  const QuietGdalErrors quiet;

  if (!std::filesystem::exists(file)) fail(file, "no such file");
  std::unique_ptr<GDALDataset, DatasetCloser> ds(
      GDALDataset::FromHandle(GDALOpen(file.string().c_str(), GA_ReadOnly)));
  if (!ds) fail(file, "not a raster GDAL reads (" + lastGdalError() + ")");

  GeoImage img;
  img.source_width = ds->GetRasterXSize();
  img.source_height = ds->GetRasterYSize();
  const int bands = ds->GetRasterCount();
  if (img.source_width <= 0 || img.source_height <= 0 || bands == 0) fail(file, "has no pixels");
  if (bands > 4) fail(file, "has " + std::to_string(bands) + " bands; expected 1 (grey), 2 (grey, alpha), 3 (RGB) or 4 (RGBA)");
  for (int b = 1; b <= bands; ++b)
    if (ds->GetRasterBand(b)->GetRasterDataType() != GDT_Byte)
      fail(file, std::string("band ") + std::to_string(b) + " has " +
                     GDALGetDataTypeName(ds->GetRasterBand(b)->GetRasterDataType()) +
                     " samples; expected 8-bit (convert with gdal_translate -ot Byte -scale)");

  double gt[6];
  if (ds->GetGeoTransform(gt) != CE_None)
    fail(file, "has no georeference (expected GeoTIFF tags or a world file beside it: .pgw, .wld, .tfw, ...)");

  // the image, reduced so that its longer side is at most max_side_px
  const int max_side = std::max(1, options.max_side_px);
  const double shrink = std::max(1.0, static_cast<double>(std::max(img.source_width, img.source_height)) / max_side);
  img.width = std::max(1, static_cast<int>(std::lround(img.source_width / shrink)));
  img.height = std::max(1, static_cast<int>(std::lround(img.source_height / shrink)));
  const std::size_t n = static_cast<std::size_t>(img.width) * static_cast<std::size_t>(img.height);
  img.rgba.assign(n * 4, 255);
  GDALRasterIOExtraArg extra;
  INIT_RASTERIO_EXTRA_ARG(extra);
  extra.eResampleAlg = shrink > 1.0 ? GRIORA_Average : GRIORA_NearestNeighbour;
  std::vector<std::uint8_t> band(n);
  auto read = [&](int b) {
    if (ds->GetRasterBand(b)->RasterIO(GF_Read, 0, 0, img.source_width, img.source_height, band.data(), img.width,
                                       img.height, GDT_Byte, 0, 0, &extra) != CE_None)
      fail(file, "band " + std::to_string(b) + " cannot be read (" + lastGdalError() + ")");
  };
  auto put = [&](int channel) {
    for (std::size_t i = 0; i < n; ++i) img.rgba[4 * i + static_cast<std::size_t>(channel)] = band[i];
  };
  const GDALColorTable* palette = bands == 1 ? ds->GetRasterBand(1)->GetColorTable() : nullptr;
  if (palette != nullptr) {
    read(1);
    for (std::size_t i = 0; i < n; ++i) {
      const GDALColorEntry* c = palette->GetColorEntry(band[i]);
      if (c == nullptr) continue;
      img.rgba[4 * i + 0] = static_cast<std::uint8_t>(c->c1);
      img.rgba[4 * i + 1] = static_cast<std::uint8_t>(c->c2);
      img.rgba[4 * i + 2] = static_cast<std::uint8_t>(c->c3);
      img.rgba[4 * i + 3] = static_cast<std::uint8_t>(c->c4);
    }
  } else if (bands <= 2) {
    read(1);
    for (int ch = 0; ch < 3; ++ch) put(ch);
    if (bands == 2) {
      read(2);
      put(3);
    }
  } else {
    for (int b = 1; b <= bands; ++b) {
      read(b);
      put(b - 1);
    }
  }

  // the outer corners in the file's CRS, then to WGS84 longitude/latitude
  const double px[4] = {0.0, static_cast<double>(img.source_width), static_cast<double>(img.source_width), 0.0};
  const double py[4] = {0.0, 0.0, static_cast<double>(img.source_height), static_cast<double>(img.source_height)};
  double cx[4], cy[4];
  for (int i = 0; i < 4; ++i) {
    cx[i] = gt[0] + px[i] * gt[1] + py[i] * gt[2];
    cy[i] = gt[3] + px[i] * gt[4] + py[i] * gt[5];
  }
  const OGRSpatialReference* srs = ds->GetSpatialRef();
  if (srs == nullptr || srs->IsEmpty()) {
    img.crs = "WGS 84 (assumed: the file names no CRS)";
    img.crs_assumed = true;
  } else {
    img.crs = srs->GetName() != nullptr ? srs->GetName() : "unnamed";
    OGRSpatialReference wgs84;
    wgs84.SetWellKnownGeogCS("WGS84");
    wgs84.SetAxisMappingStrategy(OAMS_TRADITIONAL_GIS_ORDER);  // x = longitude, y = latitude
    OGRSpatialReference source(*srs);
    source.SetAxisMappingStrategy(OAMS_TRADITIONAL_GIS_ORDER);
    std::unique_ptr<OGRCoordinateTransformation> to_wgs84(OGRCreateCoordinateTransformation(&source, &wgs84));
    if (!to_wgs84) fail(file, "its CRS " + img.crs + " cannot be converted to WGS84 (" + lastGdalError() + ")");
    if (!to_wgs84->Transform(4, cx, cy)) fail(file, "its corners cannot be converted from " + img.crs + " to WGS84");
  }
  for (int i = 0; i < 4; ++i) {
    if (!std::isfinite(cx[i]) || !std::isfinite(cy[i]) || std::abs(cy[i]) > 90.0 || std::abs(cx[i]) > 360.0)
      fail(file, "its corners are not on the Earth (latitude " + formatNumber(cy[i]) + ", longitude " +
                     formatNumber(cx[i]) + "): a projected image without its CRS?");
    img.corners[static_cast<std::size_t>(i)] = LatLon{cy[i], cx[i]};
  }
  return img;
}

}  // namespace asvsim

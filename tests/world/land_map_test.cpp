#include "asvsim/world/land_map.hpp"

#include <gtest/gtest.h>

#include <fstream>

#include "support/error_message.hpp"

using namespace asvsim;

namespace {

const std::filesystem::path kLivorno = std::filesystem::path(ASVSIM_SOURCE_DIR) / "data/maps/livorno";

std::filesystem::path tmpDir() {
  auto d = std::filesystem::temp_directory_path() / ("asvsim_land_map_test_" + std::to_string(::testing::UnitTest::GetInstance()->random_seed()));
  std::filesystem::create_directories(d);
  return d;
}

void writeText(const std::filesystem::path& p, const std::string& s) { std::ofstream(p) << s; }

Vec2 ned(const LandMap& m, double lat, double lon) {
  const PointNed p = m.georef.toNed({lat, lon});
  return {p.x_m, p.y_m};
}

std::string mapLoadError(const std::filesystem::path& p) {
  return asvsim::testing::errorMessage<MapLoadError>([&] { (void)loadMap(p); });
}

}  // namespace

// a square island of 100 m built in code: inside, outside, the parity at edges
TEST(LandMap, SquareIslandInCode) {
  Box2 b;
  b.add({-500, -500});
  b.add({500, 500});
  const LandMap m = makeMapFromRings({{{0, 0}, {100, 0}, {100, 100}, {0, 100}}}, b);
  EXPECT_TRUE(m.isLand({50, 50}));
  EXPECT_TRUE(m.isLand({0.5, 99.5}));
  EXPECT_FALSE(m.isLand({-0.5, 50}));
  EXPECT_FALSE(m.isLand({150, 50}));
  EXPECT_FALSE(m.isLand({400, -400}));
  EXPECT_FALSE(m.isLand({600, 0}));  // off the map is not land
  EXPECT_FALSE(m.inBounds({600, 0}));
  EXPECT_DOUBLE_EQ(m.coast_height_m, 1.0);
  EXPECT_DOUBLE_EQ(m.depthAt({200, 200}), 20.0);
}

TEST(LandMap, DepthGridBilinear) {
  LandMap m;
  m.depth_grid = DepthGrid{{0, 0}, 10.0, 2, 2, {4.0, 6.0, 8.0, 10.0}};
  EXPECT_DOUBLE_EQ(m.depthAt({5, 5}), 7.0);
  EXPECT_DOUBLE_EQ(m.depthAt({0, 10}), 6.0);
  EXPECT_DOUBLE_EQ(m.depthAt({50, 50}), 20.0);  // outside: uniform
}

// the harbour entrance off Livorno: 43.55 N 10.28 E is open water west of the
// breakwaters, 43.55 N 10.32 E is in town; Meloria (10.220 E 43.551 N) is land
TEST(LandMap, LivornoGeoJson) {
  const LandMap m = loadGeoJsonMap(kLivorno / "livorno_coast.geojson");
  EXPECT_NEAR(m.georef.origin().lat_deg, 43.55, 1e-9);
  EXPECT_NEAR(m.georef.origin().lon_deg, 10.30, 1e-9);
  EXPECT_FALSE(m.isLand(ned(m, 43.55, 10.28)));
  EXPECT_TRUE(m.isLand(ned(m, 43.55, 10.32)));
  EXPECT_TRUE(m.isLand(ned(m, 43.5505, 10.2205)));
  EXPECT_FALSE(m.isLand(ned(m, 43.60, 10.22)));
  // about 16.1 km x 22.2 km
  EXPECT_NEAR(m.bounds.max_x - m.bounds.min_x, 22200, 150);
  EXPECT_NEAR(m.bounds.max_y - m.bounds.min_y, 16100, 150);
}

TEST(LandMap, LivornoRastersAgreeWithPolygons) {
  const LandMap poly = loadGeoJsonMap(kLivorno / "livorno_coast.geojson");
  MapOptions opt;
  opt.origin = poly.georef.origin();
  const LandMap box = loadRasterMap(kLivorno / "livorno_box_5m.png", opt);
  const LandMap harbour = loadRasterMap(kLivorno / "livorno_harbour_1m.png", opt);
  ASSERT_TRUE(box.raster.has_value());
  EXPECT_EQ(box.raster->width, 3224);
  EXPECT_EQ(box.raster->height, 4448);
  for (const LandMap* m : {&box, &harbour}) {
    EXPECT_FALSE(m->isLand(ned(*m, 43.55, 10.2825))) << m->source;
    EXPECT_TRUE(m->isLand(ned(*m, 43.55, 10.318))) << m->source;
  }
  // a grid of points away from the coast agrees between the 5 m mask and the polygons
  int agree = 0, total = 0;
  for (double lat = 43.46; lat < 43.64; lat += 0.01)
    for (double lon = 10.21; lon < 10.39; lon += 0.01) {
      ++total;
      agree += poly.isLand(ned(poly, lat, lon)) == box.isLand(ned(box, lat, lon)) ? 1 : 0;
    }
  EXPECT_GE(agree, total - 2);
}

TEST(LandMap, SmallRasterWrittenByTheTest) {
  const auto dir = tmpDir();
  // 4 x 3 pixels, land in the middle two columns of the bottom row; 0.001 deg pixels
  std::vector<std::uint8_t> px = {255, 255, 255, 255, 255, 255, 255, 255, 255, 0, 0, 255};
  writeGreyPng(dir / "m.png", 4, 3, px);
  writeText(dir / "m.pgw", "0.001\n0\n0\n-0.001\n10.0005\n43.0025\n");
  const LandMap m = loadRasterMap(dir / "m.png");
  EXPECT_TRUE(m.isLand(ned(m, 43.0005, 10.0015)));
  EXPECT_TRUE(m.isLand(ned(m, 43.0005, 10.0025)));
  EXPECT_FALSE(m.isLand(ned(m, 43.0005, 10.0035)));
  EXPECT_FALSE(m.isLand(ned(m, 43.0015, 10.0015)));
  EXPECT_EQ(m.coast.edges().size(), 4u);  // one rectangle after merging runs
}

TEST(LandMap, SmallGeoJsonWrittenByTheTest) {
  const auto dir = tmpDir();
  writeText(dir / "a.geojson", R"({"type":"FeatureCollection","features":[
    {"type":"Feature","properties":{},"geometry":{"type":"MultiPolygon","coordinates":[[[[10,43],[10.01,43],[10.01,43.01],[10,43.01],[10,43]]]]}},
    {"type":"Feature","properties":{},"geometry":{"type":"LineString","coordinates":[[9,42],[9.5,42.5]]}}]})");
  MapOptions opt;
  opt.origin = LatLon{43.0, 10.0};
  opt.coast_height_m = 2.5;
  const LandMap m = loadGeoJsonMap(dir / "a.geojson", opt);
  EXPECT_DOUBLE_EQ(m.coast_height_m, 2.5);
  EXPECT_TRUE(m.isLand(ned(m, 43.005, 10.005)));
  EXPECT_FALSE(m.isLand(ned(m, 43.005, 10.02)));
}

TEST(LandMap, BadFilesGiveClearErrors) {
  const auto dir = tmpDir();
  EXPECT_NE(mapLoadError(dir / "missing.geojson").find("cannot open"), std::string::npos);
  writeText(dir / "bad.geojson", "{ not json");
  EXPECT_NE(mapLoadError(dir / "bad.geojson").find("bad.geojson: not valid JSON"), std::string::npos);
  // found by fuzz/geojson_map_fuzz.cpp in CI: a number beyond a double made nlohmann throw
  // out_of_range (not parse_error), which escaped the loader
  writeText(dir / "huge.geojson", R"({"type":"FeatureCollection","features":[{"type":"Feature","geometry":{"type":"Polygon","coordinates":[[[10.3295e491,43],[10.01,43],[10.01,43.01],[10,43]]]}}]})");
  EXPECT_NE(mapLoadError(dir / "huge.geojson").find("huge.geojson: not valid JSON"), std::string::npos)
      << mapLoadError(dir / "huge.geojson");
  writeText(dir / "open.geojson", R"({"type":"FeatureCollection","features":[{"type":"Feature","geometry":{"type":"Polygon","coordinates":[[[10,43],[10.01,43],[10.01,43.01],[10,43.02]]]}}]})");
  const std::string open = mapLoadError(dir / "open.geojson");
  EXPECT_NE(open.find("features[0].geometry.coordinates[0]: linear ring is not closed"), std::string::npos) << open;
  writeText(dir / "pos.geojson", R"({"type":"FeatureCollection","features":[{"type":"Feature","geometry":{"type":"Polygon","coordinates":[[[10,43],["x",43],[10.01,43.01],[10,43]]]}}]})");
  EXPECT_NE(mapLoadError(dir / "pos.geojson").find("coordinates[0][1]: expected a position"), std::string::npos);
  writeText(dir / "empty.geojson", R"({"type":"FeatureCollection","features":[]})");
  EXPECT_NE(mapLoadError(dir / "empty.geojson").find("no Polygon"), std::string::npos);
  writeText(dir / "x.png", "this is not a png");
  EXPECT_NE(mapLoadError(dir / "x.png").find("x.png: not a readable PNG"), std::string::npos);
  writeGreyPng(dir / "nowf.png", 2, 2, {0, 0, 0, 0});
  EXPECT_NE(mapLoadError(dir / "nowf.png").find("no world file"), std::string::npos);
  writeGreyPng(dir / "rot.png", 2, 2, {0, 0, 0, 0});
  writeText(dir / "rot.pgw", "0.001\n0.0001\n0\n-0.001\n10\n43\n");
  EXPECT_NE(mapLoadError(dir / "rot.png").find("rot.pgw: rotated world files"), std::string::npos);
  writeGreyPng(dir / "short.png", 2, 2, {0, 0, 0, 0});
  writeText(dir / "short.pgw", "0.001\n0\n0\n");
  EXPECT_NE(mapLoadError(dir / "short.png").find("needs 6 lines"), std::string::npos);
  EXPECT_NE(mapLoadError(dir / "map.tif").find("unknown map format"), std::string::npos);
}

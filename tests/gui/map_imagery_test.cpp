// The imagery layer as a user loads it: a GeoTIFF in UTM zone 32N around the
// scenario's origin, four coloured quadrants; the rendered map shows each
// colour where its quadrant lies on the Earth.
#include <QApplication>
#include <QCheckBox>
#include <QTemporaryDir>
#include <QTest>

#include <gdal_priv.h>
#include <ogr_spatialref.h>

#include "asvsim/scenario/scenario.hpp"
#include "command_panel.hpp"
#include "main_window.hpp"
#include "map_view.hpp"

using namespace asvsim;
using namespace asvsim::gui;

namespace {

const char* kScenario = R"(name: imagery-test
duration_s: 60
origin: {lat_deg: 43.55, lon_deg: 10.30}
world: {map: none}
vessel:
  name: asv
  initial: {x_m: 0, y_m: 0, heading_deg: 0, speed_mps: 0}
  control: {mode: direct, rudder_deg: 0, nL_rpm: 0, nR_rpm: 0}
environment:
  current: {mode: manual, speed_kn: 0}
  wind: {mode: manual, speed_kn: 0}
  waves: {mode: off}
)";

// quadrant colours: top-left (north-west) red, top-right green, bottom-right blue, bottom-left yellow
const QRgb kQuadrant[4] = {qRgb(220, 0, 0), qRgb(0, 200, 0), qRgb(0, 0, 230), qRgb(240, 220, 0)};

/// A 400 m square GeoTIFF in UTM 32N (EPSG:32632), 2 m pixels, centred on
/// the scenario's origin; each quadrant one colour.
bool writeQuadrants(const QString& path) {
  GDALAllRegister();
  OGRSpatialReference wgs84, utm;
  wgs84.SetWellKnownGeogCS("WGS84");
  wgs84.SetAxisMappingStrategy(OAMS_TRADITIONAL_GIS_ORDER);
  utm.importFromEPSG(32632);
  utm.SetAxisMappingStrategy(OAMS_TRADITIONAL_GIS_ORDER);
  OGRCoordinateTransformation* t = OGRCreateCoordinateTransformation(&wgs84, &utm);
  double e = 10.30, n = 43.55;
  const bool ok = t != nullptr && t->Transform(1, &e, &n);
  OGRCoordinateTransformation::DestroyCT(t);
  if (!ok) return false;
  const int w = 200, h = 200;
  GDALDataset* ds = GetGDALDriverManager()->GetDriverByName("GTiff")->Create(path.toUtf8().constData(), w, h, 3, GDT_Byte, nullptr);
  if (ds == nullptr) return false;
  double gt[6] = {e - 200.0, 2.0, 0.0, n + 200.0, 0.0, -2.0};
  ds->SetGeoTransform(gt);
  ds->SetSpatialRef(&utm);
  std::vector<std::uint8_t> band(static_cast<std::size_t>(w * h));
  for (int b = 0; b < 3; ++b) {
    for (int y = 0; y < h; ++y)
      for (int x = 0; x < w; ++x) {
        const QRgb c = kQuadrant[y < h / 2 ? (x < w / 2 ? 0 : 1) : (x < w / 2 ? 3 : 2)];
        band[static_cast<std::size_t>(y * w + x)] = static_cast<std::uint8_t>(b == 0 ? qRed(c) : b == 1 ? qGreen(c) : qBlue(c));
      }
    if (ds->GetRasterBand(b + 1)->RasterIO(GF_Write, 0, 0, w, h, band.data(), w, h, GDT_Byte, 0, 0) != CE_None) return false;
  }
  GDALClose(ds);
  return true;
}

}  // namespace

class MapImageryTest : public QObject {
  Q_OBJECT

 private slots:
  void geoTiffInUtmIsDrawnWhereItLies() {
    QTemporaryDir dir;
    const QString tif = dir.filePath("quadrants.tif");
    QVERIFY(writeQuadrants(tif));
    Scenario s = parseScenario(kScenario, "<imagery test>");
    MainWindow w(s, kScenario, "");
    w.resize(1200, 800);
    w.show();
    QApplication::processEvents();
    w.runFor(0.0);
    MapView* map = w.mapView();
    QString err;
    QVERIFY2(map->loadImagery(tif, &err), qPrintable(err));
    QCOMPARE(map->style(), MapView::Style::kImagery);
    QVERIFY2(map->imageryCrs().contains("UTM zone 32N"), qPrintable(map->imageryCrs()));
    w.commandPanel()->show_grid->setChecked(false);
    QApplication::processEvents();
    const QImage img = map->grab().toImage();
    // 100 m from the origin into each quadrant (x north, y east), away from the vessel at the origin
    const double at[4][2] = {{100, -100}, {100, 100}, {-100, 100}, {-100, -100}};
    for (int q = 0; q < 4; ++q) {
      const QPoint p = map->toScreen(at[q][0], at[q][1]).toPoint();
      QVERIFY2(img.rect().contains(p), qPrintable(QString("quadrant %1 off screen").arg(q)));
      const QRgb c = img.pixel(p);
      QVERIFY2(std::abs(qRed(c) - qRed(kQuadrant[q])) < 8 && std::abs(qGreen(c) - qGreen(kQuadrant[q])) < 8 &&
                   std::abs(qBlue(c) - qBlue(kQuadrant[q])) < 8,
               qPrintable(QString("quadrant %1: found #%2").arg(q).arg(c, 6, 16, QChar('0'))));
    }
    // 250 m out, beyond the image's 200 m half-width: not the image's colours
    const QRgb outside = img.pixel(map->toScreen(250.0, 250.0).toPoint());
    for (const QRgb c : kQuadrant) QVERIFY(outside != c);
  }

  void aFileThatIsNotImageryIsRefusedWithItsReason() {
    QTemporaryDir dir;
    Scenario s = parseScenario(kScenario, "<imagery test>");
    MainWindow w(s, kScenario, "");
    QString err;
    QVERIFY(!w.mapView()->loadImagery(dir.filePath("missing.tif"), &err));
    QVERIFY2(err.contains("missing.tif: no such file"), qPrintable(err));
    QVERIFY(!w.mapView()->hasImagery());
    QCOMPARE(w.mapView()->style(), MapView::Style::kChart);
  }
};

QTEST_MAIN(MapImageryTest)
#include "map_imagery_test.moc"

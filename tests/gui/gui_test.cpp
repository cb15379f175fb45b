// The GUI driven through its real widgets on the offscreen platform: drops,
// dialogs, mouse clicks and drags, wheel, buttons, panels, save and reopen.
#include <algorithm>
#include <cmath>
#include <functional>

#include <QApplication>
#include <QListWidget>
#include <QCheckBox>
#include <QDialog>
#include <QDrag>
#include <QDoubleSpinBox>
#include <QDragEnterEvent>
#include <QDropEvent>
#include <QMimeData>
#include <QPushButton>
#include <QTemporaryDir>
#include <QTest>
#include <QTimer>
#include <QAction>
#include <QComboBox>
#include <QStatusBar>
#include <QWheelEvent>

#include "asvsim/core/units.hpp"
#include "asvsim/scenario/scenario.hpp"
#include "command_panel.hpp"
#include "dialogs.hpp"
#include "main_window.hpp"
#include "map_view.hpp"
#include "panels.hpp"
#include "sim_source.hpp"
#include "sim_worker.hpp"
#include "gui_test_support.hpp"

using namespace asvsim;
using namespace asvsim::gui;
using namespace asvsim::gui::testing;

namespace {

// open sea, the vessel at rest heading 300 deg, no current, no wind, waves from the wind
const char* kBase = R"(name: gui-test
duration_s: 600
seed: 3
world:
  map: none
  boats:
    - {x_m: 40, y_m: 0, heading_deg: 90, speed_mps: 0, length_m: 8, width_m: 3}
vessel:
  name: asv
  initial: {x_m: 0, y_m: 0, heading_deg: 300, speed_mps: 0}
  control: {mode: direct, rudder_deg: 0, nL_rpm: 0, nR_rpm: 0}
environment:
  current: {mode: manual, speed_kn: 0}
  wind: {mode: manual, speed_kn: 0}
  waves: {mode: from_wind}
)";

/// A source without run controls (as the attached one): a fixed snapshot, edits taken and dropped.
class NoRunControlsSource : public SimSource {
 public:
  explicit NoRunControlsSource(const Scenario& s) {
    auto snap = std::make_shared<Snapshot>();
    snap->scenario_name = s.name;
    snap->t_s = 12.5;
    snap_ = snap;
  }
  SnapshotPtr latest() const override { return snap_; }
  SourceCapabilities capabilities() const override {
    SourceCapabilities c;
    c.why_run = "no clock here";
    c.why_recording = "no recorder here";
    c.why_open = "no scenario here";
    return c;
  }
  ConnectionInfo connection() const override {
    ConnectionInfo c;
    c.state = ConnectionInfo::State::kConnected;
    return c;
  }
  bool inProcess() const override { return false; }
  void addBoat(const BoatDef&) override { ++edits; }
  void moveBoat(BoatId, double, double) override { ++edits; }
  void addShallow(const ShallowDef&) override { ++edits; }
  void setWind(const FieldEdit&) override { ++edits; }
  void setCurrent(const FieldEdit&) override { ++edits; }
  void setWaves(const WaveEdit&) override { ++edits; }
  void sendMoveTo(std::size_t, const MoveTo&) override { ++edits; }
  void runFor(double) override { QApplication::processEvents(); }
  int edits = 0;

 private:
  SnapshotPtr snap_;
};

}  // namespace

class GuiTest : public QObject {
  Q_OBJECT

  std::unique_ptr<MainWindow> window(const std::string& yaml = kBase) {
    Scenario s = parseScenario(yaml, "<gui test>");
    auto w = std::make_unique<MainWindow>(s, yaml, "");
    w->resize(1400, 900);
    w->show();
    QApplication::processEvents();
    w->runFor(0.0);  // applies pending commands, publishes
    return w;
  }

 private slots:
  void droppedBoatAcceptedIsAdded() {
    auto w = window();
    MapView* map = w->mapView();
    const std::size_t before = w->snapshot()->boats.size();
    const QPoint at = QPoint(map->width() / 2 + 120, map->height() / 2 - 60);
    const Vec2 expect = map->toWorld(at);
    onDialog<BoatDialog>([](BoatDialog* d) {
      d->findChild<QDoubleSpinBox*>("length")->setValue(12.0);
      d->findChild<QDoubleSpinBox*>("speed")->setValue(0.0);
      d->accept();
    });
    dropIcon(map, w->commandPanel()->boat_icon, at);
    w->runFor(0.0);
    const SnapshotPtr s = w->snapshot();
    QCOMPARE(s->boats.size(), before + 1);
    const BoatView& b = s->boats.back();
    QVERIFY(std::abs(b.state.x_m - expect.x) < 0.01);
    QVERIFY(std::abs(b.state.y_m - expect.y) < 0.01);
    QCOMPARE(b.def.length_m, 12.0);
  }

  void aRealDragOfTheBoatIconAddsABoat() {
    // QDrag::exec with Qt's own drag (QSimpleDrag): while its event loop runs, mouse moves and
    // the release over the map (timers) are what the user's hand would make. The offscreen
    // platform's drag ends at once without a drop (QOffscreenDrag::drag returns IgnoreAction),
    // so ctest runs this function again on the minimal platform (gui_test_real_drag)
    if (QGuiApplication::platformName() == "offscreen")
      QSKIP("the offscreen platform has no drag loop; ctest gui_test_real_drag runs this on the minimal platform");
    auto w = window();
    MapView* map = w->mapView();
    DragIcon* icon = w->commandPanel()->boat_icon;
    const std::size_t before = w->snapshot()->boats.size();
    const QPoint at(map->width() / 2 - 90, map->height() / 2 + 70);
    const Vec2 expect = map->toWorld(at);
    bool dragging = false;
    QTimer::singleShot(100, map, [&] {
      dragging = true;  // inside QDrag::exec
      QTest::mouseMove(map, at - QPoint(40, 0));
      QTest::mouseMove(map, at);
      QTimer::singleShot(50, map, [&] { QTest::mouseRelease(map, Qt::LeftButton, Qt::NoModifier, at); });
    });
    QTimer::singleShot(10000, map, [] { QDrag::cancel(); });  // never hang
    onDialog<BoatDialog>([](BoatDialog* d) {
      d->findChild<QDoubleSpinBox*>("length")->setValue(14.0);
      d->findChild<QDoubleSpinBox*>("speed")->setValue(0.0);
      d->accept();
    });
    QTest::mousePress(icon, Qt::LeftButton, Qt::NoModifier, QPoint(10, 10));
    QTest::mouseMove(icon, QPoint(10 + 3 * QApplication::startDragDistance(), 10));  // starts the drag; returns when it ends
    QVERIFY(dragging);
    w->runFor(0.0);
    const SnapshotPtr s = w->snapshot();
    QCOMPARE(s->boats.size(), before + 1);
    // QSimpleDrag drops at the integer native position of the cursor: within two pixels
    const double px = 2.0 / map->scale();
    QVERIFY2(std::abs(s->boats.back().state.x_m - expect.x) < px && std::abs(s->boats.back().state.y_m - expect.y) < px,
             qPrintable(QString("boat at %1, %2; released at %3, %4")
                            .arg(s->boats.back().state.x_m)
                            .arg(s->boats.back().state.y_m)
                            .arg(expect.x)
                            .arg(expect.y)));
    QCOMPARE(s->boats.back().def.length_m, 14.0);
  }

  void droppedBoatCancelledAddsNone() {
    auto w = window();
    const std::size_t before = w->snapshot()->boats.size();
    onDialog<BoatDialog>([](BoatDialog* d) { d->reject(); });
    dropIcon(w->mapView(), w->commandPanel()->boat_icon, QPoint(200, 200));
    w->runFor(0.0);
    QCOMPARE(w->snapshot()->boats.size(), before);
  }

  void droppedShallowAcceptedIsAdded() {
    auto w = window();
    MapView* map = w->mapView();
    const QPoint at(map->width() / 2 - 100, map->height() / 2 + 40);
    const Vec2 expect = map->toWorld(at);
    onDialog<ShallowDialog>([](ShallowDialog* d) {
      d->findChild<QDoubleSpinBox*>("depth")->setValue(0.3);
      d->accept();
    });
    dropIcon(map, w->commandPanel()->shallow_icon, at);
    w->runFor(0.0);
    QCOMPARE(w->snapshot()->shallows.size(), std::size_t{1});
    QVERIFY(std::abs(w->snapshot()->shallows[0].def.x_m - expect.x) < 0.01);
    QCOMPARE(w->snapshot()->shallows[0].def.depth_m, 0.3);
  }

  void moveToPlacedWithTheMouseStartsTheVessel() {
    auto w = window();
    MapView* map = w->mapView();
    QTest::mouseClick(w->commandPanel()->move_to, Qt::LeftButton);
    QCOMPARE(map->tool(), MapView::Tool::kMoveTo);
    // 100 px east of the vessel (the view follows it, so it is at the centre)
    const QPoint at(map->width() / 2 + 100, map->height() / 2);
    const Vec2 goal = map->toWorld(at);
    QVERIFY(goal.y > 50.0);
    onDialog<MoveToDialog>([](MoveToDialog* d) { d->accept(); });
    QTest::mouseClick(map, Qt::LeftButton, Qt::NoModifier, at);
    w->runFor(40.0);
    const SnapshotPtr s = w->snapshot();
    QCOMPARE(s->waypoints.size(), std::size_t{1});
    QVERIFY(std::abs(s->waypoints[0].wp2.y_m - goal.y) < 0.0051);  // the dialog shows centimetres
    const Sample& v = s->vessels[0].sample;
    const double d0 = std::hypot(goal.x, goal.y);
    const double d1 = std::hypot(goal.x - v.x_m, goal.y - v.y_m);
    QVERIFY2(d1 < d0 - 25.0, qPrintable(QString("distance %1 -> %2").arg(d0).arg(d1)));
    QVERIFY(v.y_m > 20.0);
  }

  void zoomIsOneQuarterPerStep() {
    auto w = window();
    MapView* map = w->mapView();
    const double s0 = map->scale();
    QTest::mouseClick(w->commandPanel()->zoom_in, Qt::LeftButton);
    QCOMPARE(map->zoomLevel(), 1);
    QVERIFY(std::abs(map->scale() / s0 - 1.25) < 1e-12);
    QTest::mouseClick(w->commandPanel()->zoom_out, Qt::LeftButton);
    QTest::mouseClick(w->commandPanel()->zoom_out, Qt::LeftButton);
    QVERIFY(std::abs(map->scale() / s0 - 1.0 / 1.25) < 1e-12);
    const QPointF c(map->width() / 2.0, map->height() / 2.0);
    QWheelEvent up(c, map->mapToGlobal(c), QPoint(), QPoint(0, 240), Qt::NoButton, Qt::NoModifier, Qt::NoScrollPhase, false);
    QApplication::sendEvent(map, &up);
    QCOMPARE(map->zoomLevel(), 1);
    QVERIFY(std::abs(map->scale() / s0 - 1.25) < 1e-12);
    QWheelEvent down(c, map->mapToGlobal(c), QPoint(), QPoint(0, -120), Qt::NoButton, Qt::NoModifier, Qt::NoScrollPhase, false);
    QApplication::sendEvent(map, &down);
    QCOMPARE(map->zoomLevel(), 0);
    QVERIFY(std::abs(map->scale() - s0) < 1e-15);
  }

  void manualWindChangesTheWavesShown() {
    auto w = window();
    w->runFor(1.0);
    QCOMPARE(w->waveView()->shownWaves().period_s, 0.0);  // no wind, no waves
    CommandPanel* p = w->commandPanel();
    QTest::mouseClick(p->wind_manual, Qt::LeftButton);
    QVERIFY(p->wind_speed_kn->isEnabled());
    p->wind_speed_kn->setValue(20.0);
    w->runFor(1.0);
    const WaveState expect = wavesFromWind(knotsToMps(20.0), 0.0, 20.0);
    const WaveState shown = w->waveView()->shownWaves();
    QVERIFY2(std::abs(shown.amplitude_m - expect.amplitude_m) < 1e-9, qPrintable(w->waveView()->infoText()));
    QVERIFY(std::abs(shown.period_s - expect.period_s) < 1e-9);
    QVERIFY(w->waveView()->infoText().contains(QString::number(expect.amplitude_m, 'f', 3)));
  }

  void hidingTheGridRemovesItFromTheImage() {
    auto w = window();
    MapView* map = w->mapView();
    QCheckBox* grid = w->commandPanel()->show_grid;
    QVERIFY(grid->isChecked());
    const QImage with = map->grab().toImage();
    const QPoint box(6, grid->height() / 2);  // on the check indicator
    QTest::mouseClick(grid, Qt::LeftButton, Qt::NoModifier, box);
    QVERIFY(!map->showGrid());
    const QImage without = map->grab().toImage();
    QTest::mouseClick(grid, Qt::LeftButton, Qt::NoModifier, box);
    const QImage again = map->grab().toImage();
    QCOMPARE(with.size(), without.size());
    int differ = 0;
    for (int y = 0; y < with.height(); ++y)
      for (int x = 0; x < with.width(); ++x) differ += with.pixel(x, y) != without.pixel(x, y);
    // whole grid lines: at least a few full-height columns of pixels
    QVERIFY2(differ > 2 * map->height(), qPrintable(QString::number(differ)));
    QVERIFY(with == again);
  }

  void propertiesShowTheSimulatedHeading() {
    auto w = window();
    w->runFor(2.0);
    const double psi = w->snapshot()->vessels[0].sample.heading_deg;
    QVERIFY(std::abs(psi - 300.0) < 1e-6);
    QCOMPARE(w->properties()->valueText("psi"), QString::number(psi, 'f', 1));
    QCOMPARE(w->properties()->valueText("psi"), QString("300.0"));
    QCOMPARE(w->properties()->valueText("t"), QString("2.00"));
  }

  void draggingABoatMovesIt() {
    auto w = window();
    MapView* map = w->mapView();
    map->setZoomLevel(3);
    QApplication::processEvents();
    const BoatView b = w->snapshot()->boats.at(0);
    const QPoint from = map->toScreen(b.state.x_m, b.state.y_m).toPoint();
    QCOMPARE(map->boatAt(from), 0);
    QVERIFY(map->toolTipAt(from).startsWith("boat"));
    QTest::mousePress(map, Qt::LeftButton, Qt::NoModifier, from);
    QTest::mouseMove(map, from + QPoint(30, 10));
    QTest::mouseMove(map, from + QPoint(60, 20));
    QTest::mouseRelease(map, Qt::LeftButton, Qt::NoModifier, from + QPoint(60, 20));
    w->runFor(0.0);
    const BoatView moved = w->snapshot()->boats.at(0);
    const double s = map->scale();
    QVERIFY2(std::abs(moved.state.y_m - (b.state.y_m + 60 / s)) < 1.0 / s,
             qPrintable(QString("y %1 expected %2").arg(moved.state.y_m).arg(b.state.y_m + 60 / s)));
    QVERIFY(std::abs(moved.state.x_m - (b.state.x_m - 20 / s)) < 1.0 / s);
  }

  void tooltipsOnArrowsAndShallows() {
    auto w = window();
    MapView* map = w->mapView();
    map->setZoomLevel(-12);  // the 500 m field grid in view
    QApplication::processEvents();
    const SnapshotPtr s = w->snapshot();
    QVERIFY(!s->current_arrows.empty());
    const Arrow& a = s->current_arrows[s->current_arrows.size() / 2];
    QString tip = map->toolTipAt(map->toScreen(a.x_m, a.y_m));
    QVERIFY2(tip.startsWith("current") || tip.startsWith("wind"), qPrintable(tip));
  }

  void savingThenReopeningReproducesTheWorld() {
    auto w = window();
    BoatDef b;
    b.x_m = -120;
    b.y_m = 75;
    b.heading_rad = degToRad(45);
    b.speed_mps = 0.0;
    b.length_m = 15;
    w->worker().addBoat(b);
    ShallowDef sh;
    sh.x_m = 60;
    sh.y_m = -30;
    sh.length_m = 30;
    sh.width_m = 8;
    sh.axis_rad = degToRad(20);
    sh.depth_m = 0.4;
    w->worker().addShallow(sh);
    QTest::mouseClick(w->commandPanel()->current_manual, Qt::LeftButton);  // off: automatic
    QTest::mouseClick(w->commandPanel()->current_manual, Qt::LeftButton);  // manual again
    w->commandPanel()->current_speed_kn->setValue(1.25);
    w->commandPanel()->current_toward_deg->setValue(135);
    w->runFor(0.5);
    const SnapshotPtr before = w->snapshot();
    QTemporaryDir dir;
    const QString path = dir.filePath("saved.yaml");
    QString err;
    QVERIFY2(w->saveScenarioFile(path, &err), qPrintable(err));

    auto w2 = window();
    QVERIFY2(w2->openScenarioFile(path, &err), qPrintable(err));
    w2->runFor(0.0);
    const SnapshotPtr after = w2->snapshot();
    QCOMPARE(after->boats.size(), before->boats.size());
    for (std::size_t i = 0; i < before->boats.size(); ++i) {
      QVERIFY(std::abs(after->boats[i].state.x_m - before->boats[i].state.x_m) < 1e-9);
      QVERIFY(std::abs(after->boats[i].state.y_m - before->boats[i].state.y_m) < 1e-9);
      QVERIFY(std::abs(after->boats[i].state.heading_rad - before->boats[i].state.heading_rad) < 1e-9);
      QCOMPARE(after->boats[i].def.length_m, before->boats[i].def.length_m);
    }
    QCOMPARE(after->shallows.size(), std::size_t{1});
    QCOMPARE(after->shallows[0].def.depth_m, 0.4);
    QVERIFY(std::abs(after->shallows[0].def.axis_rad - degToRad(20)) < 1e-9);
    QVERIFY(after->environment.current.manual);
    QVERIFY(std::abs(after->environment.current.manual_speed_mps - knotsToMps(1.25)) < 1e-9);
    QVERIFY(std::abs(after->environment.current.manual_toward_rad - degToRad(135)) < 1e-9);
    QVERIFY(w2->commandPanel()->current_manual->isChecked());
    QCOMPARE(w2->commandPanel()->current_speed_kn->value(), 1.25);
  }

  void savingWritesTheVesselsPresentStateAsItsStart() {
    // under way and turning: after 20 s the vessel is far from its start, heading and speed changed
    const std::string yaml = R"(name: gui-save-state
duration_s: 600
world: {map: none}
vessel:
  name: asv
  initial: {x_m: 5, y_m: -3, heading_deg: 300, speed_mps: 0}
  control: {mode: direct, rudder_deg: 6, nL_rpm: 900, nR_rpm: 900}
environment:
  current: {mode: manual, speed_kn: 0}
  wind: {mode: manual, speed_kn: 0}
  waves: {mode: off}
)";
    auto w = window(yaml);
    w->runFor(20.0);
    const Sample now = w->snapshot()->vessels.at(0).sample;
    QVERIFY2(std::hypot(now.x_m - 5.0, now.y_m + 3.0) > 10.0 && now.u_mps > 0.5,
             qPrintable(QString("x %1 y %2 u %3").arg(now.x_m).arg(now.y_m).arg(now.u_mps)));
    QVERIFY(std::abs(now.heading_deg - 300.0) > 20.0);
    QTemporaryDir dir;
    QString err;
    // Save…: the saved scenario starts where the vessel is now, with its heading and surge speed
    const QString path = dir.filePath("present.yaml");
    QVERIFY2(w->saveScenarioFile(path, &err), qPrintable(err));
    auto w2 = window();
    QVERIFY2(w2->openScenarioFile(path, &err), qPrintable(err));
    w2->runFor(0.0);
    const Sample start = w2->snapshot()->vessels.at(0).sample;
    QCOMPARE(w2->snapshot()->t_s, 0.0);
    QCOMPARE(start.x_m, now.x_m);  // written with 17 digits: bit for bit
    QCOMPARE(start.y_m, now.y_m);
    QVERIFY(std::abs(start.heading_deg - now.heading_deg) < 1e-9);
    QCOMPARE(start.u_mps, now.u_mps);
    QCOMPARE(w2->properties()->valueText("x"), QString::number(now.x_m, 'f', 2));
    // the reopened run goes on like the first: the same commands from the same state
    w2->runFor(1.0);
    QVERIFY(std::hypot(w2->snapshot()->vessels[0].sample.x_m - now.x_m, w2->snapshot()->vessels[0].sample.y_m - now.y_m) > 0.5);
    // Save (original start)…: the loaded file's initial
    const QString orig = dir.filePath("original.yaml");
    QVERIFY2(w->saveScenarioFile(orig, &err, MainWindow::SaveStart::kOriginal), qPrintable(err));
    const Scenario back = loadScenario(orig.toStdString());
    QCOMPARE(back.vessels.at(0).initial.x_m, 5.0);
    QCOMPARE(back.vessels[0].initial.y_m, -3.0);
    QVERIFY(std::abs(back.vessels[0].initial.heading_rad - degToRad(300.0)) < 1e-12);
    QCOMPARE(back.vessels[0].initial.u_mps, 0.0);
  }

  void faultsAreListedNotMarkedOnTheMap() {
    const std::string yaml = std::string(kBase) + "faults:\n  - {kind: rudder_jammed, t_s: 0.5, duration_s: 0.5, angle_deg: 10}\n";
    auto w = window(yaml);
    w->runFor(2.0);
    const SnapshotPtr s = w->snapshot();
    std::vector<std::string> kinds;
    for (const SimEvent& e : s->events) kinds.push_back(e.kind);
    QVERIFY(std::count(kinds.begin(), kinds.end(), "fault_start") == 1);
    QVERIFY(std::count(kinds.begin(), kinds.end(), "fault_end") == 1);
    // in the event list, with the fault named
    QStringList listed;
    for (int i = 0; i < w->eventList()->count(); ++i) listed << w->eventList()->item(i)->text();
    QVERIFY2(listed.filter("fault_start rudder_jammed at 10 deg").size() == 1, qPrintable(listed.join("\n")));
    QVERIFY(listed.filter("fault_end").size() == 1);
    // on a map of its own: the faults draw nothing; a collision at the same place draws its marker
    MapView map;
    map.resize(500, 400);
    map.setZoomLevel(3);
    map.show();
    auto without = std::make_shared<Snapshot>(*s);
    without->events.clear();
    auto collided = std::make_shared<Snapshot>(*without);
    SimEvent hit = s->events.front();
    hit.kind = "collision";
    hit.x_m += 5.0;  // off the vessel's hull
    collided->events.push_back(hit);
    const auto image = [&map](SnapshotPtr snap) {
      map.setSnapshot(std::move(snap));
      return map.grab().toImage();
    };
    const QImage plain = image(without), faults = image(s), contact = image(collided);
    QVERIFY(s->events.front().kind.starts_with("fault"));
    QVERIFY(faults == plain);
    QVERIFY(contact != plain);
  }

  void runControlsStepAndReset() {
    auto w = window();
    w->stepRun();
    w->runFor(0.0);
    QVERIFY(std::abs(w->snapshot()->t_s - 0.05) < 1e-9);
    w->setSpeed(0.0);
    w->startRun();
    QTRY_VERIFY_WITH_TIMEOUT((w->refresh(), w->snapshot()->t_s > 5.0), 10000);
    w->pauseRun();
    w->resetRun();
    w->runFor(0.0);
    QCOMPARE(w->snapshot()->t_s, 0.0);
    QVERIFY(!w->snapshot()->running);
  }

  void theInProcessSourceOffersRunControlsAndTheWindowEnablesThem() {
    auto w = window();
    QVERIFY(w->source().runControls() != nullptr);
    for (const char* name : {"startAction", "pauseAction", "stepAction", "resetAction", "recordAction", "openAction"}) {
      auto* a = w->findChild<QAction*>(name);
      QVERIFY2(a && a->isEnabled(), name);
    }
    QVERIFY(w->findChild<QComboBox*>("speedCombo")->isEnabled());
  }

  void aSourceWithoutRunControlsHasThemDisabledAndSaysWhy() {
    Scenario s = parseScenario(kBase, "<gui test>");
    auto src = std::make_unique<NoRunControlsSource>(s);
    NoRunControlsSource* raw = src.get();
    QVERIFY(raw->runControls() == nullptr);
    MainWindow w(s, kBase, "", std::move(src));
    w.resize(1000, 700);
    w.show();
    QApplication::processEvents();
    for (const char* name : {"startAction", "pauseAction", "stepAction", "resetAction"}) {
      auto* a = w.findChild<QAction*>(name);
      QVERIFY2(a && !a->isEnabled(), name);
      QCOMPARE(a->toolTip(), QString("no clock here"));
    }
    QVERIFY(!w.findChild<QComboBox*>("speedCombo")->isEnabled());
    QCOMPARE(w.findChild<QAction*>("recordAction")->toolTip(), QString("no recorder here"));
    QCOMPARE(w.findChild<QAction*>("openAction")->toolTip(), QString("no scenario here"));
    // called anyway (a shortcut, a script): nothing runs, the window says why
    w.startRun();
    w.stepRun();
    w.resetRun();
    w.setSpeed(4.0);
    w.refresh();
    QCOMPARE(w.snapshot()->t_s, 12.5);
    w.setRecording(true, "never.csv");
    QVERIFY(!w.findChild<QAction*>("recordAction")->isChecked());
    QCOMPARE(w.statusBar()->currentMessage(), QString("no recorder here"));
    QVERIFY(!QFile::exists("never.csv"));
    QString err;
    QVERIFY(!w.openScenarioFile(QString(ASVSIM_SOURCE_DIR) + "/scenarios/default.yaml", &err));
    QCOMPARE(err, QString("no scenario here"));
    // the edits still go to the source
    QVERIFY(w.commandPanel()->wind_manual->isEnabled());
  }

  void recordingWritesTheTimeSeries() {
    auto w = window();
    QTemporaryDir dir;
    const QString path = dir.filePath("ts.csv");
    w->setRecording(true, path);
    w->runFor(1.0);
    w->setRecording(false);
    w->runFor(0.0);
    QFile f(path);
    QVERIFY(f.open(QIODevice::ReadOnly));
    const QList<QByteArray> lines = f.readAll().trimmed().split('\n');
    QVERIFY(lines.first().startsWith("t_s"));
    QCOMPARE(lines.size(), 1 + 1 + 20);  // header, t = 0, 20 control periods
  }
};

QTEST_MAIN(GuiTest)
#include "gui_test.moc"

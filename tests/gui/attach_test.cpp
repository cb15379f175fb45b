// Attach mode: the window attached to a real `asvsim serve` (a child process
// on a Unix socket in a temporary directory) over the native protocol. Every
// server is started with --duration and --max-wall, so it ends by itself; the
// test kills it on teardown. Every wait is bounded.
#include <algorithm>
#include <cmath>
#include <fstream>
#include <memory>
#include <sstream>

#include <QAction>
#include <QApplication>
#include <QCheckBox>
#include <QDoubleSpinBox>
#include <QFile>
#include <QJsonDocument>
#include <QJsonObject>
#include <QProcess>
#include <QPushButton>
#include <QTemporaryDir>
#include <QTest>
#include <QToolBar>
#include <QDir>
#include <QElapsedTimer>
#include <QLabel>
#include <QListWidget>
#include <QStatusBar>

#include "asvsim/core/units.hpp"
#include "asvsim/scenario/scenario.hpp"
#include "command_panel.hpp"
#include "connection_panel.hpp"
#include "main_window.hpp"
#include "panels.hpp"
#include "dialogs.hpp"
#include "gui_test_support.hpp"
#include "map_view.hpp"
#include "remote_source.hpp"

using namespace asvsim;
using namespace asvsim::gui;
using namespace asvsim::gui::testing;

namespace {

const QString kScenario = QString(ASVSIM_SOURCE_DIR) + "/scenarios/validation/4.2-autopilot-current.yaml";

std::string slurp(const QString& path) {
  std::ifstream in(path.toStdString());
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

/// `asvsim serve` in a child process; killed (and reaped) by the destructor.
class Server {
 public:
  /// Realtime at 5x: the 4.2 run's 280 s take 56 s of wall time, --max-wall 45 ends it sooner.
  /// `extra`: more arguments (e.g. `--set key=value`); `run`: the clock and duration.
  Server(const QString& socket, const QString& run_dir, const QStringList& extra = {},
         const QStringList& run = {"--clock", "realtime", "--speed", "5", "--duration", "280"},
         const QString& scenario = kScenario) {
    proc_.setProcessChannelMode(QProcess::ForwardedErrorChannel);
    proc_.start(ASVSIM_CLI, QStringList{"serve", scenario, "--listen", "unix:" + socket, "--run-dir", run_dir} + run +
                                QStringList{"--max-wall", "45", "--quiet"} + extra);
    ready_ = proc_.waitForStarted(10000);
    QElapsedTimer t;
    t.start();
    while (ready_ && !QFile::exists(run_dir + "/endpoints.json") && t.elapsed() < 20000) {
      if (proc_.state() != QProcess::Running) {
        ready_ = false;
        break;
      }
      QTest::qWait(20);
    }
    ready_ = ready_ && QFile::exists(run_dir + "/endpoints.json");
  }
  ~Server() { kill(); }
  /// SIGTERM: the server stops as at its end and writes summary.json.
  bool stop() {
    proc_.terminate();
    return proc_.waitForFinished(10000) && proc_.exitCode() == 0;
  }
  bool ready() const { return ready_; }
  void kill() {
    if (proc_.state() != QProcess::NotRunning) {
      proc_.kill();
      proc_.waitForFinished(5000);
    }
  }

 private:
  QProcess proc_;
  bool ready_ = false;
};

}  // namespace

class AttachTest : public QObject {
  Q_OBJECT

  QTemporaryDir dir_{QDir::tempPath() + "/asvsim_attach_XXXXXX"};
  std::unique_ptr<Server> server_;
  std::unique_ptr<MainWindow> w_;
  int runs_ = 0;
  QString scenario_ = kScenario;  ///< served and attached with

  QString socket() const { return dir_.path() + "/s.sock"; }
  QString startServer(const QStringList& extra = {},
                      const QStringList& clock = {"--clock", "realtime", "--speed", "5", "--duration", "280"}) {
    const QString run = dir_.path() + QString("/run%1").arg(++runs_);
    server_ = std::make_unique<Server>(socket(), run, extra, clock, scenario_);
    return run;
  }
  void attach() {
    const std::string text = slurp(scenario_);
    Scenario sc = loadScenario(scenario_.toStdString());
    w_ = std::make_unique<MainWindow>(sc, text, scenario_.toStdString(),
                                      std::make_unique<RemoteSource>("unix:" + socket(), sc));
    w_->resize(1400, 900);
    w_->show();
  }
  QString state() {
    w_->refresh();
    return w_->connectionPanel()->stateText();
  }
  double shownT() {
    w_->refresh();
    return w_->properties()->valueText("t").toDouble();
  }

 private slots:
  void init() {
    QVERIFY(dir_.isValid());
    startServer();
    QVERIFY2(server_->ready(), "asvsim serve did not start listening");
    attach();
    QTRY_COMPARE_WITH_TIMEOUT(state(), QString("connected"), 10000);
  }

  void cleanup() {
    w_.reset();
    server_.reset();
    scenario_ = kScenario;
  }

  void propertiesShowTheServedVesselAdvancing() {
    // wait for states (t > 0.5 s simulated)
    QTRY_VERIFY_WITH_TIMEOUT(shownT() > 0.5, 10000);
    const double t0 = shownT();
    const double x0 = w_->properties()->valueText("x").toDouble();
    const double y0 = w_->properties()->valueText("y").toDouble();
    // 4.2: 1.5 m/s north through a 2 kn current toward the east, heading held at 0 deg
    QTRY_VERIFY_WITH_TIMEOUT(shownT() > t0 + 5.0, 10000);
    const SnapshotPtr s = w_->snapshot();
    const Sample& v = s->vessels.at(0).sample;
    QCOMPARE(w_->properties()->valueText("psi"), QString::number(v.heading_deg, 'f', 1));
    QCOMPARE(w_->properties()->valueText("x"), QString::number(v.x_m, 'f', 2));
    const double heading_err = std::min(v.heading_deg, 360.0 - v.heading_deg);
    QVERIFY2(heading_err < 15.0, qPrintable(QString::number(v.heading_deg)));
    QVERIFY2(v.x_m > x0 + 2.0, qPrintable(QString("x %1 -> %2").arg(x0).arg(v.x_m)));
    QVERIFY2(v.y_m > y0 + 2.0, qPrintable(QString("y %1 -> %2").arg(y0).arg(v.y_m)));
    QCOMPARE(QString::fromStdString(s->vessels[0].name), QString("hydronet"));
    QVERIFY(s->history.size() > 10);
    QVERIFY(s->vessels[0].track.size() > 2);
    // the connection panel: messages flow; state, environment, events subscribed; laser & co. not offered
    QTRY_VERIFY_WITH_TIMEOUT(w_->connectionPanel()->rateText().split(' ').value(0).toDouble() > 10.0, 5000);
    const ConnectionInfo c = w_->source().connection();
    QVERIFY(c.topics.contains("state") && c.topics.contains("environment") && c.topics.contains("events"));
    QVERIFY(c.server.contains("realtime"));
    // the server's `status` topic (peers message): the GUI itself is one of its clients
    QVERIFY(c.topics.contains("status"));
    QTRY_VERIFY_WITH_TIMEOUT(w_->connectionPanel()->peerTexts().join("\n").contains("asvsim-gui"), 5000);
  }

  void runControlsTheServerDoesNotOfferAreDisabled() {
    auto* tb = w_->findChild<QToolBar*>("runToolBar");
    for (const char* name : {"startAction", "pauseAction", "stepAction", "resetAction", "recordAction", "openAction",
                            "saveAction", "saveOriginalAction"}) {
      QAction* a = nullptr;
      for (QAction* x : tb->actions())
        if (x->objectName() == name) a = x;
      QVERIFY2(a && !a->isEnabled(), name);
      QVERIFY(a->toolTip().startsWith("attached"));
    }
    // the server speaks move_to and the boat/shallow edits (its welcome lists the
    // move_to topic): those controls stay on, as do the environment edits
    QVERIFY(w_->commandPanel()->move_to->isEnabled());
    QVERIFY(w_->commandPanel()->boat_icon->isEnabled());
    QVERIFY(w_->commandPanel()->wind_manual->isEnabled());
  }

  void manualWindInThePanelChangesTheServedWorld() {
    QTRY_VERIFY_WITH_TIMEOUT(shownT() > 0.2, 10000);
    QCOMPARE(w_->waveView()->shownWaves().period_s, 0.0);  // 4.2: no wind, no waves
    CommandPanel* p = w_->commandPanel();
    QVERIFY(p->wind_manual->isChecked());  // the scenario's manual 0 kn
    QVERIFY(p->wind_speed_kn->isEnabled());
    p->wind_speed_kn->setValue(20.0);
    // the served world answers with its environment: Pierson-Moskowitz waves for 20 kn
    const WaveState expect = wavesFromWind(knotsToMps(20.0), degToRad(180.0), 20.0);
    QTRY_VERIFY_WITH_TIMEOUT(std::abs(w_->waveView()->shownWaves().amplitude_m - expect.amplitude_m) < 1e-9, 10000);
    QVERIFY(std::abs(w_->waveView()->shownWaves().period_s - expect.period_s) < 1e-9);
    const SnapshotPtr s = w_->snapshot();
    QVERIFY(s->environment.wind.manual);
    QVERIFY(std::abs(s->environment.wind.manual_speed_mps - knotsToMps(20.0)) < 1e-9);
    // and the states at the vessel carry the new wind
    QTRY_VERIFY_WITH_TIMEOUT(std::abs(w_->snapshot()->vessels.at(0).sample.wind_speed_mps - knotsToMps(20.0)) < 1e-6, 5000);
  }

  void servedBoatsAndShallowsAreDrawnAndEditedFromTheMap() {
    QTRY_VERIFY_WITH_TIMEOUT(shownT() > 0.2, 10000);
    QVERIFY(w_->source().connection().topics.contains("world"));
    QVERIFY(w_->snapshot()->boats.empty());  // 4.2 has none
    MapView* map = w_->mapView();
    map->setZoomLevel(2);
    map->setTool(MapView::Tool::kHand);  // the view stays put while the served vessel sails on
    QApplication::processEvents();
    // the boat icon dropped west of the vessel, the dialog accepted: add_boat goes to the server,
    // and the boat comes back in its `world` messages
    const Sample v0 = w_->snapshot()->vessels.at(0).sample;
    const QPoint at = (map->toScreen(v0.x_m, v0.y_m) + QPointF(-120, -40)).toPoint();
    const Vec2 expect = map->toWorld(at);
    onDialog<BoatDialog>([](BoatDialog* d) {
      d->findChild<QDoubleSpinBox*>("length")->setValue(12.0);
      d->findChild<QDoubleSpinBox*>("speed")->setValue(0.0);
      d->accept();
    });
    dropIcon(map, w_->commandPanel()->boat_icon, at);
    QTRY_VERIFY_WITH_TIMEOUT((w_->refresh(), w_->snapshot()->boats.size() == 1), 5000);
    const BoatView b = w_->snapshot()->boats[0];
    QVERIFY(b.id.valid());
    QVERIFY2(std::abs(b.state.x_m - expect.x) < 1e-6 && std::abs(b.state.y_m - expect.y) < 1e-6,
             qPrintable(QString("boat at %1, %2; dropped at %3, %4").arg(b.state.x_m).arg(b.state.y_m).arg(expect.x).arg(expect.y)));
    QCOMPARE(b.def.length_m, 12.0);
    // drawn like the in-process boats: the hull's fill under its centre
    const QPoint c = map->toScreen(b.state.x_m, b.state.y_m).toPoint();
    QCOMPARE(map->grab().toImage().pixelColor(c), QColor(250, 140, 30));
    QVERIFY(map->toolTipAt(c).startsWith("boat"));

    // dragged with the mouse: move_boat goes out, the server's world has it where it was dropped
    QCOMPARE(map->boatAt(c), 0);
    QTest::mousePress(map, Qt::LeftButton, Qt::NoModifier, c);
    QTest::mouseMove(map, c + QPoint(30, 10));
    QTest::mouseMove(map, c + QPoint(60, 20));
    QTest::mouseRelease(map, Qt::LeftButton, Qt::NoModifier, c + QPoint(60, 20));
    const double s = map->scale();
    const Vec2 moved{b.state.x_m - 20 / s, b.state.y_m + 60 / s};
    QTRY_VERIFY_WITH_TIMEOUT((w_->refresh(), std::abs(w_->snapshot()->boats.at(0).state.x_m - moved.x) < 1e-6 &&
                                                 std::abs(w_->snapshot()->boats.at(0).state.y_m - moved.y) < 1e-6),
                             5000);
    QCOMPARE(w_->snapshot()->boats.size(), std::size_t{1});

    // the shallow icon: add_shallow, then the served shallow (with its id) is drawn
    const std::size_t shallows = w_->snapshot()->shallows.size();
    const QPoint at2 = at + QPoint(0, 80);
    const Vec2 expect2 = map->toWorld(at2);
    onDialog<ShallowDialog>([](ShallowDialog* d) {
      d->findChild<QDoubleSpinBox*>("depth")->setValue(0.3);
      d->accept();
    });
    dropIcon(map, w_->commandPanel()->shallow_icon, at2);
    QTRY_VERIFY_WITH_TIMEOUT((w_->refresh(), w_->snapshot()->shallows.size() == shallows + 1), 5000);
    const ShallowView sh = w_->snapshot()->shallows.back();
    QVERIFY(sh.id.valid());
    QCOMPARE(sh.def.depth_m, 0.3);
    QVERIFY(std::abs(sh.def.x_m - expect2.x) < 1e-6 && std::abs(sh.def.y_m - expect2.y) < 1e-6);
    QVERIFY(map->toolTipAt(map->toScreen(sh.def.x_m, sh.def.y_m)).startsWith("shallow"));
    // the server reported each edit in its events
    QTRY_VERIFY_WITH_TIMEOUT([&] {
      w_->refresh();
      int edits = 0;
      for (const SimEvent& e : w_->snapshot()->events) edits += e.kind == "world_edit";
      return edits >= 3;  // add_boat, move_boat (one or more), add_shallow
    }(), 5000);
  }

  void theServedRunsFaultsAreListedNotMarked() {
    // a server whose run jams the rudder at 10 deg from t = 1 s to 2 s
    w_.reset();
    server_.reset();
    startServer({"--set", "faults=[{kind: rudder_jammed, t_s: 1, duration_s: 1, angle_deg: 10}]"});
    QVERIFY(server_->ready());
    attach();
    QTRY_COMPARE_WITH_TIMEOUT(state(), QString("connected"), 10000);
    const auto listed = [this](const QString& text) {
      w_->refresh();
      for (int i = 0; i < w_->eventList()->count(); ++i)
        if (w_->eventList()->item(i)->text().contains(text)) return true;
      return false;
    };
    QTRY_VERIFY_WITH_TIMEOUT(listed("fault_start rudder_jammed at 10 deg"), 10000);
    QTRY_VERIFY_WITH_TIMEOUT(listed("fault_end"), 10000);
    // they came with where the vessel was; the map marks contacts only
    const SnapshotPtr s = w_->snapshot();
    const auto it = std::find_if(s->events.begin(), s->events.end(), [](const SimEvent& e) { return e.kind == "fault_start"; });
    QVERIFY(it != s->events.end());
    QVERIFY(std::abs(it->t_s - 1.0) < 1e-9);
    QVERIFY(!isContact(*it));
    QVERIFY(std::hypot(it->x_m, it->y_m) > 0.1);  // the vessel had left the origin
  }

  void theServedMissionIsDrawnAndItsReachedWaypointTurnsGrey() {
    // a server whose vessel runs the reference navigation in-process (an empty mission: it drifts
    // with the 2 kn current until a moveTo comes)
    w_.reset();
    server_.reset();
    startServer({"--nav=internal"});
    QVERIFY(server_->ready());
    attach();
    QTRY_COMPARE_WITH_TIMEOUT(state(), QString("connected"), 10000);
    QTRY_VERIFY_WITH_TIMEOUT(shownT() > 0.2, 10000);
    QVERIFY(w_->source().connection().topics.contains("mission"));
    QVERIFY(w_->snapshot()->waypoints.empty());
    // two moveTos placed with the mouse (ADD_WP, the dialog's defaults): about 80 and 250 px north of the vessel
    MapView* map = w_->mapView();
    map->setFollow(false);
    for (int z = 0; z < 20 && map->scale() < 2.7; ++z) map->setZoomLevel(z);
    w_->commandPanel()->show_track->setChecked(false);  // the track would cross the flags
    QTest::mouseClick(w_->commandPanel()->move_to, Qt::LeftButton);
    QCOMPARE(map->tool(), MapView::Tool::kMoveTo);
    QApplication::processEvents();
    const Sample v0 = w_->snapshot()->vessels.at(0).sample;
    const QPointF vessel_px = map->toScreen(v0.x_m, v0.y_m);
    const QPoint at1 = (vessel_px + QPointF(0, -80)).toPoint(), at2 = (vessel_px + QPointF(0, -250)).toPoint();
    QVERIFY2(at2.y() > 20, qPrintable(QString("map %1 px high").arg(map->height())));
    const Vec2 goal1 = map->toWorld(at1), goal2 = map->toWorld(at2);
    onDialog<MoveToDialog>([](MoveToDialog* d) { d->accept(); });
    QTest::mouseClick(map, Qt::LeftButton, Qt::NoModifier, at1);
    onDialog<MoveToDialog>([](MoveToDialog* d) { d->accept(); });
    QTest::mouseClick(map, Qt::LeftButton, Qt::NoModifier, at2);

    // the server's mission: the first leg running, the second waiting (active comes only from the mission topic)
    QTRY_VERIFY_WITH_TIMEOUT((w_->refresh(), w_->snapshot()->waypoints.size() == 2 && w_->snapshot()->waypoints[0].active),
                             10000);
    std::vector<WaypointView> wps = w_->snapshot()->waypoints;
    QVERIFY(std::abs(wps[0].wp2.x_m - goal1.x) < 0.0051 && std::abs(wps[0].wp2.y_m - goal1.y) < 0.0051);
    QVERIFY(std::abs(wps[1].wp2.x_m - goal2.x) < 0.0051 && std::abs(wps[1].wp2.y_m - goal2.y) < 0.0051);
    QVERIFY(!wps[0].reached && !wps[1].reached && !wps[1].active);
    // both drawn: the flag of a waypoint to go is magenta
    const QColor to_go(200, 30, 160), reached(120, 120, 120);
    const auto flagColour = [&](const WaypointView& w) {
      return map->grab().toImage().pixelColor((map->toScreen(w.wp2.x_m, w.wp2.y_m) + QPointF(4, -14)).toPoint());
    };
    QCOMPARE(flagColour(wps[0]), to_go);
    QCOMPARE(flagColour(wps[1]), to_go);

    // the vessel arrives: the first is reached (listed with the events), the second runs
    QTRY_VERIFY_WITH_TIMEOUT((w_->refresh(), w_->snapshot()->waypoints.size() == 2 && w_->snapshot()->waypoints[0].reached &&
                              w_->snapshot()->waypoints[1].active),
                             30000);
    const auto listed = [this](const QString& text) {
      w_->refresh();
      for (int i = 0; i < w_->eventList()->count(); ++i)
        if (w_->eventList()->item(i)->text().contains(text)) return true;
      return false;
    };
    QTRY_VERIFY_WITH_TIMEOUT(listed("waypoint 1 reached"), 5000);
    // once the vessel has sailed clear of the first flag, it is drawn grey; the second stays magenta
    wps = w_->snapshot()->waypoints;
    const QPointF flag1 = map->toScreen(wps[0].wp2.x_m, wps[0].wp2.y_m) + QPointF(4, -14);
    QTRY_VERIFY_WITH_TIMEOUT((w_->refresh(), [&] {
                               const Sample& v = w_->snapshot()->vessels.at(0).sample;
                               const QPointF d = map->toScreen(v.x_m, v.y_m) - flag1;
                               return std::hypot(d.x(), d.y()) > 40.0;
                             }()),
                             20000);
    QCOMPARE(flagColour(wps[0]), reached);
    QCOMPARE(flagColour(wps[1]), to_go);
  }

  void theScenariosOwnMissionIsDrawnWhenAsvsimNavDrivesTheVessel() {
    // the thesis's virtual configuration: `asvsim serve 4.3 --nav`, the navigation in its own process
    // (asvsim-nav, which reads the scenario's mission from the file and reports it to the server)
    w_.reset();
    server_.reset();
    scenario_ = QString(ASVSIM_SOURCE_DIR) + "/scenarios/validation/4.3-waypoint.yaml";
    startServer({"--nav", "--nav-program", ASVSIM_NAV});
    QVERIFY(server_->ready());
    attach();
    QTRY_COMPARE_WITH_TIMEOUT(state(), QString("connected"), 10000);
    QTRY_VERIFY_WITH_TIMEOUT((w_->refresh(), w_->snapshot()->waypoints.size() == 1 && w_->snapshot()->waypoints[0].active),
                             15000);
    const WaypointView wp = w_->snapshot()->waypoints[0];
    QCOMPARE(wp.wp2.x_m, 271.892);  // 300 m at 25 deg, the scenario's waypoint
    QCOMPARE(wp.wp2.y_m, 126.785);
    QCOMPARE(wp.tolerance_m, 3.0);
    // drawn there: its flag magenta (the vessel is 300 m away)
    MapView* map = w_->mapView();
    map->setFollow(false);
    map->setCentre({wp.wp2.x_m, wp.wp2.y_m});
    QApplication::processEvents();
    const QPoint flag = (map->toScreen(wp.wp2.x_m, wp.wp2.y_m) + QPointF(4, -14)).toPoint();
    QCOMPARE(map->grab().toImage().pixelColor(flag), QColor(200, 30, 160));
    // asvsim-nav drives: the server lists it among its clients (its
    // controller_claimed may come before the window subscribed to events)
    const auto peerListed = [this](const QString& text) {
      for (const QString& p : w_->source().connection().peers)
        if (p.contains(text)) return true;
      return false;
    };
    QTRY_VERIFY_WITH_TIMEOUT(peerListed("asvsim-nav"), 10000);
  }

  void aServerFasterThanRealTimeIsShownAtTheDisplayRate() {
    // --clock fast: thousands of control periods a second; the window subscribes state at 30 Hz of wall time
    w_.reset();
    server_.reset();
    const QString run = startServer({}, {"--clock", "fast", "--duration", "20000"});
    QVERIFY(server_->ready());
    attach();
    QTRY_COMPARE_WITH_TIMEOUT(state(), QString("connected"), 10000);
    QTRY_VERIFY_WITH_TIMEOUT(shownT() > 50.0, 20000);
    const double t0 = shownT();
    QTRY_VERIFY_WITH_TIMEOUT(shownT() > t0 + 50.0, 20000);  // the window follows the served time
    const ConnectionInfo c = w_->source().connection();
    QVERIFY(c.topics.contains("state"));
    QVERIFY(server_->stop());
    QFile f(run + "/summary.json");
    QVERIFY(f.open(QIODevice::ReadOnly));
    const QJsonObject sum = QJsonDocument::fromJson(f.readAll()).object();
    const QJsonObject clients = sum.value("clients").toObject();
    const double periods = sum.value("control_periods").toDouble();
    const double sent = clients.value("states_sent").toDouble();
    // the window is the only state subscriber: it got a small part of the states, the newest each time,
    // and the server counted the ones a newer state replaced
    QVERIFY2(periods > 1000.0 && sent < 0.1 * periods,
             qPrintable(QString("%1 states sent over %2 periods").arg(sent).arg(periods)));
    // (the states before the window subscribed are neither: how many depends on how fast it attached)
    const double replaced = clients.value("rate_limited").toDouble();
    QVERIFY2(replaced > sent && sent + replaced <= periods + 1.0,
             qPrintable(QString("%1 sent, %2 replaced, %3 periods").arg(sent).arg(replaced).arg(periods)));
  }

  void killingTheServerShowsLostThenReconnects() {
    QTRY_VERIFY_WITH_TIMEOUT(shownT() > 0.2, 10000);
    server_->kill();
    QTRY_VERIFY_WITH_TIMEOUT(state().startsWith("lost"), 5000);
    QVERIFY(w_->statusBar()->findChild<QLabel*>("connStatus")->text().contains("lost"));
    // a new server on the same socket: the window attaches again by itself
    startServer();
    QVERIFY(server_->ready());
    QTRY_COMPARE_WITH_TIMEOUT(state(), QString("connected"), 10000);
    QCOMPARE(w_->source().connection().reconnects, 1);
  }
};

QTEST_MAIN(AttachTest)
#include "attach_test.moc"

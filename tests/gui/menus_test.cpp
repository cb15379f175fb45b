// The main window's menu bar, shortcuts, About text and default size, driven
// through the real window on the offscreen platform.
#include <QAction>
#include <QApplication>
#include <QDockWidget>
#include <QMenu>
#include <QMenuBar>
#include <QTest>
#include <QToolBar>

#include "asvsim/scenario/scenario.hpp"
#include "asvsim/version.hpp"
#include "main_window.hpp"
#include "map_view.hpp"

using namespace asvsim;
using namespace asvsim::gui;

namespace {

const char* kScenario = R"(name: menus-test
duration_s: 600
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

QAction* actionOf(QMenu* menu, const QString& name) {
  for (QAction* a : menu->actions())
    if (a->objectName() == name) return a;
  return nullptr;
}

}  // namespace

class MenusTest : public QObject {
  Q_OBJECT

  std::unique_ptr<MainWindow> window() {
    Scenario s = parseScenario(kScenario, "<menus test>");
    auto w = std::make_unique<MainWindow>(s, kScenario, "");
    w->resize(1280, 720);
    w->show();
    QApplication::processEvents();
    w->runFor(0.0);
    return w;
  }

 private slots:
  void theMenuBarHoldsTheToolBarsActionsWithStandardShortcuts() {
    auto w = window();
    auto* file = w->menuBar()->findChild<QMenu*>("fileMenu");
    auto* sim = w->menuBar()->findChild<QMenu*>("simulationMenu");
    auto* view = w->menuBar()->findChild<QMenu*>("viewMenu");
    auto* help = w->menuBar()->findChild<QMenu*>("helpMenu");
    QVERIFY(file && sim && view && help);
    QAction* open = actionOf(file, "openAction");
    QVERIFY(open != nullptr);
    QCOMPARE(open->shortcut(), QKeySequence(QKeySequence::Open));
    QCOMPARE(actionOf(file, "saveAction")->shortcut(), QKeySequence(QKeySequence::Save));
    QCOMPARE(actionOf(file, "quitAction")->shortcut(), QKeySequence(QKeySequence::Quit));
    QCOMPARE(actionOf(sim, "toggleRunAction")->shortcut(), QKeySequence(Qt::Key_Space));
    QCOMPARE(actionOf(sim, "stepAction")->shortcut(), QKeySequence(Qt::Key_Period));
    QCOMPARE(actionOf(help, "docsAction")->shortcut(), QKeySequence(QKeySequence::HelpContents));
    QVERIFY(actionOf(help, "aboutAction") != nullptr);
    // the same objects as the tool bar's: one enable state, one tooltip with the key
    const QToolBar* tb = w->findChild<QToolBar*>("runToolBar");
    QVERIFY(tb->actions().contains(open));
    QVERIFY2(open->toolTip().contains(QKeySequence(QKeySequence::Open).toString(QKeySequence::NativeText)),
             qPrintable(open->toolTip()));
    // every panel can be shown and hidden from View
    for (QDockWidget* d : w->findChildren<QDockWidget*>()) QVERIFY(view->actions().contains(d->toggleViewAction()));
  }

  void spaceStartsAndPausesTheRun() {
    auto w = window();
    QVERIFY(!w->snapshot()->running);
    w->activateWindow();
    QTest::keyClick(w.get(), Qt::Key_Space);
    QTRY_VERIFY_WITH_TIMEOUT((w->refresh(), w->snapshot()->running), 5000);
    QTest::keyClick(w.get(), Qt::Key_Space);
    QTRY_VERIFY_WITH_TIMEOUT((w->refresh(), !w->snapshot()->running), 5000);
  }

  void plusAndMinusZoomTheMap() {
    auto w = window();
    const int z = w->mapView()->zoomLevel();
    QTest::keyClick(w.get(), Qt::Key_Plus);
    QCOMPARE(w->mapView()->zoomLevel(), z + 1);
    QTest::keyClick(w.get(), Qt::Key_Minus);
    QTest::keyClick(w.get(), Qt::Key_Minus);
    QCOMPARE(w->mapView()->zoomLevel(), z - 1);
  }

  void theConnectionPanelIsFoldedAwayInProcess() {
    auto w = window();
    auto* dock = w->findChild<QDockWidget*>("connectionDock");
    QVERIFY(dock != nullptr);
    QVERIFY(!dock->isVisible());
    dock->toggleViewAction()->trigger();  // View > Connection brings it back
    QVERIFY(dock->isVisible());
  }

  void theDefaultSizeFitsTheScreen() {
    QCOMPARE(defaultWindowSize(QSize(2560, 1440)), QSize(1600, 1000));
    QCOMPARE(defaultWindowSize(QSize(1920, 1080)), QSize(1600, 993));
    for (const QSize screen : {QSize(1280, 720), QSize(1024, 600), QSize(1366, 768)}) {
      const QSize s = defaultWindowSize(screen);
      QVERIFY2(s.width() <= screen.width() && s.height() <= screen.height(), qPrintable(QString("%1x%2 on %3x%4")
                                                                                         .arg(s.width()).arg(s.height())
                                                                                         .arg(screen.width()).arg(screen.height())));
      QVERIFY(s.width() >= 800 && s.height() >= 500);
    }
  }

  void aboutNamesTheVersionTheThesisAndTheDataSource() {
    const QString about = aboutText();
    QVERIFY(about.contains(QString::fromLatin1(versionString())));
    QVERIFY(about.contains("A graphical simulator for the dynamics of marine autonomous surface robots"));
    QVERIFY(about.contains("GSHHG"));
    QVERIFY(about.contains("LGPL"));
    QVERIFY(about.contains(QString::fromLatin1(qVersion())));
  }

  void theDocumentationIsFoundFromTheBuildTree() {
    const QString path = documentationPath();
    QVERIFY2(path.endsWith("docs/gui.md"), qPrintable(path));
  }
};

QTEST_MAIN(MenusTest)
#include "menus_test.moc"

// The main window's menu bar (File, Simulation, View, Help), its keyboard
// shortcuts, the About text and the window's default size. The menus hold the
// tool bar's own actions, so a control the source cannot serve is disabled in
// both places at once (MainWindow::applyCapabilities).

#include <QAction>
#include <QApplication>
#include <QDesktopServices>
#include <QDockWidget>
#include <QFileInfo>
#include <QKeySequence>
#include <QMenu>
#include <QMenuBar>
#include <QMessageBox>
#include <QPushButton>
#include <QStatusBar>
#include <QToolBar>
#include <QUrl>
#include <QtGlobal>

#include <stdexcept>
#include <string>

#include "asvsim/version.hpp"
#include "command_panel.hpp"
#include "main_window.hpp"
#include "map_view.hpp"
#include "sim_source.hpp"

namespace asvsim::gui {

QSize defaultWindowSize(const QSize& available) {
  // the preferred size where it fits, else nearly the whole screen (a window
  // manager's frame and a panel take the rest); never below what the docks need
  const QSize preferred(1600, 1000);
  const QSize fit(available.width() * 95 / 100, available.height() * 92 / 100);
  return preferred.boundedTo(fit).expandedTo(QSize(800, 500));
}

QString aboutText() {
  return QString(
             "<p><b>asvsim %1</b>: a simulator for small autonomous surface vehicles.</p>"
             "<p>It re-creates the simulator described in J. van der Wardt, <i>A graphical simulator for the "
             "dynamics of marine autonomous surface robots</i>, University of Pisa, 2010.</p>"
             "<p>Built with Qt %2 (running on Qt %3) by GCC %4.</p>"
             "<p><b>Data.</b> The Livorno coast: GSHHG 2.3.7, P. Wessel and W. H. F. Smith, \"A Global "
             "Self-consistent, Hierarchical, High-resolution Shoreline Database\", J. Geophys. Res. 101(B4), "
             "1996; GNU LGPL v3 or later (data/maps/livorno/README.txt). Not a navigational chart.</p>"
             "<p>The sources of the models and protocols: docs/references.md.</p>")
      .arg(QString::fromLatin1(versionString()), QStringLiteral(QT_VERSION_STR), QString::fromLatin1(qVersion()),
           QStringLiteral(__VERSION__));
}

QString documentationPath() {
  // the source tree's docs (the build's programs run from it), else an installed copy
  for (const QString& cand : {QStringLiteral(ASVSIM_DOCS_DIR "/gui.md"),
                              QApplication::applicationDirPath() + "/../share/doc/asvsim/gui.md"}) {
    if (QFileInfo::exists(cand)) return QFileInfo(cand).absoluteFilePath();
  }
  return {};
}

void MainWindow::toggleRun() {
  if (snap_ && snap_->running) pauseRun();
  else startRun();
}

void MainWindow::buildMenus() {
  QToolBar* tb = findChild<QToolBar*>("runToolBar");
  const auto find = [tb](const char* name) {
    for (QAction* a : tb->actions())
      if (a->objectName() == name) return a;
    throw std::logic_error(std::string("MainWindow::buildMenus: no tool bar action ") + name);
  };
  const auto shortcut = [](QAction* a, const QKeySequence& k, const QString& tip) {
    a->setShortcut(k);
    const QString base = a->toolTip().isEmpty() || a->toolTip() == a->text() ? tip : a->toolTip();
    a->setToolTip(QString("%1 (%2)").arg(base, k.toString(QKeySequence::NativeText)));
  };

  QMenu* file = menuBar()->addMenu("&File");
  file->setObjectName("fileMenu");
  QAction* open = find("openAction");
  shortcut(open, QKeySequence::Open, "Open a scenario file; the run restarts paused at t = 0");
  file->addAction(open);
  QAction* save = find("saveAction");
  save->setShortcut(QKeySequence::Save);
  file->addAction(save);
  QAction* save_original = find("saveOriginalAction");
  save_original->setShortcut(QKeySequence(Qt::CTRL | Qt::SHIFT | Qt::Key_S));
  file->addAction(save_original);
  file->addSeparator();
  QAction* rec = find("recordAction");
  shortcut(rec, QKeySequence(Qt::CTRL | Qt::Key_R), "Record the time series of the run to a CSV file");
  file->addAction(rec);
  file->addSeparator();
  QAction* quit = file->addAction("&Quit");
  quit->setObjectName("quitAction");
  quit->setShortcut(QKeySequence::Quit);
  connect(quit, &QAction::triggered, this, &QWidget::close);

  QMenu* sim = menuBar()->addMenu("&Simulation");
  sim->setObjectName("simulationMenu");
  QAction* toggle = sim->addAction("Start / Pause");
  toggle->setObjectName("toggleRunAction");
  toggle->setShortcut(QKeySequence(Qt::Key_Space));
  toggle->setShortcutContext(Qt::WindowShortcut);
  connect(toggle, &QAction::triggered, this, &MainWindow::toggleRun);
  shortcut(find("startAction"), QKeySequence(Qt::CTRL | Qt::Key_Return), "Run the simulation (Space starts or pauses)");
  shortcut(find("pauseAction"), QKeySequence(Qt::CTRL | Qt::Key_Period), "Pause the simulation (Space starts or pauses)");
  shortcut(find("stepAction"), QKeySequence(Qt::Key_Period), "Advance one control period, then pause");
  shortcut(find("resetAction"), QKeySequence(Qt::CTRL | Qt::SHIFT | Qt::Key_R),
           "Back to t = 0 of the loaded scenario");
  for (const char* n : {"startAction", "pauseAction", "stepAction", "resetAction"}) sim->addAction(find(n));

  QMenu* view = menuBar()->addMenu("&View");
  view->setObjectName("viewMenu");
  QAction* zoom_in = view->addAction("Zoom &in");
  zoom_in->setObjectName("zoomInAction");
  zoom_in->setShortcuts({QKeySequence(Qt::Key_Plus), QKeySequence(Qt::Key_Equal), QKeySequence::ZoomIn});
  connect(zoom_in, &QAction::triggered, this, [this] { map_->setZoomLevel(map_->zoomLevel() + 1); });
  QAction* zoom_out = view->addAction("Zoom &out");
  zoom_out->setObjectName("zoomOutAction");
  zoom_out->setShortcuts({QKeySequence(Qt::Key_Minus), QKeySequence::ZoomOut});
  connect(zoom_out, &QAction::triggered, this, [this] { map_->setZoomLevel(map_->zoomLevel() - 1); });
  QAction* follow = view->addAction("&Follow the vessel");
  follow->setObjectName("followAction");
  follow->setShortcut(QKeySequence(Qt::Key_F));
  connect(follow, &QAction::triggered, this, [this] { panel_->follow->click(); });
  view->addSeparator();
  // the panels: hidden ones (the Connection panel in-process) come back from here
  for (QDockWidget* d : findChildren<QDockWidget*>()) view->addAction(d->toggleViewAction());

  QMenu* help = menuBar()->addMenu("&Help");
  help->setObjectName("helpMenu");
  QAction* docs = help->addAction("&Documentation");
  docs->setObjectName("docsAction");
  docs->setShortcut(QKeySequence::HelpContents);
  connect(docs, &QAction::triggered, this, [this] {
    const QString path = documentationPath();
    if (path.isEmpty() || !QDesktopServices::openUrl(QUrl::fromLocalFile(path)))
      statusBar()->showMessage(path.isEmpty() ? QString("the documentation (docs/gui.md) is not found beside this program")
                                              : "no program opens " + path + " here: read it in a text editor",
                               8000);
  });
  QAction* about = help->addAction("&About asvsim");
  about->setObjectName("aboutAction");
  connect(about, &QAction::triggered, this, [this] { QMessageBox::about(this, "About asvsim", aboutText()); });
}

}  // namespace asvsim::gui

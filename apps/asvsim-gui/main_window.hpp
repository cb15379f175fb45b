#pragma once
/// \file
/// The main window: the map in the middle, the Command panel on the left, the
/// Properties panel and the event list on the right, the laser, wave, sonar
/// and plot views along the bottom, run controls in the tool bar, the
/// connection panel. The snapshots come from a SimSource: in-process (a
/// SimWorker in its own thread) or attached to a running `asvsim serve`
/// (RemoteSource); the window draws the latest one about 30 times a second.

#include <array>
#include <memory>

#include <QMainWindow>

#include "asvsim/scenario/scenario.hpp"
#include "snapshot.hpp"

class QAction;
class QComboBox;
class QSize;
class QString;
class QLabel;
class QListWidget;
class QTimer;

namespace asvsim::gui {

class CommandPanel;
class ConnectionPanel;
class LaserView;
class MapView;
class PlotsView;
class PropertiesPanel;
class SimSource;
class SimWorker;
class SonarView;
class WaveView;

/// The window's size when none is asked for: 1600 x 1000 where the screen's
/// available area holds it, else 95 % x 92 % of that area (at least 800 x 500).
QSize defaultWindowSize(const QSize& available);
/// Help > About: the version, the toolkit, the thesis and the data's attribution (HTML).
QString aboutText();
/// docs/gui.md (the source tree's, else an installed copy); empty when neither exists.
QString documentationPath();

class MainWindow : public QMainWindow {
  Q_OBJECT
 public:
  /// `path` is the scenario file (for saving, relative maps); may be empty.
  /// The simulation in-process.
  MainWindow(Scenario scenario, std::string yaml_text, std::string path, QWidget* parent = nullptr);
  /// The snapshots from `source` (e.g. a RemoteSource); `scenario` gives the panel's initial values.
  MainWindow(Scenario scenario, std::string yaml_text, std::string path, std::unique_ptr<SimSource> source,
             QWidget* parent = nullptr);
  ~MainWindow() override;

  /// The in-process worker (in-process mode only).
  SimWorker& worker();
  SimSource& source() { return *source_; }
  ConnectionPanel* connectionPanel() const { return conn_; }
  MapView* mapView() const { return map_; }
  CommandPanel* commandPanel() const { return panel_; }
  PropertiesPanel* properties() const { return props_; }
  WaveView* waveView() const { return wave_; }
  LaserView* laserView() const { return laser_; }
  SonarView* sonarView() const { return sonar_; }
  QListWidget* eventList() const { return events_; }
  SnapshotPtr snapshot() const { return snap_; }

  /// Pulls the worker's latest snapshot into every view (also run by a 30 Hz timer).
  void refresh();
  /// Loads a scenario file into the worker (paused at t = 0); false and a message on error.
  bool openScenarioFile(const QString& path, QString* error = nullptr);
  /// What a saved scenario starts from.
  enum class SaveStart {
    kPresent,   ///< each vessel's pose and surge speed now (Save…)
    kOriginal,  ///< the loaded file's `initial` (Save with the original start…)
  };
  /// Writes the world as it is now (boats, shallows, current, wind, waves, and
  /// by default the vessels' present state as their start) as a scenario
  /// file; false and a message on error.
  bool saveScenarioFile(const QString& path, QString* error = nullptr, SaveStart start = SaveStart::kPresent);

  // run controls (the worker's slots, queued to its thread)
  void startRun();
  void pauseRun();
  void stepRun();
  void resetRun();
  void setSpeed(double factor);
  /// Runs simulated seconds as fast as possible in the worker, blocking, then refreshes.
  void runFor(double seconds);
  void setRecording(bool on, const QString& csv_path = {});
  /// Space: pauses a running simulation, starts a paused one.
  void toggleRun();

 private:
  void buildUi();
  /// The menu bar over the tool bar's actions, with the shortcuts (main_menus.cpp).
  void buildMenus();
  void connectPanel();
  void initPanelFrom(const Scenario& s);
  void onMoveToPlaced(double x_m, double y_m);
  void onIconDropped(QChar kind, double x_m, double y_m);
  /// "Load imagery…": a file dialog, then MapView::loadImagery; false when cancelled or refused (status bar says why).
  bool chooseImagery();
  void sendWind();
  void sendCurrent();
  void sendWaves();
  void showEvents();
  void applyCapabilities();
  void showConnection();

  Scenario scenario_;
  std::string yaml_text_;
  std::string path_;
  std::unique_ptr<SimSource> source_;
  SnapshotPtr snap_;
  std::size_t events_shown_ = 0;

  MapView* map_ = nullptr;
  CommandPanel* panel_ = nullptr;
  PropertiesPanel* props_ = nullptr;
  LaserView* laser_ = nullptr;
  SonarView* sonar_ = nullptr;
  WaveView* wave_ = nullptr;
  PlotsView* plots_ = nullptr;
  ConnectionPanel* conn_ = nullptr;
  QLabel* conn_status_ = nullptr;
  bool connection_dock_placed_ = false;  ///< the Connection dock's visibility was chosen once, from the source
  std::array<bool, 3> applied_caps_{};  ///< move_to, boats, shallows as last applied
  QListWidget* events_ = nullptr;
  QLabel* status_ = nullptr;
  QComboBox* speed_ = nullptr;
  QAction* record_ = nullptr;
  QTimer* refresh_timer_ = nullptr;
};

}  // namespace asvsim::gui

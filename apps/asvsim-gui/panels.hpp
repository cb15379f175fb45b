#pragma once
/// \file
/// The Properties panel and the bottom views of thesis 3.3.2.2: laser graph,
/// sonar graph, wave side view; plus the time-series plots. Each draws the
/// latest Snapshot and nothing else.

#include <QTableWidget>
#include <QWidget>

#include "snapshot.hpp"

namespace asvsim::gui {

/// Two columns: property (with unit) and value, updated every snapshot.
class PropertiesPanel : public QTableWidget {
  Q_OBJECT
 public:
  explicit PropertiesPanel(QWidget* parent = nullptr);
  void setSnapshot(const SnapshotPtr& s);
  /// The shown value text of a property row by its name ("psi", "u", ...).
  QString valueText(const QString& key) const;
  static const QStringList& keys();
};

/// A bottom view: keeps the latest snapshot and repaints from it.
class SnapshotView : public QWidget {
  Q_OBJECT
 public:
  /// `name`: the object name; `min`: the smallest size it draws in.
  SnapshotView(const char* name, QSize min, QWidget* parent = nullptr);
  void setSnapshot(SnapshotPtr s);

 protected:
  SnapshotPtr snap_;
};

/// The 270 degree laser sector, each beam as long as its range.
class LaserView : public SnapshotView {
  Q_OBJECT
 public:
  explicit LaserView(QWidget* parent = nullptr) : SnapshotView("laserView", {160, 120}, parent) {}
  QSize sizeHint() const override { return {220, 180}; }

 protected:
  void paintEvent(QPaintEvent*) override;
};

/// The sonar sector with the sweep's echoes as they build up ping by ping.
class SonarView : public SnapshotView {
  Q_OBJECT
 public:
  explicit SonarView(QWidget* parent = nullptr) : SnapshotView("sonarView", {160, 120}, parent) {}
  QSize sizeHint() const override { return {220, 180}; }

 protected:
  void paintEvent(QPaintEvent*) override;
};

/// The wave at the vessel seen from the side, along the wave's direction:
/// the moving profile, the vessel riding on it and the laser beam tilting with the slope.
class WaveView : public SnapshotView {
  Q_OBJECT
 public:
  explicit WaveView(QWidget* parent = nullptr) : SnapshotView("waveView", {200, 120}, parent) {}
  /// The wave parameters drawn (and written in the corner).
  WaveState shownWaves() const { return snap_ ? snap_->waves : WaveState{}; }
  QString infoText() const;
  QSize sizeHint() const override { return {300, 180}; }

 protected:
  void paintEvent(QPaintEvent*) override;
};

/// Speed, heading/course, rpm and rudder over the last two minutes.
class PlotsView : public SnapshotView {
  Q_OBJECT
 public:
  explicit PlotsView(QWidget* parent = nullptr) : SnapshotView("plotsView", {240, 160}, parent) {}
  QSize sizeHint() const override { return {320, 180}; }
  double windowSeconds() const { return 120.0; }

 protected:
  void paintEvent(QPaintEvent*) override;
};

}  // namespace asvsim::gui

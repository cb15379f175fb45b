#pragma once
/// \file
/// The Command panel (thesis 3.3.2.2, figure 3.8): show/hide checkboxes, the
/// manual wind, current and wave frames, zoom buttons, the moveTo mode with
/// its two pairs of radio buttons, follow/hand buttons, the map style
/// buttons and the boat and shallow icons to drag onto the map.

#include <QLabel>
#include <QWidget>

#include "asvsim/navigation/mission.hpp"

class QCheckBox;
class QDoubleSpinBox;
class QPushButton;
class QRadioButton;
class QMimeData;

namespace asvsim::gui {

/// An icon that starts a real QDrag carrying kIconMime with its kind ("B" or "S").
class DragIcon : public QLabel {
  Q_OBJECT
 public:
  DragIcon(QChar kind, QWidget* parent = nullptr);
  QChar kind() const { return kind_; }
  /// The drag's data (used by the drag and by tests that replay the drop).
  QMimeData* makeMimeData() const;

 protected:
  void mousePressEvent(QMouseEvent* e) override;
  void mouseMoveEvent(QMouseEvent* e) override;

 private:
  QChar kind_;
  QPoint press_;
  bool pressed_ = false;
};

class CommandPanel : public QWidget {
  Q_OBJECT
 public:
  explicit CommandPanel(QWidget* parent = nullptr);

  MoveToMode moveToMode() const;
  MoveToFlag moveToFlag() const;

  QCheckBox *show_currents, *show_winds, *show_grid, *show_track, *show_laser, *show_sonar;
  QCheckBox *wind_manual, *current_manual, *waves_manual;
  QDoubleSpinBox *wind_speed_kn, *wind_from_deg, *current_speed_kn, *current_toward_deg;
  QDoubleSpinBox *wave_amplitude_m, *wave_period_s, *wave_length_m, *wave_toward_deg;
  QPushButton *zoom_in, *zoom_out, *move_to, *follow, *hand, *chart, *imagery, *load_imagery;
  QRadioButton *waypoint_mode, *line_mode, *add_wp, *new_wp;
  DragIcon *boat_icon, *shallow_icon;

 signals:
  void windChanged();     ///< the manual wind frame changed (checkbox or values)
  void currentChanged();
  void wavesChanged();

 private:
  void updateEnabled();
};

}  // namespace asvsim::gui

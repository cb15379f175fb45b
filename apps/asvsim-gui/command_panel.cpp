#include "command_panel.hpp"

#include <QApplication>
#include <QButtonGroup>
#include <QCheckBox>
#include <QDoubleSpinBox>
#include <QDrag>
#include <QGridLayout>
#include <QHBoxLayout>
#include <QGroupBox>
#include <QMimeData>
#include <QMouseEvent>
#include <QPainter>
#include <QPushButton>
#include <QRadioButton>
#include <QVBoxLayout>

#include <utility>
#include <vector>

#include "map_view.hpp"

namespace asvsim::gui {
namespace {

QPixmap iconPixmap(QChar kind) {
  QPixmap pm(44, 32);
  pm.fill(Qt::transparent);
  QPainter p(&pm);
  p.setRenderHint(QPainter::Antialiasing);
  if (kind == 'B') {
    QPolygonF hull;
    hull << QPointF(42, 16) << QPointF(30, 6) << QPointF(8, 6) << QPointF(2, 9) << QPointF(2, 23) << QPointF(8, 26)
         << QPointF(30, 26);
    p.setPen(QPen(QColor(60, 60, 60), 1.5));
    p.setBrush(QColor(250, 140, 30));
    p.drawPolygon(hull);
  } else {
    p.setPen(QPen(QColor(160, 110, 40), 1.5, Qt::DashLine));
    p.setBrush(QColor(230, 190, 120));
    p.drawEllipse(QRectF(2, 6, 40, 20));
  }
  return pm;
}

QDoubleSpinBox* spin(QWidget* parent, const char* name, double lo, double hi, double value, int dec, const QString& suffix) {
  auto* s = new QDoubleSpinBox(parent);
  s->setObjectName(name);
  s->setRange(lo, hi);
  s->setDecimals(dec);
  s->setValue(value);
  s->setSuffix(suffix);
  s->setKeyboardTracking(false);
  return s;
}

/// A spin box's range, value, decimals and unit.
struct SpinSpec {
  const char* name;
  double lo, hi, value;
  int decimals;
  const char* suffix;
};

/// Widgets two a row from `first_row` on.
void inTwoColumns(QGridLayout* g, int first_row, const std::vector<QWidget*>& widgets) {
  for (std::size_t i = 0; i < widgets.size(); ++i)
    g->addWidget(widgets[i], first_row + static_cast<int>(i / 2), static_cast<int>(i % 2));
}

QCheckBox* check(QWidget* parent, const char* name, const QString& text, bool on) {
  auto* c = new QCheckBox(text, parent);
  c->setObjectName(name);
  c->setChecked(on);
  return c;
}

QPushButton* button(QWidget* parent, const char* name, const QString& text, bool checkable = false) {
  auto* b = new QPushButton(text, parent);
  b->setObjectName(name);
  b->setCheckable(checkable);
  return b;
}

}  // namespace

DragIcon::DragIcon(QChar kind, QWidget* parent) : QLabel(parent), kind_(kind) {
  setObjectName(kind == 'B' ? "boatIcon" : "shallowIcon");
  setPixmap(iconPixmap(kind));
  setToolTip(kind == 'B' ? "drag onto the map to add a boat" : "drag onto the map to add a shallow");
  setCursor(Qt::OpenHandCursor);
}

QMimeData* DragIcon::makeMimeData() const {
  auto* m = new QMimeData;
  m->setData(kIconMime, QByteArray(1, static_cast<char>(kind_.toLatin1())));
  m->setText(QString(kind_));
  return m;
}

void DragIcon::mousePressEvent(QMouseEvent* e) {
  if (e->button() == Qt::LeftButton) {
    pressed_ = true;
    press_ = e->position().toPoint();
  }
}

void DragIcon::mouseMoveEvent(QMouseEvent* e) {
  if (!pressed_ || (e->position().toPoint() - press_).manhattanLength() < QApplication::startDragDistance()) return;
  pressed_ = false;
  auto* drag = new QDrag(this);
  drag->setMimeData(makeMimeData());
  drag->setPixmap(pixmap());
  drag->setHotSpot(QPoint(pixmap().width() / 2, pixmap().height() / 2));
  drag->exec(Qt::CopyAction);
}

CommandPanel::CommandPanel(QWidget* parent) : QWidget(parent) {
  setObjectName("commandPanel");
  // two columns, as the thesis's panel had its wave frame on the right side
  auto* cols = new QHBoxLayout(this);
  cols->setContentsMargins(2, 2, 2, 2);
  auto* top = new QVBoxLayout;
  auto* right = new QVBoxLayout;
  cols->addLayout(top);
  cols->addLayout(right);

  auto* show = new QGroupBox("Show", this);
  auto* sg = new QGridLayout(show);
  show_currents = check(show, "showCurrents", "currents", true);
  show_winds = check(show, "showWinds", "winds", true);
  show_grid = check(show, "showGrid", "grid", true);
  show_track = check(show, "showTrack", "track", true);
  show_laser = check(show, "showLaser", "laser", true);
  show_sonar = check(show, "showSonar", "sonar", true);
  inTwoColumns(sg, 0, {show_currents, show_winds, show_grid, show_track, show_laser, show_sonar});
  top->addWidget(show);

  // the thesis's manual frames: a "manual" checkbox above the values, two a row
  const auto manualFrame = [&](const char* title, const char* name, QCheckBox*& manual,
                               std::initializer_list<std::pair<QDoubleSpinBox**, SpinSpec>> values) {
    auto* box = new QGroupBox(title, this);
    auto* g = new QGridLayout(box);
    manual = check(box, name, "manual", false);
    g->addWidget(manual, 0, 0, 1, 2);
    std::vector<QWidget*> spins;
    for (const auto& [field, sp] : values) spins.push_back(*field = spin(box, sp.name, sp.lo, sp.hi, sp.value, sp.decimals, sp.suffix));
    inTwoColumns(g, 1, spins);
    top->addWidget(box);
  };
  manualFrame("Wind", "windManual", wind_manual,
              {{&wind_speed_kn, {"windSpeed", 0, 30, 10, 1, " kn"}}, {&wind_from_deg, {"windFrom", 0, 359.9, 270, 0, " ° from"}}});
  manualFrame("Current", "currentManual", current_manual,
              {{&current_speed_kn, {"currentSpeed", 0, 4, 0.5, 2, " kn"}},
               {&current_toward_deg, {"currentToward", 0, 359.9, 90, 0, " ° toward"}}});
  manualFrame("Waves", "wavesManual", waves_manual,
              {{&wave_amplitude_m, {"waveAmplitude", 0, 20, 0.3, 2, " m"}},
               {&wave_period_s, {"wavePeriod", 0.1, 60, 4, 1, " s"}},
               {&wave_length_m, {"waveLength", 0.1, 5000, 25, 1, " m"}},
               {&wave_toward_deg, {"waveToward", 0, 359.9, 90, 0, " ° toward"}}});
  top->addStretch(1);

  auto* view = new QGroupBox("View", this);
  auto* view_g = new QGridLayout(view);
  zoom_in = button(view, "zoomIn", "Zoom +");
  zoom_out = button(view, "zoomOut", "Zoom −");
  follow = button(view, "follow", "Centre on vessel", true);
  hand = button(view, "hand", "Hand", true);
  follow->setChecked(true);
  chart = button(view, "chart", "Chart", true);
  imagery = button(view, "imagery", "Imagery", true);
  chart->setChecked(true);
  load_imagery = button(view, "loadImagery", "Load imagery…");
  auto* view_group = new QButtonGroup(this);
  view_group->addButton(follow);
  view_group->addButton(hand);
  auto* style_group = new QButtonGroup(this);
  style_group->addButton(chart);
  style_group->addButton(imagery);
  inTwoColumns(view_g, 0, {zoom_in, zoom_out, follow, hand, chart, imagery});
  view_g->addWidget(load_imagery, 3, 0, 1, 2);
  right->addWidget(view);

  auto* mv = new QGroupBox("moveTo", this);
  auto* mg = new QGridLayout(mv);
  move_to = button(mv, "moveTo", "Place moveTo on the map", true);
  waypoint_mode = new QRadioButton("waypoint", mv);
  waypoint_mode->setObjectName("waypointMode");
  line_mode = new QRadioButton("follow line", mv);
  line_mode->setObjectName("lineMode");
  add_wp = new QRadioButton("ADD_WP", mv);
  add_wp->setObjectName("addWp");
  new_wp = new QRadioButton("NEW_WP", mv);
  new_wp->setObjectName("newWp");
  auto* g1 = new QButtonGroup(this);
  g1->addButton(waypoint_mode);
  g1->addButton(line_mode);
  auto* g2 = new QButtonGroup(this);
  g2->addButton(add_wp);
  g2->addButton(new_wp);
  waypoint_mode->setChecked(true);
  add_wp->setChecked(true);
  mg->addWidget(move_to, 0, 0, 1, 2);
  inTwoColumns(mg, 1, {waypoint_mode, line_mode, add_wp, new_wp});
  right->addWidget(mv);

  auto* icons = new QGroupBox("Drag onto the map", this);
  auto* ig = new QGridLayout(icons);
  shallow_icon = new DragIcon('S', icons);
  boat_icon = new DragIcon('B', icons);
  ig->addWidget(shallow_icon, 0, 0);
  ig->addWidget(new QLabel("shallow", icons), 1, 0);
  ig->addWidget(boat_icon, 0, 1);
  ig->addWidget(new QLabel("boat", icons), 1, 1);
  right->addWidget(icons);
  right->addStretch(1);

  connect(wind_manual, &QCheckBox::toggled, this, [this] { updateEnabled(); emit windChanged(); });
  connect(current_manual, &QCheckBox::toggled, this, [this] { updateEnabled(); emit currentChanged(); });
  connect(waves_manual, &QCheckBox::toggled, this, [this] { updateEnabled(); emit wavesChanged(); });
  for (QDoubleSpinBox* s : {wind_speed_kn, wind_from_deg})
    connect(s, &QDoubleSpinBox::valueChanged, this, [this] { if (wind_manual->isChecked()) emit windChanged(); });
  for (QDoubleSpinBox* s : {current_speed_kn, current_toward_deg})
    connect(s, &QDoubleSpinBox::valueChanged, this, [this] { if (current_manual->isChecked()) emit currentChanged(); });
  for (QDoubleSpinBox* s : {wave_amplitude_m, wave_period_s, wave_length_m, wave_toward_deg})
    connect(s, &QDoubleSpinBox::valueChanged, this, [this] { if (waves_manual->isChecked()) emit wavesChanged(); });
  connect(move_to, &QPushButton::toggled, this, [this] { updateEnabled(); });
  updateEnabled();
}

void CommandPanel::updateEnabled() {
  wind_speed_kn->setEnabled(wind_manual->isChecked());
  wind_from_deg->setEnabled(wind_manual->isChecked());
  current_speed_kn->setEnabled(current_manual->isChecked());
  current_toward_deg->setEnabled(current_manual->isChecked());
  for (QDoubleSpinBox* s : {wave_amplitude_m, wave_period_s, wave_length_m, wave_toward_deg}) s->setEnabled(waves_manual->isChecked());
  // the radio buttons are active in moveTo mode (seed)
  for (QRadioButton* r : {waypoint_mode, line_mode, add_wp, new_wp}) r->setEnabled(move_to->isChecked());
}

MoveToMode CommandPanel::moveToMode() const { return line_mode->isChecked() ? MoveToMode::kFollowLine : MoveToMode::kWaypoint; }
MoveToFlag CommandPanel::moveToFlag() const { return new_wp->isChecked() ? MoveToFlag::kNewWp : MoveToFlag::kAddWp; }

}  // namespace asvsim::gui

#include "panels.hpp"

#include <algorithm>
#include <cmath>
#include <string_view>

#include <QHeaderView>
#include <QPainter>
#include <QPainterPath>

#include "asvsim/core/units.hpp"
#include "asvsim/sim/sample.hpp"

namespace asvsim::gui {
namespace {

// the thesis's Properties panel: which sample fields, in its order, with how
// many decimals; label and value come from the sample table (kSampleFields)
struct Row {
  const char* key;
  const char* field;  ///< a kSampleFields name; nullptr: the two rows of the run (live, t)
  int decimals;
  const char* label;  ///< the run's rows only
};
const Row kRows[] = {
    {"x", "x_m", 2, nullptr},          {"y", "y_m", 2, nullptr},          {"psi", "heading_deg", 1, nullptr},
    {"u", "u_mps", 3, nullptr},        {"nL", "nl_rpm", 0, nullptr},      {"nR", "nr_rpm", 0, nullptr},
    {"r", "r_dps", 2, nullptr},        {"rdot", "rdot_dps2", 2, nullptr}, {"rudder", "rudder_deg", 1, nullptr},
    {"uflow", "uflow_mps", 3, nullptr}, {"lat", "lat_deg", 6, nullptr},   {"lon", "lon_deg", 6, nullptr},
    {"pitch", "pitch_deg", 2, nullptr}, {"roll", "roll_deg", 2, nullptr}, {"course", "course_deg", 1, nullptr},
    {"sog", "sog_mps", 3, nullptr},    {"live", nullptr, 0, "live"},      {"t", nullptr, 2, "t [s]"},
};

const SampleField* fieldOf(const Row& r) { return r.field ? findSampleField(r.field) : nullptr; }

QString num(double v, int d) { return QString::number(v, 'f', d); }

void drawNoData(QPainter& p, const QRect& r, const QString& what) {
  p.setPen(QColor(180, 180, 180));
  p.drawText(r, Qt::AlignCenter, what);
}

}  // namespace

PropertiesPanel::PropertiesPanel(QWidget* parent) : QTableWidget(static_cast<int>(std::size(kRows)), 2, parent) {
  setObjectName("propertiesPanel");
  setHorizontalHeaderLabels({"property", "value"});
  verticalHeader()->setVisible(false);
  horizontalHeader()->setStretchLastSection(true);
  setEditTriggers(QAbstractItemView::NoEditTriggers);
  for (int i = 0; i < rowCount(); ++i) {
    const SampleField* f = fieldOf(kRows[i]);
    setItem(i, 0, new QTableWidgetItem(QString::fromUtf8(f ? f->label : kRows[i].label)));
    auto* v = new QTableWidgetItem("–");
    v->setTextAlignment(Qt::AlignRight | Qt::AlignVCenter);
    setItem(i, 1, v);
  }
  resizeColumnToContents(0);
  verticalHeader()->setDefaultSectionSize(fontMetrics().height() + 4);
}

const QStringList& PropertiesPanel::keys() {
  static const QStringList k = [] {
    QStringList l;
    for (const Row& r : kRows) l << r.key;
    return l;
  }();
  return k;
}

QString PropertiesPanel::valueText(const QString& key) const {
  const int i = static_cast<int>(keys().indexOf(key));
  return i < 0 ? QString() : item(i, 1)->text();
}

void PropertiesPanel::setSnapshot(const SnapshotPtr& s) {
  if (!s || s->vessels.empty()) return;
  const Sample& v = s->vessels[0].sample;
  for (int i = 0; i < rowCount(); ++i) {
    const Row& r = kRows[i];
    const SampleField* f = fieldOf(r);
    QString text;
    if (f) text = num(v.*f->value, r.decimals);
    else if (std::string_view(r.key) == "live") text = s->running ? QString("running") : QString("paused");
    else text = num(s->t_s, r.decimals);
    item(i, 1)->setText(text);
  }
}

// ---------------------------------------------------------------------------

SnapshotView::SnapshotView(const char* name, QSize min, QWidget* parent) : QWidget(parent) {
  setObjectName(name);
  setMinimumSize(min);
}
void SnapshotView::setSnapshot(SnapshotPtr s) {
  snap_ = std::move(s);
  update();
}

void LaserView::paintEvent(QPaintEvent*) {
  QPainter p(this);
  p.fillRect(rect(), QColor(20, 20, 30));
  p.setPen(Qt::white);
  p.drawText(QPointF(6, 14), "Laser");
  if (!snap_ || !snap_->laser || snap_->laser_scan.ranges_mm.empty()) {
    drawNoData(p, rect(), snap_ && snap_->laser ? "waiting for a scan" : "no laser fitted");
    return;
  }
  p.setRenderHint(QPainter::Antialiasing);
  const LaserParams& lp = *snap_->laser;
  const QPointF o(0.5 * width(), 0.55 * height());
  const double R = 0.42 * std::min(double(width()), height() * 1.3);
  // the sector's outline at the maximum range
  p.setPen(QPen(QColor(80, 80, 110), 1));
  const double start = 90.0 - radToDeg(0.5 * lp.fov_rad);  // Qt: counter-clockwise from 3 o'clock
  p.drawPie(QRectF(o.x() - R, o.y() - R, 2 * R, 2 * R), int(start * 16), int(radToDeg(lp.fov_rad) * 16));
  const auto& ranges = snap_->laser_scan.ranges_mm;
  const int n = static_cast<int>(ranges.size());
  for (int i = 0; i < n; ++i) {
    const double a = laserBeamAngle(lp, i);  // counter-clockwise from ahead; ahead is up
    const double r = std::min(1.0, ranges[static_cast<std::size_t>(i)] * 1e-3 / lp.max_range_m) * R;
    const LaserHit h = snap_->laser_scan.hits.empty() ? LaserHit::kNone : snap_->laser_scan.hits[static_cast<std::size_t>(i)];
    QColor c = h == LaserHit::kCoast ? QColor(240, 200, 60) : h == LaserHit::kBoat ? QColor(255, 90, 60)
               : h == LaserHit::kSea ? QColor(80, 160, 255) : QColor(90, 200, 90, 120);
    p.setPen(QPen(c, 1));
    p.drawLine(o, o + QPointF(-std::sin(a), -std::cos(a)) * r);
  }
  p.setPen(Qt::white);
  p.drawText(QPointF(6, height() - 6), QString("%1 beams, %2 m  ahead ↑").arg(n).arg(lp.max_range_m, 0, 'f', 0));
}

// ---------------------------------------------------------------------------


void SonarView::paintEvent(QPaintEvent*) {
  QPainter p(this);
  p.fillRect(rect(), QColor(0, 30, 20));
  p.setPen(Qt::white);
  p.drawText(QPointF(6, 14), "Sonar");
  if (!snap_ || !snap_->sonar) {
    drawNoData(p, rect(), "no sonar fitted");
    return;
  }
  p.setRenderHint(QPainter::Antialiasing);
  const SonarParams& sp = *snap_->sonar;
  const QPointF o(0.5 * width(), 0.85 * height());
  const double R = 0.75 * std::min(0.5 * width() / std::max(0.5, std::sin(std::min(0.5 * sp.sector_rad, kPi / 2))), 0.95 * height());
  p.setPen(QPen(QColor(0, 140, 90), 1));
  p.setBrush(QColor(0, 70, 45));
  const double start = 90.0 + radToDeg(0.5 * sp.sector_rad);
  p.drawPie(QRectF(o.x() - R, o.y() - R, 2 * R, 2 * R), int(start * 16), int(-radToDeg(sp.sector_rad) * 16));
  // echoes: each cell of the matrix at its bearing and range
  const auto& m = snap_->sonar_matrix;
  if (m.size() == static_cast<std::size_t>(sp.scanlines * sp.bins)) {
    const double dth = sp.sector_rad / std::max(1, sp.scanlines - 1);
    for (int i = 0; i < sp.scanlines; ++i) {
      const double b = sonarLineBearing(sp, i);
      for (int j = 0; j < sp.bins; ++j) {
        if (m[static_cast<std::size_t>(i * sp.bins + j)] == 0) continue;
        const double r0 = double(j) / sp.bins * R, r1 = double(j + 1) / sp.bins * R;
        QPolygonF cell;
        for (const auto& [r, t] : {std::pair{r0, b - 0.5 * dth}, {r1, b - 0.5 * dth}, {r1, b + 0.5 * dth}, {r0, b + 0.5 * dth}})
          cell << o + QPointF(std::sin(t), -std::cos(t)) * r;
        p.setPen(Qt::NoPen);
        p.setBrush(QColor(255, 220, 40));
        p.drawPolygon(cell);
      }
    }
  }
  if (snap_->sonar_line >= 0) {
    const double b = sonarLineBearing(sp, snap_->sonar_line);
    p.setPen(QPen(QColor(120, 255, 160), 2));
    p.drawLine(o, o + QPointF(std::sin(b), -std::cos(b)) * R);
  }
  p.setPen(Qt::white);
  p.drawText(QPointF(6, height() - 6), QString("range %1 m, line %2").arg(snap_->sonar_range_m, 0, 'f', 0).arg(snap_->sonar_line));
}

// ---------------------------------------------------------------------------


QString WaveView::infoText() const {
  if (!snap_) return {};
  const WaveState& w = snap_->waves;
  if (w.period_s <= 0.0) return "no waves";
  return QString("A %1 m  T %2 s  λ %3 m  toward %4°")
      .arg(w.amplitude_m, 0, 'f', 3)
      .arg(w.period_s, 0, 'f', 2)
      .arg(w.length_m, 0, 'f', 1)
      .arg(wrap360(radToDeg(w.toward_rad)), 0, 'f', 0);
}

void WaveView::paintEvent(QPaintEvent*) {
  QPainter p(this);
  p.fillRect(rect(), QColor(235, 244, 252));
  p.setPen(Qt::black);
  p.drawText(QPointF(6, 14), "Wave (side view along its direction)");
  if (!snap_ || snap_->vessels.empty()) return;
  p.setRenderHint(QPainter::Antialiasing);
  const WaveState& w = snap_->waves;
  const Sample& v = snap_->vessels[0].sample;
  const double mid_y = 0.6 * height();
  const bool waves = w.period_s > 0.0 && w.length_m > 0.0;
  // horizontal: two wave lengths (at least 20 m) centred on the vessel
  const double span_m = waves ? std::max(20.0, 2.0 * w.length_m) : 20.0;
  const double px_per_m = width() / span_m;
  // vertical: the amplitude fills a third of the height (at least 1 m full scale)
  // (exaggerated at most 4 times, so the slopes drawn stay readable)
  const double vscale = std::min(0.3 * height() / std::max(0.05, w.amplitude_m), 4.0 * px_per_m);
  const double dx = std::cos(w.toward_rad), dy = std::sin(w.toward_rad);
  const auto eta = [&](double s) { return waves ? waveElevation(w, v.x_m + s * dx, v.y_m + s * dy) : 0.0; };
  const auto pt = [&](double s, double z) { return QPointF(0.5 * width() + s * px_per_m, mid_y - z * vscale); };
  // the profile as Bezier pieces (the thesis's cubicTo)
  QPainterPath path;
  const int n = 48;
  const double ds = span_m / n;
  path.moveTo(pt(-0.5 * span_m, eta(-0.5 * span_m)));
  for (int i = 0; i < n; ++i) {
    const double s0 = -0.5 * span_m + i * ds, s1 = s0 + ds;
    const double z0 = eta(s0), z1 = eta(s1);
    const double d0 = (eta(s0 + 1e-3) - eta(s0 - 1e-3)) / 2e-3, d1 = (eta(s1 + 1e-3) - eta(s1 - 1e-3)) / 2e-3;
    path.cubicTo(pt(s0 + ds / 3, z0 + d0 * ds / 3), pt(s1 - ds / 3, z1 - d1 * ds / 3), pt(s1, z1));
  }
  QPainterPath water = path;
  water.lineTo(width(), height());
  water.lineTo(0, height());
  water.closeSubpath();
  p.fillPath(water, QColor(70, 140, 210));
  p.setPen(QPen(QColor(20, 70, 140), 2));
  p.drawPath(path);
  // the vessel on the wave, tilted by the slope; the laser beam along its deck (the thesis's red line)
  const double z0 = eta(0.0);
  const double slope = (eta(0.05) - eta(-0.05)) / 0.1;
  const double ang = std::atan(slope * vscale / px_per_m);  // on screen
  const QPointF c = pt(0.0, z0);
  p.save();
  p.translate(c);
  p.rotate(-radToDeg(ang));
  const double L = std::max(20.0, snap_->vessels[0].length_m * px_per_m);
  p.setPen(QPen(Qt::black, 1));
  p.setBrush(QColor(30, 60, 200));
  p.drawRect(QRectF(-0.5 * L, -6, L, 8));
  const double mast = 14.0;  // the laser on its mast (not to scale)
  p.drawLine(QPointF(0, -6), QPointF(0, -6 - mast));
  p.setPen(QPen(Qt::red, 1.5));
  p.drawLine(QPointF(0, -6 - mast), QPointF(0.3 * width(), -6 - mast));
  p.restore();
  p.setPen(Qt::black);
  p.drawText(QPointF(6, height() - 6), infoText() + QString("  pitch %1°  roll %2°").arg(v.pitch_deg, 0, 'f', 1).arg(v.roll_deg, 0, 'f', 1));
}

// ---------------------------------------------------------------------------


void PlotsView::paintEvent(QPaintEvent*) {
  QPainter p(this);
  p.fillRect(rect(), Qt::white);
  if (!snap_) return;
  const auto& h = snap_->history;
  const double t1 = std::max(snap_->t_s, windowSeconds()), t0 = t1 - windowSeconds();
  struct Series {
    double HistoryPoint::*field;
    QColor colour;
  };
  struct Plot {
    QString title;
    std::vector<Series> series;
    double lo, hi;
    bool fixed;
  };
  const Plot plots[] = {
      {"speed [m/s]: SOG, u", {{&HistoryPoint::sog_mps, Qt::blue}, {&HistoryPoint::u_mps, QColor(0, 150, 0)}}, 0, 1, false},
      {"heading, course [°]", {{&HistoryPoint::heading_deg, Qt::blue}, {&HistoryPoint::course_deg, QColor(200, 0, 0)}}, 0, 360, true},
      {"rpm: nL, nR", {{&HistoryPoint::nl_rpm, Qt::blue}, {&HistoryPoint::nr_rpm, QColor(200, 0, 0)}}, 0, 1, false},
      {"rudder [°]", {{&HistoryPoint::rudder_deg, Qt::blue}}, -1, 1, false},
  };
  const int n = 4;
  const double ph = double(height()) / n;
  QFont f = p.font();
  f.setPointSizeF(7.0);
  p.setFont(f);
  for (int k = 0; k < n; ++k) {
    const Plot& pl = plots[k];
    const QRectF r(34, k * ph + 12, width() - 40, ph - 16);
    double lo = pl.lo, hi = pl.hi;
    if (!pl.fixed) {
      for (const HistoryPoint& q : h) {
        if (q.t_s < t0) continue;
        for (const Series& s : pl.series) {
          lo = std::min(lo, q.*(s.field));
          hi = std::max(hi, q.*(s.field));
        }
      }
      const double pad = 0.05 * (hi - lo);
      lo -= pad;
      hi += pad;
    }
    p.setPen(QColor(200, 200, 200));
    p.drawRect(r);
    p.setPen(Qt::black);
    p.drawText(QPointF(r.left() + 2, r.top() - 2), pl.title);
    const auto label = [](double v) { return QString::number(v, 'f', std::abs(v) >= 10 ? 0 : 1); };
    p.drawText(QRectF(0, r.top() - 6, 32, 12), Qt::AlignRight, label(hi));
    p.drawText(QRectF(0, r.bottom() - 6, 32, 12), Qt::AlignRight, label(lo));
    for (const Series& s : pl.series) {
      QPolygonF poly;
      for (const HistoryPoint& q : h) {
        if (q.t_s < t0) continue;
        poly << QPointF(r.left() + (q.t_s - t0) / (t1 - t0) * r.width(), r.bottom() - (q.*(s.field) - lo) / (hi - lo) * r.height());
      }
      p.setPen(QPen(s.colour, 1.2));
      p.drawPolyline(poly);
    }
  }
}

}  // namespace asvsim::gui

// The one snapshot builder both sources use (snapshot_builder.hpp): tracks,
// vessel 0's history, the event list and the waypoint events, with the
// limits named there; and the attached source's boats and fields drawn from
// the same helpers as the in-process ones.
#include <cmath>

#include <QTest>

#include "asvsim/core/units.hpp"
#include "snapshot_builder.hpp"

using namespace asvsim;
using namespace asvsim::gui;

namespace {

SimEvent eventAt(double t_s, const char* kind) {
  SimEvent e;
  e.t_s = t_s;
  e.kind = kind;
  return e;
}

}  // namespace

class SnapshotBuilderTest : public QObject {
  Q_OBJECT

 private slots:
  void vesselsCarryTheirNameHullSampleAndTrack() {
    SnapshotBuilder b;
    b.setVessel(0, "asv", 2.5, 1.2);
    b.setVesselName(2, "third");  // vessels up to 2 appear
    Sample s;
    s.x_m = 3.0;
    b.setSample(0, s);
    b.addPosition(0, 0.0, 0.0);
    b.addPosition(0, 0.4, 0.0);  // closer than kTrackSpacingM: no point
    b.addPosition(0, 0.6, 0.0);
    b.addPosition(0, 0.6, kTrackSpacingM + 0.01);
    const SnapshotPtr snap = b.build(Snapshot());
    QCOMPARE(snap->vessels.size(), std::size_t{3});
    QCOMPARE(snap->vessels[0].name, std::string("asv"));
    QCOMPARE(snap->vessels[0].length_m, 2.5);
    QCOMPARE(snap->vessels[0].beam_m, 1.2);
    QCOMPARE(snap->vessels[0].sample.x_m, 3.0);
    QCOMPARE(snap->vessels[0].track.size(), std::size_t{3});
    QCOMPARE(snap->vessels[2].name, std::string("third"));
    QVERIFY(snap->vessels[1].track.empty());
  }

  void theHistoryTakesAPointEveryPeriodAndKeepsTheNewest() {
    SnapshotBuilder b;
    b.setVessel(0, "asv", 2.0, 1.0);
    Sample s;
    int taken = 0;
    for (int i = 0; i < 40; ++i) {  // 2 s at 0.05 s
      s.t_s = 0.05 * i;
      if (b.historyDue(s.t_s)) ++taken;
      b.addHistory(s);
    }
    QCOMPARE(taken, static_cast<int>(std::ceil(2.0 / kHistoryPeriodS)));
    QCOMPARE(b.build(Snapshot())->history.size(), static_cast<std::size_t>(taken));
    // past kHistoryKept the oldest half goes; a snapshot shows kHistoryShown, the newest
    for (std::size_t i = 0; i < kHistoryKept + 10; ++i) {
      s.t_s = 10.0 + kHistoryPeriodS * static_cast<double>(i);
      b.addHistory(s);
    }
    const SnapshotPtr snap = b.build(Snapshot());
    QCOMPARE(snap->history.size(), kHistoryShown);
    QCOMPARE(snap->history.back().t_s, s.t_s);
    b.clearTracks();
    QVERIFY(b.build(Snapshot())->history.empty());
  }

  void eventsStayInTimeOrderAndTheNewestAreShown() {
    SnapshotBuilder b;
    b.addEvent(eventAt(2.0, "collision"));
    b.addEvent(eventAt(1.0, "grounding"));
    b.addEvent(eventAt(2.0, "fault_start"));  // same time: after the one already there
    SnapshotPtr snap = b.build(Snapshot());
    QCOMPARE(snap->events.size(), std::size_t{3});
    QCOMPARE(snap->events[0].kind, std::string("grounding"));
    QCOMPARE(snap->events[1].kind, std::string("collision"));
    QCOMPARE(snap->events[2].kind, std::string("fault_start"));
    for (std::size_t i = 0; i < 2 * kEventsShown; ++i) b.addEvent(eventAt(10.0 + static_cast<double>(i), "x"));
    snap = b.build(Snapshot());
    QCOMPARE(snap->events.size(), kEventsShown);
    QCOMPARE(snap->events.back().t_s, 10.0 + static_cast<double>(2 * kEventsShown - 1));
    QCOMPARE(snap->events.front().t_s, 10.0 + static_cast<double>(kEventsShown));
  }

  void aReachedLegIsListedOnceUntilANewNavigationTakesOver() {
    SnapshotBuilder b;
    b.legReached(0, 5.0, PointNed{10.0, 0.0});
    b.legReached(0, 5.0, PointNed{10.0, 0.0});
    b.legReached(1, 9.0, PointNed{20.0, 0.0});
    SnapshotPtr snap = b.build(Snapshot());
    QCOMPARE(snap->events.size(), std::size_t{2});
    QCOMPARE(snap->events[0].kind, std::string("waypoint"));
    QCOMPARE(snap->events[0].other, std::string("waypoint 1 reached"));
    QCOMPARE(snap->events[1].x_m, 20.0);
    b.forgetReachedLegs();
    b.legReached(0, 12.0, PointNed{30.0, 0.0});
    QCOMPARE(b.build(Snapshot())->events.size(), std::size_t{3});
    b.reset();
    snap = b.build(Snapshot());
    QVERIFY(snap->events.empty());
    QVERIFY(snap->vessels.empty());
  }

  void everySnapshotHasANewSerialAndKeepsWhatTheSourceFilledIn() {
    SnapshotBuilder b;
    Snapshot s;
    s.t_s = 7.0;
    s.scenario_name = "x";
    const SnapshotPtr a = b.build(s);
    const SnapshotPtr c = b.build(s);
    QVERIFY(c->serial > a->serial);
    QCOMPARE(c->t_s, 7.0);
    QCOMPARE(c->scenario_name, std::string("x"));
  }

  void helpersDrawBoatsFieldsAndWaypoints() {
    BoatDef d;
    d.length_m = 10.0;
    d.width_m = 4.0;
    BoatState st;
    st.x_m = 100.0;
    st.y_m = 50.0;
    st.heading_rad = degToRad(90.0);  // east
    const BoatView v = boatView(BoatId{}, d, st);
    double max_y = -1e9, min_y = 1e9;
    for (const Vec2& q : v.hull) {
      max_y = std::max(max_y, q.y);
      min_y = std::min(min_y, q.y);
    }
    QVERIFY(std::abs(max_y - min_y - 10.0) < 1e-9);  // heading east: the length lies along y

    VectorFieldParams p;
    p.rows = 2;
    p.cols = 3;
    p.spacing_m = 50.0;
    p.manual_speed_mps = 0.5;
    const std::vector<Arrow> arrows = manualFieldArrows(p);
    QCOMPARE(arrows.size(), std::size_t{6});
    QCOMPARE(arrows.back().speed_mps, 0.5);

    MoveTo m;
    m.mode = MoveToMode::kFollowLine;
    m.wp1 = PointNed{1.0, 2.0};
    m.wp2 = PointNed{3.0, 4.0};
    const WaypointView w = waypointView(m, Georef{}, 7.5);
    QCOMPARE(w.tolerance_m, 7.5);  // no params: the default given
    QCOMPARE(w.wp2.y_m, 4.0);
    MissionLeg leg;
    leg.wp2 = PointNed{5.0, 6.0};
    leg.params.tolerance_m = 2.0;
    leg.status = MissionLeg::Status::kActive;
    const WaypointView lw = waypointView(leg);
    QVERIFY(lw.active && !lw.reached);
    QCOMPARE(lw.tolerance_m, 2.0);
  }
};

QTEST_MAIN(SnapshotBuilderTest)
#include "snapshot_builder_test.moc"

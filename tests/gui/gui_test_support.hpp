#pragma once
// Helpers shared by the GUI tests: answering a modal dialog, and dropping a
// command-panel icon on the map with the drag events Qt delivers for a drop.

#include <functional>

#include <QApplication>
#include <QDragEnterEvent>
#include <QDropEvent>
#include <QMimeData>
#include <QTest>
#include <QTimer>

#include "command_panel.hpp"
#include "map_view.hpp"

namespace asvsim::gui::testing {

/// Runs `act` on the first modal dialog of type D as soon as it is shown.
template <class D>
void onDialog(std::function<void(D*)> act) {
  auto* timer = new QTimer;
  timer->setInterval(10);
  QObject::connect(timer, &QTimer::timeout, [timer, act] {
    if (auto* d = qobject_cast<D*>(QApplication::activeModalWidget())) {
      timer->stop();
      timer->deleteLater();
      act(d);
    }
  });
  timer->start();
}

/// The enter, move and drop events of a drag of `icon` released at `at` on the map.
inline void dropIcon(MapView* map, DragIcon* icon, QPoint at) {
  QMimeData* mime = icon->makeMimeData();
  QDragEnterEvent enter(at, Qt::CopyAction, mime, Qt::LeftButton, Qt::NoModifier);
  QApplication::sendEvent(map, &enter);
  QVERIFY(enter.isAccepted());
  QDragMoveEvent move(at, Qt::CopyAction, mime, Qt::LeftButton, Qt::NoModifier);
  QApplication::sendEvent(map, &move);
  QDropEvent drop(QPointF(at), Qt::CopyAction, mime, Qt::LeftButton, Qt::NoModifier);
  QApplication::sendEvent(map, &drop);
  delete mime;
}

}  // namespace asvsim::gui::testing

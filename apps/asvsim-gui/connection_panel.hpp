#pragma once
/// \file
/// The connection panel: where the snapshots come from. In-process: "in-process"
/// and the recording state. Attached: the server address, the connection state
/// (connecting / connected / lost — reconnecting), messages per second, the
/// server, the topics subscribed and refused, and the clients and hardware peers
/// the server reports (its `status` topic, when it has one).

#include <QWidget>

#include "sim_source.hpp"

class QLabel;
class QListWidget;

namespace asvsim::gui {

class ConnectionPanel : public QWidget {
  Q_OBJECT
 public:
  explicit ConnectionPanel(QWidget* parent = nullptr);
  void setInfo(const ConnectionInfo& c);
  /// The shown state text ("in-process", "connecting", "connected", "lost — reconnecting").
  QString stateText() const;
  QString rateText() const;
  QStringList peerTexts() const;

 private:
  QLabel *state_, *address_, *rate_, *server_, *topics_, *detail_;
  QListWidget* peers_;
};

}  // namespace asvsim::gui

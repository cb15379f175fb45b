#include "connection_panel.hpp"

#include <QFormLayout>
#include <QLabel>
#include <QListWidget>
#include <QVBoxLayout>

namespace asvsim::gui {
namespace {

QLabel* label(const char* name) {
  auto* l = new QLabel;
  l->setObjectName(name);
  l->setWordWrap(true);
  l->setTextInteractionFlags(Qt::TextSelectableByMouse);
  return l;
}

}  // namespace

ConnectionPanel::ConnectionPanel(QWidget* parent) : QWidget(parent) {
  setObjectName("connectionPanel");
  auto* v = new QVBoxLayout(this);
  v->setContentsMargins(4, 4, 4, 4);
  auto* f = new QFormLayout;
  state_ = label("connState");
  address_ = label("connAddress");
  rate_ = label("connRate");
  server_ = label("connServer");
  topics_ = label("connTopics");
  detail_ = label("connDetail");
  f->addRow("state", state_);
  f->addRow("address", address_);
  f->addRow("messages", rate_);
  f->addRow("server", server_);
  f->addRow("topics", topics_);
  f->addRow("note", detail_);
  v->addLayout(f);
  v->addWidget(new QLabel("Clients and peers"));
  peers_ = new QListWidget;
  peers_->setObjectName("connPeers");
  peers_->setMinimumHeight(50);
  // an adapter's line (kind, endpoint, state, peers, counts, last problem) is long: wrap it in the narrow dock
  peers_->setWordWrap(true);
  peers_->setUniformItemSizes(false);
  peers_->setResizeMode(QListView::Adjust);
  peers_->setTextElideMode(Qt::ElideNone);
  v->addWidget(peers_, 1);
}

void ConnectionPanel::setInfo(const ConnectionInfo& c) {
  using S = ConnectionInfo::State;
  state_->setText(asvsim::gui::stateText(c));
  const char* colour = c.state == S::kConnected ? "#1a7f1a" : c.state == S::kLost ? "#c02020" : c.state == S::kConnecting ? "#b07000" : "#404040";
  state_->setStyleSheet(QString("font-weight: bold; color: %1").arg(colour));
  if (c.state == S::kInProcess) {
    address_->setText("this process");
    rate_->setText("—");
    server_->setText("the simulation runs in the GUI's worker thread");
    topics_->setText("—");
    detail_->setText(c.recording ? "● recording to " + c.recording_path : "not recording");
    if (peers_->count() != 1 || peers_->item(0)->text() != "none (in-process)") {
      peers_->clear();
      peers_->addItem("none (in-process)");
    }
    return;
  }
  address_->setText(c.address);
  rate_->setText(QString("%1 /s (%2 in all%3)")
                     .arg(c.messages_per_s, 0, 'f', 0)
                     .arg(c.messages)
                     .arg(c.reconnects > 0 ? QString(", %1 reconnect%2").arg(c.reconnects).arg(c.reconnects > 1 ? "s" : "") : QString()));
  server_->setText(c.server.isEmpty() ? "—" : c.server);
  QString t = c.topics.join(", ");
  if (!c.unavailable.isEmpty()) t += QString("%1(not offered: %2)").arg(t.isEmpty() ? "" : "  ", c.unavailable.join(", "));
  topics_->setText(t.isEmpty() ? "—" : t);
  detail_->setText(c.detail);
  QStringList want = c.peers;
  if (want.isEmpty())
    want << (c.unavailable.contains("status") ? QString("the server does not report its clients (no status topic)")
                                              : QString("none reported"));
  if (peerTexts() != want) {
    peers_->clear();
    for (const QString& p : want) {
      auto* item = new QListWidgetItem(p, peers_);
      item->setToolTip(p);
    }
  }
}

QString ConnectionPanel::stateText() const { return state_->text(); }
QString ConnectionPanel::rateText() const { return rate_->text(); }
QStringList ConnectionPanel::peerTexts() const {
  QStringList out;
  for (int i = 0; i < peers_->count(); ++i) out << peers_->item(i)->text();
  return out;
}

}  // namespace asvsim::gui

#pragma once
// The vessel's navigation on Qt's virtual CAN bus, for the tests that play it
// (tests/can and tests/gui, so no GoogleTest here). The virtualcan plugin's bus
// is a TCP server that the first device opened on a machine starts; the peer
// opens its device first, on a free private port, so this process owns the
// server and it goes away with the test (no shared 35468). Its state frames,
// decoded with the layouts of docs/asvsim.dbc, merge into one record per
// simulated instant.

#include <QCanBus>
#include <QCanBusDevice>
#include <QCanBusFrame>
#include <QCoreApplication>

#include <chrono>
#include <cstdint>
#include <functional>
#include <map>
#include <memory>
#include <string>
#include <thread>
#include <vector>

#include "asvsim/io/can/can_codec.hpp"
#include "support/process_support.hpp"

namespace asvsim::testing {

/// Runs Qt's event loop for `seconds` (the bus device lives on it).
inline void pumpEvents(double seconds) {
  const auto until = std::chrono::steady_clock::now() + std::chrono::duration<double>(seconds);
  while (std::chrono::steady_clock::now() < until) {
    QCoreApplication::processEvents(QEventLoop::AllEvents, 5);
    std::this_thread::sleep_for(std::chrono::milliseconds(1));
  }
}

inline bool haveVirtualCan() { return QCanBus::instance()->plugins().contains("virtualcan"); }

inline QCanBusFrame canFrame(std::uint32_t id, const can::Payload& p) {
  return QCanBusFrame(id, QByteArray(reinterpret_cast<const char*>(p.data()), static_cast<qsizetype>(p.size())));
}

/// A virtualcan device on tcp://127.0.0.1:PORT/can0, PORT free a moment ago,
/// connected within `timeout_s` or with error() saying why not. Needs a
/// QCoreApplication.
class VirtualCanPeer {
 public:
  explicit VirtualCanPeer(double timeout_s = 5.0)
      : url_("tcp://127.0.0.1:" + std::to_string(freeLoopbackPort(SOCK_STREAM)) + "/can0") {
    QString err;
    device_.reset(QCanBus::instance()->createDevice("virtualcan", QString::fromStdString(url_), &err));
    if (!device_) {
      error_ = "virtualcan " + url_ + ": " + err.toStdString();
      return;
    }
    if (!device_->connectDevice()) {
      error_ = "virtualcan " + url_ + ": " + device_->errorString().toStdString();
      return;
    }
    const auto until = std::chrono::steady_clock::now() + std::chrono::duration<double>(timeout_s);
    while (!connected() && std::chrono::steady_clock::now() < until) pumpEvents(0.005);
    if (!connected()) error_ = "virtualcan " + url_ + ": not connected after " + std::to_string(timeout_s) + " s";
    QObject::connect(device_.get(), &QCanBusDevice::framesReceived, device_.get(), [this] {
      for (const QCanBusFrame& f : device_->readAllFrames())
        if (on_frame_) on_frame_(f);
    });
  }
  ~VirtualCanPeer() { close(); }
  VirtualCanPeer(const VirtualCanPeer&) = delete;
  VirtualCanPeer& operator=(const VirtualCanPeer&) = delete;

  bool connected() const { return device_ && device_->state() == QCanBusDevice::ConnectedState; }
  const std::string& error() const { return error_; }
  /// The bus as `asvsim serve --can virtualcan:URL` takes it.
  const std::string& url() const { return url_; }
  QCanBusDevice& device() { return *device_; }
  /// Every frame received goes to `fn`, in order.
  void onFrame(std::function<void(const QCanBusFrame&)> fn) { on_frame_ = std::move(fn); }
  bool send(std::uint32_t id, const can::Payload& p) { return device_->writeFrame(canFrame(id, p)); }
  /// Leaves the bus (once: Qt warns about a device closing or closed).
  void close() {
    if (!device_) return;
    const QCanBusDevice::CanBusDeviceState st = device_->state();
    if (st == QCanBusDevice::ConnectedState || st == QCanBusDevice::ConnectingState) device_->disconnectDevice();
  }

 private:
  std::string url_, error_;
  std::unique_ptr<QCanBusDevice> device_;
  std::function<void(const QCanBusFrame&)> on_frame_;
};

/// The simulator's state frames merged: at each attitude frame (the last of an
/// instant's three), one record of every signal of the latest position, motion
/// and attitude frames, by signal name. The layouts must not be null.
struct CanStateRecords {
  CanStateRecords(const can::FrameLayout* position_frame, const can::FrameLayout* motion_frame,
                  const can::FrameLayout* attitude_frame)
      : position(position_frame), motion(motion_frame), attitude(attitude_frame) {}

  const can::FrameLayout* position;
  const can::FrameLayout* motion;
  const can::FrameLayout* attitude;
  std::vector<std::map<std::string, double>> records;

  void add(const QCanBusFrame& f) {
    const QByteArray b = f.payload();
    latest_[f.frameId()] = can::Payload(b.begin(), b.end());
    if (f.frameId() != attitude->id || !latest_.count(position->id) || !latest_.count(motion->id)) return;
    std::map<std::string, double> s;
    for (const can::FrameLayout* fl : {position, motion, attitude})
      for (const can::Signal& sig : fl->signal_defs) s[sig.name] = can::decodeSignal(sig, latest_[fl->id]);
    records.push_back(s);
  }

 private:
  std::map<std::uint32_t, can::Payload> latest_;
};

}  // namespace asvsim::testing

// CAN transport (Qt SerialBus) over the codec in can_codec.cpp.

#include "asvsim/adapters/can/can_adapter.hpp"

#include <cmath>
#include <cstdio>
#include <utility>
#include <vector>

#include <QCanBus>
#include <QCanBusDevice>
#include <QCanBusFrame>

#include "asvsim/core/format.hpp"
#include "asvsim/core/units.hpp"
#include "asvsim/service/service.hpp"
#include "asvsim/scenario/vessel_index.hpp"
#include "asvsim/faults/faults.hpp"

namespace asvsim::can {
namespace {

using service::ServiceError;

class CanAdapter final : public service::Adapter {
 public:
  CanAdapter(CanEndpoint ep, CanLayout layout) : ep_(std::move(ep)), layout_(std::move(layout)) {}

  void start(service::AdapterHost& host) override {
    host_ = &host;
    if (const std::string e = vesselIndexError(layout_.vessel, host.run().model().vessels.size()); !e.empty())
      throw ServiceError("--can-vessel: " + e);
    QString err;
    const QStringList plugins = QCanBus::instance()->plugins();
    if (!plugins.contains(QString::fromStdString(ep_.plugin)))
      throw ServiceError("--can " + ep_.text + ": no CAN plugin \"" + ep_.plugin + "\"; installed: " +
                         plugins.join(", ").toStdString());
    device_.reset(QCanBus::instance()->createDevice(QString::fromStdString(ep_.plugin),
                                                    QString::fromStdString(ep_.interface_name), &err));
    if (!device_) throw ServiceError("--can " + ep_.text + ": " + err.toStdString());
    if (device_->error() != QCanBusDevice::NoError)
      throw ServiceError("--can " + ep_.text + ": " + device_->errorString().toStdString());
    QObject::connect(device_.get(), &QCanBusDevice::framesReceived, device_.get(), [this] { onFrames(); });
    QObject::connect(device_.get(), &QCanBusDevice::errorOccurred, device_.get(), [this](QCanBusDevice::CanBusError) {
      last_error_ = device_->errorString().toStdString();
      host_->log("can " + ep_.text + ": " + last_error_);
    });
    QObject::connect(device_.get(), &QCanBusDevice::stateChanged, device_.get(), [this](QCanBusDevice::CanBusDeviceState s) {
      if (s == QCanBusDevice::ConnectedState) host_->log("can " + ep_.text + ": connected");
      if (s == QCanBusDevice::UnconnectedState && !stopping_) {
        last_error_ = "the bus disconnected";
        host_->log("can " + ep_.text + ": disconnected");
      }
    });
    if (!device_->connectDevice())
      throw ServiceError("--can " + ep_.text + ": cannot connect: " + device_->errorString().toStdString());
  }

  std::optional<std::size_t> commandedVessel() const override { return layout_.vessel; }

  void afterReset() override {
    // simulated time went back to 0: the timeout and the state schedule start over
    if (have_command_) last_command_t_ = host_->run().timeSeconds();
    next_state_t_ = 0.0;
  }

  std::vector<service::AdapterCommand> pollCommands() override { return std::exchange(commands_, {}); }

  void onOutputs(const ScenarioRun& run, const StepOutputs& out) override {
    const double t = run.timeSeconds();
    // a can_node_silent fault (scenario faults:, logged as fault_start/fault_end by the core)
    const CanNodeFaults nf = activeCanNodeFaults(run.model().faults, run.state().faults, layout_.vessel);
    if (nf.tx_silent != tx_silent_ || nf.rx_deaf != rx_deaf_) {
      tx_silent_ = nf.tx_silent;
      rx_deaf_ = nf.rx_deaf;
      if (tx_silent_ || rx_deaf_)
        host_->log("can " + ep_.text + ": can_node_silent fault: " + (tx_silent_ ? "no state frames" : "") +
                   (tx_silent_ && rx_deaf_ ? ", " : "") + (rx_deaf_ ? "command frames ignored" : ""));
      else
        host_->log("can " + ep_.text + ": can_node_silent fault over: " + std::to_string(silenced_) +
                   " state frames not sent, " + std::to_string(ignored_) + " command frames ignored so far");
    }
    // the command timeout runs in simulated time, so it means the same at any --speed
    if (have_command_ && !timed_out_ && t - last_command_t_ > layout_.command_timeout_s + 1e-9) {
      timed_out_ = true;
      command(ActuatorCommand{});
      host_->event("command_timeout", layout_.vessel,
                   "no CAN command for " + formatNumber(t - last_command_t_) + " s (limit " +
                       formatNumber(layout_.command_timeout_s) + " s): motors and rudder set to 0");
    }
    if (!device_ || device_->state() != QCanBusDevice::ConnectedState) return;
    // state frames at state_hz of simulated time (0: every control period)
    // the control period closest to each multiple of 1/state_hz sends: with whole-ns periods (1/1200 s is
    // 833333 ns) the multiples fall between periods
    if (layout_.state_hz > 0.0) {
      const double half = 0.5 * nsToSeconds(run.model().control_period_ns);
      if (t + half < next_state_t_) return;
      next_state_t_ = (std::floor((t + half) * layout_.state_hz) + 1.0) / layout_.state_hz;
    }
    if (tx_silent_) {
      silenced_ += 3;
      return;
    }
    const Sample& s = out.samples[layout_.vessel];
    VesselCanState st;
    st.lat_deg = s.lat_deg;
    st.lon_deg = s.lon_deg;
    st.heading_deg = s.heading_deg;
    st.surge_mps = s.u_mps;
    st.yaw_rate_dps = s.r_dps;
    st.flow_mps = s.uflow_mps;
    st.pitch_deg = s.pitch_deg;
    st.roll_deg = s.roll_deg;
    st.t_s = s.t_s;
    for (const Frame& f : encodeState(layout_, st)) {
      QCanBusFrame q(f.id, QByteArray(reinterpret_cast<const char*>(f.payload.data()), static_cast<qsizetype>(f.payload.size())));
      q.setExtendedFrameFormat(f.extended);
      if (device_->writeFrame(q)) ++tx_;
      else last_error_ = "write failed: " + device_->errorString().toStdString();
    }
  }

  void stop() override {
    stopping_ = true;
    if (device_ && device_->state() != QCanBusDevice::UnconnectedState) device_->disconnectDevice();
  }

  service::AdapterStatus status() const override {
    service::AdapterStatus st;
    st.kind = "can";
    st.endpoint = ep_.text;
    st.up = device_ && device_->state() == QCanBusDevice::ConnectedState;
    // a bus has no addresses: the peer is "the navigation" while its commands are fresh
    if (have_command_ && !timed_out_) st.peers.push_back("navigation (command id " + std::to_string(layout_.command.id) + ")");
    st.rx = rx_;
    st.tx = tx_;
    st.drops = drops_;
    st.last_error = last_error_;
    if (tx_silent_ || rx_deaf_)
      st.last_error = std::string("silent (can_node_silent fault): ") + std::to_string(silenced_) +
                      " state frames not sent, " + std::to_string(ignored_) + " commands ignored";
    return st;
  }

 private:
  void onFrames() {
    for (const QCanBusFrame& f : device_->readAllFrames()) {
      if (f.frameType() != QCanBusFrame::DataFrame) continue;
      const QByteArray b = f.payload();
      const Payload p(b.begin(), b.end());
      Reject why = Reject::kNone;
      const auto cmd = decodeCommand(layout_, f.frameId(), f.hasExtendedFrameFormat(), p, &why);
      if (!cmd) {
        // our own state frames are not echoed by the plugins; anything else on the bus is someone else's traffic
        ++drops_;
        char buf[160];
        std::snprintf(buf, sizeof buf, "frame id 0x%X with %d bytes dropped: %s", f.frameId(), static_cast<int>(b.size()),
                      why == Reject::kWrongId ? "not the command id" : "wrong length");
        last_error_ = buf;
        if (drops_ <= 5 || drops_ % 1000 == 0) host_->log("can " + ep_.text + ": " + last_error_ + " (" + std::to_string(drops_) + " so far)");
        continue;
      }
      if (rx_deaf_) {
        ++ignored_;  // a deaf node (can_node_silent rx): the command never reaches the vessel
        continue;
      }
      ++rx_;
      if (timed_out_) host_->event("command_resumed", layout_.vessel, "CAN commands are arriving again");
      timed_out_ = false;
      have_command_ = true;
      last_command_t_ = host_->run().timeSeconds();
      command(ActuatorCommand{degToRad(cmd->rudder_deg), cmd->nl_rpm, cmd->nr_rpm});
    }
  }

  // held from the next control period, through the service's arbitration
  void command(const ActuatorCommand& c) { commands_.push_back({layout_.vessel, "can", c}); }

  struct DeviceDeleter {
    void operator()(QCanBusDevice* d) const { delete d; }
  };

  CanEndpoint ep_;
  CanLayout layout_;
  service::AdapterHost* host_ = nullptr;
  std::unique_ptr<QCanBusDevice, DeviceDeleter> device_;
  bool have_command_ = false, timed_out_ = false, stopping_ = false;
  bool tx_silent_ = false, rx_deaf_ = false;  ///< a can_node_silent fault is active
  double last_command_t_ = 0.0, next_state_t_ = 0.0;
  std::uint64_t silenced_ = 0, ignored_ = 0;  ///< frames not sent / commands not taken because of the fault
  std::uint64_t rx_ = 0, tx_ = 0, drops_ = 0;
  std::string last_error_;
  std::vector<service::AdapterCommand> commands_;  ///< received since the last pollCommands()
};

}  // namespace

CanEndpoint parseCanEndpoint(std::string_view text) {
  CanEndpoint ep;
  ep.text = std::string(text);
  const std::size_t colon = text.find(':');
  if (colon == std::string_view::npos || colon == 0 || colon + 1 == text.size())
    throw ServiceError("--can " + ep.text + ": expected PLUGIN:INTERFACE, e.g. socketcan:can0 or virtualcan:can0");
  ep.plugin = std::string(text.substr(0, colon));
  ep.interface_name = std::string(text.substr(colon + 1));
  return ep;
}

std::shared_ptr<service::Adapter> makeCanAdapter(const CanEndpoint& endpoint, const CanLayout& layout) {
  validate(layout);
  return std::make_shared<CanAdapter>(endpoint, layout);
}

namespace {

// `asvsim serve --can BUS [--can-config FILE --can-timeout S --can-vessel V --can-state-hz HZ]`
std::shared_ptr<service::Adapter> makeCanFromSpec(const service::AdapterSpec& spec) {
  try {
    CanLayout layout = spec.has("config") ? loadCanLayout(spec.text("config")) : defaultCanLayout();
    layout.command_timeout_s = spec.number("timeout", layout.command_timeout_s);
    layout.state_hz = spec.number("state-hz", layout.state_hz);
    layout.vessel = spec.index("vessel", layout.vessel);
    return makeCanAdapter(parseCanEndpoint(spec.endpoint), layout);
  } catch (const CanConfigError& e) {
    throw ServiceError(std::string("--can-config ") + e.what());
  }
}

const service::AdapterRegistration kRegistration{"can", "the hybrid configuration's CAN bus (docs/can.md)",
                                                 makeCanFromSpec};

}  // namespace

}  // namespace asvsim::can

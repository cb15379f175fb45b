#include "sim_source.hpp"

#include "sim_worker.hpp"

namespace asvsim::gui {

QString stateText(const ConnectionInfo& c) {
  switch (c.state) {
    case ConnectionInfo::State::kInProcess: return "in-process";
    case ConnectionInfo::State::kConnecting: return "connecting";
    case ConnectionInfo::State::kConnected: return "connected";
    case ConnectionInfo::State::kLost: return "lost — reconnecting";
  }
  return {};
}

InProcessSource::InProcessSource(Scenario scenario, std::string yaml_text, QObject* parent) : SimSource(parent) {
  worker_ = new SimWorker(std::move(scenario), std::move(yaml_text));
  worker_->moveToThread(&thread_);
  thread_.setObjectName("asvsim-sim");
  thread_.start();
  QMetaObject::invokeMethod(worker_, &SimWorker::init, Qt::QueuedConnection);
  connect(worker_, &SimWorker::message, this, &SimSource::message);
}

InProcessSource::~InProcessSource() {
  QMetaObject::invokeMethod(worker_, &SimWorker::shutdown, Qt::BlockingQueuedConnection);
  thread_.quit();
  thread_.wait();
  delete worker_;
}

SnapshotPtr InProcessSource::latest() const { return worker_->latest(); }

ConnectionInfo InProcessSource::connection() const {
  ConnectionInfo c;
  const SnapshotPtr s = worker_->latest();
  c.recording = s->recording;
  c.recording_path = QString::fromStdString(s->recording_path);
  return c;
}

void InProcessSource::addBoat(const BoatDef& def) { worker_->addBoat(def); }
void InProcessSource::moveBoat(BoatId id, double x_m, double y_m) { worker_->moveBoat(id, x_m, y_m); }
void InProcessSource::addShallow(const ShallowDef& def) { worker_->addShallow(def); }
void InProcessSource::setWind(const FieldEdit& e) { worker_->setWind(e); }
void InProcessSource::setCurrent(const FieldEdit& e) { worker_->setCurrent(e); }
void InProcessSource::setWaves(const WaveEdit& e) { worker_->setWaves(e); }
void InProcessSource::sendMoveTo(std::size_t vessel, const MoveTo& m) { worker_->sendMoveTo(vessel, m); }
void InProcessSource::setRecording(const std::string& csv_path) { worker_->setRecording(csv_path); }
void InProcessSource::load(Scenario scenario, std::string yaml_text) { worker_->load(std::move(scenario), std::move(yaml_text)); }
void InProcessSource::start() { QMetaObject::invokeMethod(worker_, &SimWorker::start, Qt::QueuedConnection); }
void InProcessSource::pause() { QMetaObject::invokeMethod(worker_, &SimWorker::pause, Qt::QueuedConnection); }
void InProcessSource::stepOnce() { QMetaObject::invokeMethod(worker_, &SimWorker::stepOnce, Qt::QueuedConnection); }
void InProcessSource::setSpeed(double factor) {
  QMetaObject::invokeMethod(worker_, [w = worker_, factor] { w->setSpeed(factor); }, Qt::QueuedConnection);
}
void InProcessSource::reset() { QMetaObject::invokeMethod(worker_, &SimWorker::reset, Qt::QueuedConnection); }
void InProcessSource::runFor(double seconds) {
  QMetaObject::invokeMethod(worker_, [w = worker_, seconds] { w->runFor(seconds); }, Qt::BlockingQueuedConnection);
}

}  // namespace asvsim::gui

#include "call_queue.hpp"

#include <QThread>

namespace asvsim::gui {

CallQueue::CallQueue(QObject* parent) : QObject(parent) {
  connect(this, &CallQueue::pending, this, &CallQueue::drain, Qt::QueuedConnection);
}

void CallQueue::post(std::function<void()> call) {
  bool wake = false;
  {
    std::lock_guard<std::mutex> lock(mutex_);
    calls_.push_back(std::move(call));
    wake = !wake_sent_;
    wake_sent_ = true;
  }
  if (wake) emit pending();
}

void CallQueue::postAndWait(std::function<void()> call) {
  if (QThread::currentThread() == thread()) {
    drain();  // what was posted before comes first here too
    call();
    return;
  }
  bool done = false;
  post([&] {
    call();
    std::lock_guard<std::mutex> lock(done_mutex_);
    done = true;
    done_cv_.notify_all();
  });
  std::unique_lock<std::mutex> lock(done_mutex_);
  done_cv_.wait(lock, [&] { return done; });
}

bool CallQueue::drain() {
  std::vector<std::function<void()>> todo;
  {
    std::lock_guard<std::mutex> lock(mutex_);
    todo.swap(calls_);
    wake_sent_ = false;
  }
  for (auto& c : todo) c();
  return !todo.empty();
}

}  // namespace asvsim::gui

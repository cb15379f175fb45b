#pragma once
/// \file
/// Calls into another thread: the one way the GUI's threads (the window, the
/// in-process simulation worker, the attach client) hand each other work.
///
/// A call is a std::function queued under a mutex and run, in order, in the
/// thread the CallQueue lives in, by its event loop (or by drain() when that
/// thread is busy in a loop of its own). The wake-up is a queued signal with
/// no arguments, connected when the queue is made, before another thread can
/// see it. So all a call carries crosses threads through the mutex — a
/// hand-over ThreadSanitizer follows — and never through memory Qt allocates
/// per event, which, with Debian's Qt not built for ThreadSanitizer, it
/// cannot see being handed over (queued slot calls with arguments or
/// functors show as races: docs/reliability.md, Sanitizers).

#include <condition_variable>
#include <functional>
#include <mutex>
#include <vector>

#include <QObject>

namespace asvsim::gui {

class CallQueue : public QObject {
  Q_OBJECT

 public:
  explicit CallQueue(QObject* parent = nullptr);

  /// Any thread: `call` runs in this object's thread, after the calls posted before it.
  void post(std::function<void()> call);
  /// Any thread: post, then wait until it has run (run at once in the queue's own thread).
  void postAndWait(std::function<void()> call);
  /// This object's thread: run the calls queued so far; true if there were any.
  bool drain();

 signals:
  /// Internal: wakes the owning thread's event loop (one per batch of posts).
  void pending();

 private:
  std::mutex mutex_;
  std::vector<std::function<void()>> calls_;
  bool wake_sent_ = false;  ///< guarded by mutex_: a pending() is on its way
  std::mutex done_mutex_;
  std::condition_variable done_cv_;
};

}  // namespace asvsim::gui

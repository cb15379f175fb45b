#pragma once
// What Fast DDS's listener threads received, handed to the service's thread: a
// mutex-protected, bounded queue and an eventfd the service's event loop watches
// (a QSocketNotifier), so nothing crosses threads through Qt.

#include <atomic>
#include <cstdint>
#include <deque>
#include <mutex>
#include <string>
#include <vector>

namespace asvsim::ros2 {

/// One received message, decoded to plain numbers in the listener thread.
struct Inbound {
  enum class Kind {
    kRpmLeft, kRpmRight,        ///< asvsim profile, std_msgs/Float64 [rpm]
    kThrustLeft, kThrustRight,  ///< VRX profile, std_msgs/Float64 [N]
    kAngleLeft, kAngleRight,    ///< VRX profile, std_msgs/Float64 thruster angle [rad]
    kRudder,                    ///< std_msgs/Float64 [rad], counter-clockwise positive
    kCmdVel,                    ///< geometry_msgs/Twist: values = {linear.x, angular.z}
    kGoal,                      ///< geometry_msgs/PoseStamped: values = {x, y, qx, qy, qz, qw}
    kPath,                      ///< nav_msgs/Path: values = x0, y0, x1, y1, ...
    kStep,                      ///< std_msgs/UInt32: values = {periods}
  };
  Kind kind = Kind::kRudder;
  std::size_t vessel = 0;
  std::vector<double> values;
  std::string frame_id;  ///< of a goal or path
};

class Inbox {
 public:
  /// At most this many messages wait; beyond it a message is dropped and counted.
  static constexpr std::size_t kCapacity = 4096;

  Inbox();
  ~Inbox();
  Inbox(const Inbox&) = delete;
  Inbox& operator=(const Inbox&) = delete;

  /// From any thread: queues `m` and wakes the event loop.
  void push(Inbound m);
  /// From the service's thread: everything queued, oldest first (and clears the wake-up);
  /// without a wake-up since the last call, nothing and no system call (every control period).
  std::vector<Inbound> drain();
  /// Makes fd() readable again (something drained still needs the event loop).
  void wake();
  /// The descriptor that becomes readable when something is queued.
  int fd() const { return fd_; }
  std::uint64_t dropped() const;

 private:
  mutable std::mutex mutex_;
  std::deque<Inbound> queue_;
  std::uint64_t dropped_ = 0;
  std::atomic<bool> woken_{false};  // set after each write to fd_, so a set fd_ is never missed
  int fd_ = -1;
};

}  // namespace asvsim::ros2

// The listener threads' queue to the service's thread (inbox.hpp).

#include "inbox.hpp"

#include <sys/eventfd.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <stdexcept>

namespace asvsim::ros2 {

Inbox::Inbox() : fd_(::eventfd(0, EFD_NONBLOCK | EFD_CLOEXEC)) {
  if (fd_ < 0) throw std::runtime_error(std::string("ros2: eventfd: ") + std::strerror(errno));
}

Inbox::~Inbox() {
  if (fd_ >= 0) ::close(fd_);
}

void Inbox::push(Inbound m) {
  {
    std::lock_guard lock(mutex_);
    if (queue_.size() >= kCapacity) {
      ++dropped_;
      return;
    }
    queue_.push_back(std::move(m));
  }
  wake();
}

void Inbox::wake() {
  const std::uint64_t one = 1;
  // a full counter (2^64 - 2 wake-ups unread) cannot happen; EAGAIN would only mean "already awake"
  [[maybe_unused]] const ssize_t n = ::write(fd_, &one, sizeof one);
  woken_.store(true, std::memory_order_release);
}

std::vector<Inbound> Inbox::drain() {
  // cleared before the read: a write after it sets the flag again
  if (!woken_.exchange(false, std::memory_order_acq_rel)) return {};
  std::uint64_t count = 0;
  [[maybe_unused]] const ssize_t n = ::read(fd_, &count, sizeof count);
  std::lock_guard lock(mutex_);
  std::vector<Inbound> out(std::make_move_iterator(queue_.begin()), std::make_move_iterator(queue_.end()));
  queue_.clear();
  return out;
}

std::uint64_t Inbox::dropped() const {
  std::lock_guard lock(mutex_);
  return dropped_;
}

}  // namespace asvsim::ros2

#pragma once
// Wakes one waiting thread (the DDS bridge) when a periodic task has handed it something, with
// no lock and no waiting on the ringing side: the first ring() since the waiter last woke writes
// an eventfd (one system call that never blocks); the rings after it, until the waiter wakes
// again, only read a flag. So a 13 kHz task that hands over samples at 120 Hz makes at most 120
// system calls a second, and the bridge sleeps until there is work instead of polling.
#include <atomic>
#include <cstdint>

namespace gondola {

class Doorbell {
 public:
  Doorbell();  // throws std::runtime_error if the kernel refuses an eventfd
  ~Doorbell();
  Doorbell(const Doorbell&) = delete;
  Doorbell& operator=(const Doorbell&) = delete;

  // Any thread, wait-free.
  void ring();
  // The one waiting thread: sleeps until rung or until `timeout_ns` passed; true if rung. It
  // re-arms before returning, so what is handed over while the caller works wakes the next wait.
  bool wait(int64_t timeout_ns);
  uint64_t rings() const { return rings_.load(std::memory_order_relaxed); }  // system calls made

 private:
  int fd_ = -1;
  std::atomic<bool> armed_{true};
  std::atomic<uint64_t> rings_{0};
};

}  // namespace gondola

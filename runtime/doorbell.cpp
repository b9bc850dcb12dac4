#include "runtime/doorbell.hpp"

#include <poll.h>
#include <sys/eventfd.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <ctime>
#include <stdexcept>
#include <string>

namespace gondola {

Doorbell::Doorbell() : fd_(eventfd(0, EFD_NONBLOCK | EFD_CLOEXEC)) {
  if (fd_ < 0) throw std::runtime_error(std::string("cannot create an eventfd for the DDS bridge: ") + std::strerror(errno));
}

Doorbell::~Doorbell() { close(fd_); }

void Doorbell::ring() {
  if (!armed_.exchange(false, std::memory_order_acq_rel)) return;
  const uint64_t one = 1;
  // Non-blocking; it can only fail if the counter were near 2^64, which one ring per wake-up never reaches.
  [[maybe_unused]] const ssize_t n = write(fd_, &one, sizeof one);
  rings_.fetch_add(1, std::memory_order_relaxed);
}

bool Doorbell::wait(int64_t timeout_ns) {
  pollfd p{fd_, POLLIN, 0};
  const timespec ts{static_cast<time_t>(timeout_ns / 1'000'000'000), static_cast<long>(timeout_ns % 1'000'000'000)};
  const bool rung = ppoll(&p, 1, &ts, nullptr) > 0;
  uint64_t count = 0;
  if (rung) [[maybe_unused]] const ssize_t n = read(fd_, &count, sizeof count);
  armed_.exchange(true, std::memory_order_acq_rel);  // pairs with ring(): what it handed over is visible now
  return rung;
}

}  // namespace gondola

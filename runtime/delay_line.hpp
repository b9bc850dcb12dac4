#pragma once
// A late link on simulated time: each sample its writer wrote comes out latency plus a pseudo-random
// 0..jitter after it was written (its header stamp), never before the one offered ahead of it, so
// late samples bunch as they do behind a stalled DDS link. Storage is allocated once.
#include <algorithm>
#include <cstdint>
#include <vector>

#include "runtime/hash_mix.hpp"

namespace gondola {

template <class Sample>  // a Stamped<T>
class DelayLine {
 public:
  DelayLine(int64_t latency_ns, int64_t jitter_ns, uint64_t seed)
      : latency_ns_(latency_ns), jitter_ns_(jitter_ns), seed_(seed), slots_(kCapacity) {}
  int64_t latency_ns() const { return latency_ns_; }
  int64_t jitter_ns() const { return jitter_ns_; }

  void offer(const Sample& s) {
    const uint64_t h = hash_mix(seed_ ^ s.msg.header().seq());
    const int64_t jitter = jitter_ns_ > 0 ? static_cast<int64_t>(h % static_cast<uint64_t>(jitter_ns_ + 1)) : 0;
    last_due_ns_ = std::max(last_due_ns_, s.msg.header().stamp_ns() + latency_ns_ + jitter);
    if (queued_ == kCapacity) drop_oldest();
    slots_[(head_ + queued_) % kCapacity] = {s, last_due_ns_};
    ++queued_;
  }

  // The newest sample due by now_ns, arriving at its due time; false if none came out.
  bool pass(int64_t now_ns, Sample& out) {
    bool passed = false;
    while (queued_ > 0 && slots_[head_].due_ns <= now_ns) {
      out = slots_[head_].sample;
      out.arrival_ns = slots_[head_].due_ns;
      drop_oldest();
      passed = true;
    }
    return passed;
  }

 private:
  static constexpr std::size_t kCapacity = 512;  // a 13 kHz writer's 39 ms; older ones are dropped
  struct Slot {
    Sample sample;
    int64_t due_ns = 0;
  };
  void drop_oldest() {
    head_ = (head_ + 1) % kCapacity;
    --queued_;
  }

  int64_t latency_ns_, jitter_ns_;
  uint64_t seed_;
  std::vector<Slot> slots_;
  std::size_t head_ = 0, queued_ = 0;
  int64_t last_due_ns_ = INT64_MIN;
};

}  // namespace gondola

#pragma once
// What the host did to every process at once, measured beside the system under test so that a
// soak can tell a stall of the machine from a fault of the software: the hypervisor's steal time
// per CPU (/proc/stat), sampled every 100 ms, recording every sample with at least min_gap_s
// stolen; and a thread sleeping 1 ms at a time, on whichever CPU the scheduler gives it (pinned,
// it would sit behind the pinned real-time task and report that task's work as stalls),
// recording every wake-up more than min_gap_s late: a stall of the whole machine. Neither is
// real-time code: the soak runs them in its own process.
#include <atomic>
#include <mutex>
#include <thread>
#include <vector>

#include <nlohmann/json.hpp>

namespace gondola::soak {

class HostStallProbe {
 public:
  explicit HostStallProbe(double t0_s, double min_gap_s = 0.02);
  ~HostStallProbe();
  HostStallProbe(const HostStallProbe&) = delete;
  HostStallProbe& operator=(const HostStallProbe&) = delete;

  void stop();
  // [{"cpu", "kind" ("late wake-up" | "steal"), "from_s", "to_s", "ms" (time lost)}], times from t0_s.
  nlohmann::json stalls() const;

 private:
  void sleep_probe();
  void steal_probe();
  void record(int cpu, const char* kind, double from_s, double to_s, double lost_s);

  double t0_s_, min_gap_s_;
  std::atomic<bool> stop_{false};
  std::vector<std::thread> threads_;
  mutable std::mutex mutex_;
  nlohmann::json stalls_ = nlohmann::json::array();
};

}  // namespace gondola::soak

#include "soak/host_stall_probe.hpp"

#include <sched.h>
#include <time.h>
#include <unistd.h>

#include <fstream>
#include <sstream>
#include <string>

#include "runtime/clock.hpp"

namespace gondola::soak {
namespace {

double now_s() { return static_cast<double>(monotonic_ns()) * 1e-9; }

// Steal time per CPU in seconds, from /proc/stat's cpuN lines (8th value, in USER_HZ ticks).
std::vector<double> steal_s() {
  std::vector<double> out;
  std::ifstream in("/proc/stat");
  const double tick_s = 1.0 / static_cast<double>(sysconf(_SC_CLK_TCK));
  for (std::string line; std::getline(in, line);) {
    if (line.rfind("cpu", 0) != 0 || line.size() < 4 || line[3] == ' ') continue;  // cpuN lines only
    std::istringstream fields(line);
    std::string name;
    double v[8] = {};
    fields >> name;
    for (double& x : v) fields >> x;
    out.push_back(v[7] * tick_s);
  }
  return out;
}

}  // namespace

HostStallProbe::HostStallProbe(double t0_s, double min_gap_s) : t0_s_(t0_s), min_gap_s_(min_gap_s) {
  threads_.emplace_back([this] { sleep_probe(); });
  threads_.emplace_back([this] { steal_probe(); });
}

HostStallProbe::~HostStallProbe() { stop(); }

void HostStallProbe::stop() {
  stop_ = true;
  for (auto& t : threads_)
    if (t.joinable()) t.join();
}

void HostStallProbe::record(int cpu, const char* kind, double from_s, double to_s, double lost_s) {
  std::lock_guard<std::mutex> lock(mutex_);
  stalls_.push_back({{"cpu", cpu}, {"kind", kind}, {"from_s", from_s - t0_s_}, {"to_s", to_s - t0_s_},
                     {"ms", lost_s * 1e3}});
}

void HostStallProbe::sleep_probe() {
  const timespec one_ms{0, 1'000'000};
  while (!stop_) {
    const double before = now_s();
    nanosleep(&one_ms, nullptr);
    const double after = now_s();
    if (after - before - 1e-3 > min_gap_s_) record(sched_getcpu(), "late wake-up", before, after, after - before - 1e-3);
  }
}

void HostStallProbe::steal_probe() {
  std::vector<double> last = steal_s();
  double last_t = now_s();
  const timespec tenth{0, 100'000'000};
  while (!stop_) {
    nanosleep(&tenth, nullptr);
    const std::vector<double> now = steal_s();
    const double t = now_s();
    for (std::size_t cpu = 0; cpu < now.size() && cpu < last.size(); ++cpu)
      if (now[cpu] - last[cpu] >= min_gap_s_) record(static_cast<int>(cpu), "steal", last_t, t, now[cpu] - last[cpu]);
    last = now;
    last_t = t;
  }
}

nlohmann::json HostStallProbe::stalls() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return stalls_;
}

}  // namespace gondola::soak

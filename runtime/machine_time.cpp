#include "runtime/machine_time.hpp"

#include <sys/resource.h>

#include <fstream>
#include <sstream>

namespace gondola {

std::map<std::string, CpuTimes> read_cpu_times() {
  std::map<std::string, CpuTimes> out;
  std::ifstream in("/proc/stat");
  std::string line;
  while (std::getline(in, line)) {
    if (line.rfind("cpu", 0) != 0) break;  // the cpu lines come first
    std::istringstream words(line);
    std::string name;
    uint64_t user = 0, nice = 0, system = 0, idle = 0, iowait = 0, irq = 0, softirq = 0, steal = 0;
    words >> name >> user >> nice >> system >> idle >> iowait >> irq >> softirq >> steal;
    // guest time is already counted in user
    out[name] = {user + nice + system + idle + iowait + irq + softirq + steal, steal, irq, softirq};
  }
  return out;
}

std::map<std::string, CpuShare> cpu_shares(const std::map<std::string, CpuTimes>& from,
                                           const std::map<std::string, CpuTimes>& to) {
  std::map<std::string, CpuShare> out;
  for (const auto& [name, b] : to) {
    auto it = from.find(name);
    if (it == from.end()) continue;
    const CpuTimes& a = it->second;
    const double total = static_cast<double>(b.total - a.total);
    if (total <= 0) continue;
    auto pct = [total](uint64_t x, uint64_t y) { return 100.0 * static_cast<double>(y - x) / total; };
    out[name] = {pct(a.steal, b.steal), pct(a.irq, b.irq), pct(a.softirq, b.softirq)};
  }
  return out;
}

ThreadCounters own_thread_counters() {
  rusage u{};
  getrusage(RUSAGE_THREAD, &u);
  return {static_cast<uint64_t>(u.ru_minflt), static_cast<uint64_t>(u.ru_majflt), static_cast<uint64_t>(u.ru_nvcsw),
          static_cast<uint64_t>(u.ru_nivcsw)};
}

std::optional<ThreadCounters> thread_counters(int tid) {
  const std::string dir = "/proc/self/task/" + std::to_string(tid);
  std::ifstream stat(dir + "/stat");
  std::string text;
  if (!std::getline(stat, text)) return std::nullopt;
  // Fields after the command name (which may hold spaces) in parentheses: state is field 3.
  const auto close = text.rfind(')');
  if (close == std::string::npos) return std::nullopt;
  std::istringstream fields(text.substr(close + 2));
  std::string skip;
  ThreadCounters c;
  uint64_t cminflt = 0;
  fields >> skip >> skip >> skip >> skip >> skip >> skip >> skip;  // state .. flags (fields 3-9)
  fields >> c.minor_faults >> cminflt >> c.major_faults;            // fields 10, 11, 12
  std::ifstream status(dir + "/status");
  std::string line;
  while (std::getline(status, line)) {
    std::istringstream kv(line);
    std::string key;
    kv >> key;
    if (key == "voluntary_ctxt_switches:") kv >> c.voluntary_switches;
    if (key == "nonvoluntary_ctxt_switches:") kv >> c.involuntary_switches;
  }
  return c;
}

ThreadCounters operator-(const ThreadCounters& a, const ThreadCounters& b) {
  return {a.minor_faults - b.minor_faults, a.major_faults - b.major_faults, a.voluntary_switches - b.voluntary_switches,
          a.involuntary_switches - b.involuntary_switches};
}

}  // namespace gondola

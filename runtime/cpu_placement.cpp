#include "runtime/cpu_placement.hpp"

#include <pthread.h>
#include <sched.h>

#include <cstring>

namespace gondola {

std::set<int> reserved_cpus(const DeploymentSpec& spec, const std::string& process) {
  const ProcessSpec* self = process.empty() ? nullptr : spec.find_process(process);
  std::set<int> out;
  for (const auto& p : spec.processes) {
    const bool same_host = !self || self->host.empty() || p.host.empty() || p.host == self->host;
    if (!same_host) continue;
    for (const auto& t : p.tasks)
      if (t.priority > 0 && t.cpu >= 0) out.insert(t.cpu);
  }
  return out;
}

namespace {

std::set<int> current_cpus() {
  cpu_set_t set;
  CPU_ZERO(&set);
  std::set<int> out;
  if (pthread_getaffinity_np(pthread_self(), sizeof set, &set) != 0) return out;
  for (int c = 0; c < CPU_SETSIZE; ++c)
    if (CPU_ISSET(c, &set)) out.insert(c);
  return out;
}

}  // namespace

CpuPlacement keep_off(const std::set<int>& reserved) {
  CpuPlacement p;
  p.allowed = current_cpus();
  if (reserved.empty()) return p;
  std::set<int> allowed;
  for (int c : p.allowed)
    if (!reserved.count(c)) allowed.insert(c);
  if (allowed.empty()) {
    p.note = "every CPU of this process is reserved for a real-time task; other threads share them";
    return p;
  }
  if (allowed == p.allowed) return p;
  cpu_set_t set;
  CPU_ZERO(&set);
  for (int c : allowed) CPU_SET(c, &set);
  if (int e = pthread_setaffinity_np(pthread_self(), sizeof set, &set); e != 0) {
    p.note = std::string("cannot keep threads off the real-time CPUs: ") + std::strerror(e);
    return p;
  }
  p.allowed = std::move(allowed);
  return p;
}

}  // namespace gondola

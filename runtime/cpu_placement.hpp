#pragma once
// Keeping a host's real-time CPUs for their real-time tasks. A task pinned to a CPU with a
// real-time priority owns that CPU: every other thread of every process of the deployment on the
// same host (DDS threads, the bridge, 120 Hz tasks without a CPU, consoles, the launcher) is kept
// off it. On a kernel without PREEMPT_RT a normal thread inside a system call cannot be preempted
// until it returns, so sharing the CPU delays the real-time task's wake-up by that long.
//
// Threads inherit their creator's CPU set, so a process calls keep_off() once, before it creates
// any thread; a real-time task then pins itself to its own CPU.
#include <set>
#include <string>

#include "runtime/deployment.hpp"

namespace gondola {

// CPUs pinned by a real-time task (priority > 0, cpu >= 0) of any process on the host of
// `process` (processes without a host= count as on every host). `process` empty: all of them.
std::set<int> reserved_cpus(const DeploymentSpec& spec, const std::string& process);

struct CpuPlacement {
  std::set<int> allowed;  // the calling thread's CPUs afterwards
  std::string note;       // why nothing was changed, "" when the CPUs were kept off
};

// Restricts the calling thread (and every thread it creates from now on) to the online CPUs
// outside `reserved`. Changes nothing when that would leave no CPU, or when not permitted.
CpuPlacement keep_off(const std::set<int>& reserved);

}  // namespace gondola

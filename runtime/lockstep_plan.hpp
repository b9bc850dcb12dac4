#pragma once
// What the lockstep of processes on simulated time (gondola launch --sim-time; runtime/dds/lockstep.hpp)
// needs to know of a deployment, from the deployment alone, so every process computes the same:
// which outputs are read in another process (numbered in file order: the link index in a frame),
// who reads them at what rate and latency, and how far each process may run ahead of the others.
#include <cstdint>
#include <map>
#include <string>
#include <vector>

#include "runtime/deployment.hpp"

namespace gondola {

struct LockstepReader {
  std::string process;  // where the reading input is
  Rate rate;            // of the reading input's task
  int64_t latency_ns = 0;
};

struct LockstepLinkPlan {
  uint16_t index = 0;       // the same in every process
  PortRef output;           // the writer
  std::string from_process;
  std::vector<LockstepReader> readers;  // one per input it feeds in another process
  std::vector<std::pair<PortRef, int64_t>> local_inputs;  // in the process planned for: input, latency
};

struct LockstepPlan {
  std::vector<std::string> peers;               // every other process of the deployment
  std::vector<LockstepLinkPlan> out;            // this process's outputs read elsewhere
  std::vector<LockstepLinkPlan> in;             // other processes' outputs read here
  // For each process writing to this one: the least latency of its links here. This process may
  // run every release before (how far that process has run + this).
  std::map<std::string, int64_t> lookahead_ns;
  uint16_t link_count = 0;                      // links of the whole deployment
};

LockstepPlan lockstep_plan(const DeploymentSpec& spec, const std::string& process);

// Refuses, naming the connections, processes feeding each other around a loop whose links all
// have latency 0: each would wait for the other forever. Throws DeploymentError.
void check_lockstep(const DeploymentSpec& spec);

}  // namespace gondola

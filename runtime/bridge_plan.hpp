#pragma once
// Which DDS topics a process's bridge writes and reads, from its assembly alone: the one list
// that both the bridge (runtime/dds/bridge.cpp) and the security permissions of that process
// (gondola security init) are made from, so what a process may publish is what it publishes.
#include <array>
#include <cstdint>
#include <string>
#include <vector>

namespace gondola {

class Assembly;
class PortBase;

struct PlannedEndpoint {
  std::string topic;
  bool outgoing = false;        // written by this process (else read)
  PortBase* port = nullptr;     // the output written, or the input fed
  int64_t min_interval_ns = 0;  // telemetry taps: at most one sample in this interval
  bool external = false;        // an input fed by the ground (a command queue), not by the graph
};

// Ports of the assembly's components, in the order the bridge creates them: connections crossing
// to another process, telemetry taps, command queues (for the ground) and outputs delivering every
// sample (acknowledgements). A topic may appear more than once (one output feeding several inputs).
std::vector<PlannedEndpoint> bridge_plan(const Assembly& assembly);

// The system's own topics every process's bridge writes, and those it reads (parameter commands;
// the health topics, which a process with a console listens to).
inline const std::string kHeartbeatTopic = "gondola/heartbeat";
inline const std::string kTimingTopic = "gondola/timing";
inline const std::string kEventsTopic = "gondola/events";
inline const std::string kParameterSetTopic = "gondola/parameter_set";
inline const std::string kParameterAckTopic = "gondola/parameter_ack";
inline const std::string kLinksTopic = "gondola/links";
inline const std::array<std::string, 5> kSystemTopicsWritten = {kHeartbeatTopic, kTimingTopic, kEventsTopic,
                                                                  kParameterAckTopic, kLinksTopic};
inline const std::array<std::string, 4> kSystemTopicsRead = {kParameterSetTopic, kHeartbeatTopic, kTimingTopic,
                                                               kLinksTopic};

}  // namespace gondola

#pragma once
// The topics the ground station reads (ground/README.md): telemetry taps and health, never the
// flight links between processes (a reader there makes the flight writer send one more copy).
#include <string>

namespace gondola::ground {

inline bool ground_reads(const std::string& topic) {
  if (topic.rfind("tlm/", 0) == 0) return true;
  if (topic == "gondola/heartbeat" || topic == "gondola/timing" || topic == "gondola/links" ||
      topic == "gondola/events" || topic == "gondola/parameter_ack")
    return true;
  return topic.size() > 4 && topic.compare(topic.size() - 4, 4, "/ack") == 0 && topic.rfind("cmd/", 0) != 0;
}

}  // namespace gondola::ground

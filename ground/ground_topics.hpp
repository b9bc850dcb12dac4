#pragma once
// The topics the ground station reads (README.md, "Which topics the ground reads"), in one place
// for `gondola record` and `gondola ground`.
#include <string>
#include <string_view>

namespace gondola::ground {

// True for tlm/*, gondola/heartbeat, gondola/timing, gondola/links, gondola/events,
// gondola/parameter_ack and */ack. Never a flight link between processes: a reader there would
// make its writer send one more copy of every sample.
inline bool ground_reads(const std::string& topic) {
  const std::string_view t = topic;
  if (t.starts_with("tlm/")) return true;
  if (t == "gondola/heartbeat" || t == "gondola/timing" || t == "gondola/links" || t == "gondola/events" ||
      t == "gondola/parameter_ack")
    return true;
  return t.size() > 4 && t.ends_with("/ack");
}

}  // namespace gondola::ground

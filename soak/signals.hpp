#pragma once
// What the soak watches in the shipped closed loop, and what it counts as an actuator's safe
// state (docs/safe-states.md): the topics each watcher subscribes to, and for each safe state the
// field that shows it and the process whose loss must trigger it.
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "soak/watch.hpp"

namespace gondola::soak {

struct SafeSignal {
  std::string name;        // "az: 0 deg/s"
  std::string topic;       // where it shows
  std::string field;
  std::vector<int> safe_values;  // the field's values that mean "in the safe state"
  std::string component;   // whose output it is (the process holding it writes the topic)
  std::string triggered_by;  // the component whose loss (its process killed, stopped or cut off) triggers it
};

const std::vector<SafeSignal>& safe_signals();

inline constexpr const char* kHeartbeatTopic = "gondola/heartbeat";
inline constexpr const char* kEventsTopic = "gondola/events";
inline constexpr const char* kLinksTopic = "gondola/links";
// The components of the shipped closed loop the soak reads besides the safe signals' (their
// names in deploy/soak.xml and sim-distributed.xml), and their topics.
inline constexpr const char* kScorer = "scorer";  // ClosedLoopScorer: the az rate error
inline constexpr const char* kModes = "modes";    // ObservingModes: the mode
inline constexpr const char* kScoreTopic = "scorer/score";
inline constexpr const char* kModeStatusTopic = "modes/status";
// A process is lost to a watcher when its heartbeats (4 Hz) stop for this long.
inline constexpr double kHeartbeatLostS = 0.8;

// Every topic a soak watcher subscribes to: the safe signals', heartbeats, events, link counts,
// the score and the mode.
std::vector<WatchedTopic> watched_topics();

}  // namespace gondola::soak

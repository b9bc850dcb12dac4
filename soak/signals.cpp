#include "soak/signals.hpp"

namespace gondola::soak {

const std::vector<SafeSignal>& safe_signals() {
  static const std::vector<SafeSignal> list = {
      // The ACS without its rate request asks the wheel loop for 0 deg/s (request_status 2: stale).
      {"az: rate request lost, 0 deg/s", "az/telemetry", "request_status", {1, 2, 3}, "az", "modes"},
      // The flight computer without the ACS's wheel state: pivot DAC 0 (fault 2: stale input).
      {"pivot: inputs lost, DAC 0", "tlm/pivot/telemetry", "fault", {1, 2, 3, 4}, "pivot", "az"},
      // ... and without encoders: elevation pulses 0, brakes on, power off (state 7).
      {"el: encoders lost, stopped and braked", "el/status", "state", {7, 8}, "el", "plant"},
  };
  return list;
}

std::vector<WatchedTopic> watched_topics() {
  const auto topic = [](std::string name, std::vector<std::string> keys, std::vector<std::string> fields, double stale_s) {
    WatchedTopic w;
    w.topic = std::move(name);
    w.key_fields = std::move(keys);
    w.fields = std::move(fields);
    w.stale_after_s = stale_s;
    return w;
  };
  std::vector<WatchedTopic> topics;
  for (const SafeSignal& s : safe_signals()) topics.push_back(topic(s.topic, {}, {s.field}, 0.3));
  topics.push_back(topic(kHeartbeatTopic, {"process_name"}, {"pid", "components_safe", "components_fault"}, kHeartbeatLostS));
  WatchedTopic events = topic(kEventsTopic, {"component_name"}, {"severity", "key", "text", "count"}, 0);
  events.every_sample = true;
  events.min_severity_field = "severity";
  topics.push_back(events);
  topics.push_back(topic(kLinksTopic, {"process_name", "topic", "direction"}, {"reliable", "lost"}, 0));
  WatchedTopic score = topic(kScoreTopic, {}, {"rate_err_rms_dps", "scored_frames", "mode", "az_deg", "rate_request_dps", "rate_measured_dps", "rw_speed_dps"},
                               3.0);  // 1 Hz
  score.on_change = false;
  score.every_s = 0.5;
  topics.push_back(score);
  topics.push_back(topic(kModeStatusTopic, {}, {"mode"}, 0.3));
  return topics;
}

}  // namespace gondola::soak

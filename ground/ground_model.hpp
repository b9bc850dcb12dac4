#pragma once
// What the ground knows of a gondola: per topic its latest sample and age, and whether it is
// stale (older than its own rhythm says it should be); per process its heartbeat (lost when it
// stops), per task its timing, per DDS link its counts; per limited channel its level, and the
// alarms those levels raised, latched until an operator acknowledges them; the event log.
// Fed by the telemetry feed's samples; time is given, never read, so tests drive it.
#include <cstdint>
#include <deque>
#include <map>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "ground/limits.hpp"
#include "runtime/dds/telemetry_feed.hpp"

namespace gondola::ground {

// A topic is stale once its latest sample is older than this many of its measured periods...
inline constexpr double kStalePeriods = 3.0;
// ...and never sooner than this (a 120 Hz topic delivered in bursts by a busy host is not dead).
inline constexpr double kStaleFloorS = 0.5;
// A process is lost after this long without a heartbeat (they come at 4 Hz: four missed).
inline constexpr double kHeartbeatLostS = 1.0;

struct TopicState {
  const dds::TopicLayout* layout = nullptr;
  bool event_like = false;  // reliable topics (events, acknowledgements) have no rhythm, never go stale
  uint64_t count = 0;
  int64_t first_ns = 0, last_ns = 0;
  double last_utc_s = 0;
  double period_s = 0;  // smoothed interval between samples
  std::vector<double> numbers;
  std::vector<std::string> texts;
};

struct ProcessState {
  long pid = 0;
  std::string participant;  // the DDS participant its heartbeats come from (itself, or a replay)
  int restarts = 0;  // a new pid under the same name
  int64_t last_ns = 0;
  double uptime_s = 0;
  bool realtime = false;
  unsigned fault = 0, safe = 0;
  bool lost = false;
};

// An earlier incarnation of a process (its pid heartbeats no more: a new pid took its name, as
// when the launcher restarts it within a second, faster than its heartbeats would be missed).
// Shown as lost for kEndedShownS, so a crash the operator did not see is still on the page.
struct EndedProcess {
  std::string name;
  long pid = 0;
  double uptime_s = 0;
  int64_t last_ns = 0;  // its last heartbeat
};
inline constexpr double kEndedShownS = 60.0;

struct TaskState {
  double rate_hz = 0, lateness_p99_us = 0, exec_p99_us = 0;
  uint64_t slips = 0;
  int64_t last_ns = 0;
};

struct LinkState {
  uint64_t samples = 0, lost = 0;
  int64_t last_ns = 0;
};

struct ChannelState {
  Limit limit;
  Level level = Level::ok;
  double value = 0;
  bool seen = false;
};

struct Alarm {
  uint64_t id = 0;
  std::string channel;  // a limited channel, or "process:NAME" for a lost process
  Level level = Level::ok;
  double value = 0;
  double raised_utc_s = 0;
  bool active = true;
  bool acknowledged = false;
};

struct EventEntry {
  double utc_s = 0;
  std::string process, component, key, text;
  int severity = 0;
  uint64_t count = 0;
};

class GroundModel {
 public:
  explicit GroundModel(std::map<std::string, Limit> limits = {});

  // One sample from the feed, taken at sample.arrival_ns.
  void add(const dds::FlatSample& sample);
  // Ages, staleness, lost processes and their alarms as of `now_ns` (CLOCK_MONOTONIC);
  // `discovered` is the feed's process list (a process discovery dropped is lost at once).
  void refresh(int64_t now_ns, double now_utc_s, const std::vector<std::string>& discovered);

  // False if no alarm has that id.
  bool acknowledge(uint64_t id);
  void acknowledge_all();

  const std::map<std::string, TopicState>& topics() const { return topics_; }
  const std::map<std::string, ProcessState>& processes() const { return processes_; }
  const std::vector<EndedProcess>& ended_processes() const { return ended_; }
  // Counts changes of any process's state or of the alarms: the server pushes a status at once.
  uint64_t changes() const { return changes_; }
  const std::vector<Alarm>& alarms() const { return alarms_; }
  const std::map<std::string, ChannelState>& channels() const { return channels_; }
  bool stale(const TopicState& t, int64_t now_ns) const;
  // The latest value of "topic:member", if it came.
  bool latest(const std::string& channel, double& value) const;
  // Events since the previous call (the server sends each once).
  std::vector<EventEntry> take_events();
  // The latest kEventHistory events handed out, oldest first: what a page opened later is shown.
  const std::deque<EventEntry>& event_history() const { return event_history_; }
  static constexpr std::size_t kEventHistory = 500;

  // The dashboard protocol's objects (ground/README.md).
  nlohmann::json status_json(int64_t now_ns, double now_utc_s) const;
  nlohmann::json limits_json() const;

 private:
  void add_health(const std::string& topic, const dds::FlatSample& s);
  void check_limits(const std::string& topic, const dds::FlatSample& s, double utc_s);
  void raise(const std::string& channel, Level level, double value, double utc_s);
  void clear(const std::string& channel);

  std::map<std::string, TopicState> topics_;
  std::map<std::string, ProcessState> processes_;
  std::vector<EndedProcess> ended_;
  uint64_t changes_ = 0;
  std::map<std::string, TaskState> tasks_;  // "process/task"
  std::map<std::string, LinkState> links_;  // "process topic direction"
  std::map<std::string, ChannelState> channels_;
  std::map<std::string, std::vector<std::pair<std::size_t, std::string>>> limited_members_;  // topic -> (index, channel)
  std::vector<Alarm> alarms_;
  std::deque<EventEntry> new_events_, event_history_;
  uint64_t next_alarm_id_ = 1;
};

}  // namespace gondola::ground

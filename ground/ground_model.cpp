#include "ground/ground_model.hpp"

#include <algorithm>
#include <cmath>

namespace gondola::ground {

namespace {
constexpr double kPeriodSmoothing = 0.05;  // weight of the newest interval
// Samples closer than this are one burst (a health topic's instances, all sent at once each
// second): the rhythm is the bursts'. Faster topics have the stale floor anyway.
constexpr double kBurstS = 0.02;

double number_of(const dds::FlatSample& s, const std::string& member) {
  const auto& names = s.layout->numbers;
  const auto it = std::find(names.begin(), names.end(), member);
  return it == names.end() ? 0.0 : s.numbers[static_cast<std::size_t>(it - names.begin())];
}

std::string text_of(const dds::FlatSample& s, const std::string& member) {
  const auto& names = s.layout->texts;
  const auto it = std::find(names.begin(), names.end(), member);
  return it == names.end() ? std::string() : s.texts[static_cast<std::size_t>(it - names.begin())];
}

double seconds(int64_t ns) { return static_cast<double>(ns) * 1e-9; }

// JSON has no NaN or infinity; the page shows them as text.
nlohmann::json number_json(double v) {
  if (std::isfinite(v)) return v;
  return std::isnan(v) ? "nan" : (v > 0 ? "inf" : "-inf");
}
}  // namespace

GroundModel::GroundModel(std::map<std::string, Limit> limits) {
  for (auto& [channel, limit] : limits) channels_[channel].limit = std::move(limit);
}

void GroundModel::add(const dds::FlatSample& s) {
  const std::string& topic = s.layout->topic;
  auto [it, fresh] = topics_.try_emplace(topic);
  TopicState& t = it->second;
  if (fresh) {
    t.layout = s.layout;
    t.event_like = s.layout->reliable;
    t.first_ns = s.arrival_ns;
    auto& members = limited_members_[topic];
    for (std::size_t i = 0; i < s.layout->numbers.size(); ++i) {
      const std::string channel = topic + ":" + s.layout->numbers[i];
      if (channels_.count(channel)) members.emplace_back(i, channel);
    }
  } else if (const double interval = seconds(s.arrival_ns - t.last_ns); interval >= kBurstS) {
    t.period_s = t.period_s == 0 ? interval : t.period_s + kPeriodSmoothing * (interval - t.period_s);
  }
  ++t.count;
  t.last_ns = s.arrival_ns;
  t.last_utc_s = seconds(s.arrival_utc_ns);
  t.numbers = s.numbers;
  t.texts = s.texts;
  add_health(topic, s);
  check_limits(topic, s, t.last_utc_s);
}

void GroundModel::add_health(const std::string& topic, const dds::FlatSample& s) {
  if (topic == "gondola/heartbeat") {
    const std::string name = text_of(s, "process_name");
    const long pid = static_cast<long>(number_of(s, "pid"));
    // A heartbeat of an incarnation already replaced, delivered late, is not a second restart.
    for (const EndedProcess& e : ended_)
      if (e.name == name && e.pid == pid) return;
    ProcessState& p = processes_[name];
    if (p.pid != 0 && pid != p.pid) {
      ++p.restarts;
      ++changes_;
      ended_.push_back({name, p.pid, p.uptime_s, p.last_ns});
      // Its death was not seen as missed heartbeats (the restart came sooner): an alarm all the same.
      if (!p.lost) raise("process:" + name, Level::red, seconds(s.arrival_ns - p.last_ns), seconds(s.arrival_utc_ns));
    }
    p.pid = pid;
    p.participant = s.writer_process;
    p.last_ns = s.arrival_ns;
    p.uptime_s = number_of(s, "uptime_s");
    p.realtime = number_of(s, "realtime") != 0;
    p.fault = static_cast<unsigned>(number_of(s, "components_fault"));
    p.safe = static_cast<unsigned>(number_of(s, "components_safe"));
  } else if (topic == "gondola/timing") {
    TaskState& task = tasks_[text_of(s, "process_name") + "/" + text_of(s, "task_name")];
    task.rate_hz = number_of(s, "rate_hz");
    task.lateness_p99_us = number_of(s, "lateness_p99_us");
    task.exec_p99_us = number_of(s, "exec_p99_us");
    task.slips = static_cast<uint64_t>(number_of(s, "slips"));
    task.last_ns = s.arrival_ns;
  } else if (topic == "gondola/links") {
    const int direction = static_cast<int>(number_of(s, "direction"));
    LinkState& link = links_[text_of(s, "process_name") + " " + text_of(s, "topic") + " " + std::to_string(direction)];
    link.samples = static_cast<uint64_t>(number_of(s, "samples"));
    link.lost = static_cast<uint64_t>(number_of(s, "lost"));
    link.last_ns = s.arrival_ns;
  } else if (topic == "gondola/events") {
    EventEntry e;
    e.utc_s = seconds(s.arrival_utc_ns);
    e.process = s.writer_process;
    e.component = text_of(s, "component_name");
    e.key = text_of(s, "key");
    e.text = text_of(s, "text");
    e.severity = static_cast<int>(number_of(s, "severity"));
    e.count = static_cast<uint64_t>(number_of(s, "count"));
    new_events_.push_back(std::move(e));
    // An operator who never opens the page should not make the ground grow without bound.
    if (new_events_.size() > 10000) new_events_.pop_front();
  }
}

void GroundModel::check_limits(const std::string& topic, const dds::FlatSample& s, double utc_s) {
  for (const auto& [index, channel] : limited_members_[topic]) {
    ChannelState& c = channels_[channel];
    c.value = s.numbers[index];
    c.seen = true;
    const Level was = c.level;
    c.level = c.limit.level(c.value, was);
    if (c.level > was) raise(channel, c.level, c.value, utc_s);
    if (c.level == Level::ok && was != Level::ok) clear(channel);
  }
}

void GroundModel::raise(const std::string& channel, Level level, double value, double utc_s) {
  // A channel climbing from yellow to red keeps one alarm, now red and to be acknowledged again.
  for (Alarm& a : alarms_)
    if (a.channel == channel && a.active) {
      a.level = level;
      a.value = value;
      a.acknowledged = false;
      return;
    }
  alarms_.push_back(Alarm{next_alarm_id_++, channel, level, value, utc_s, true, false});
  ++changes_;
}

void GroundModel::clear(const std::string& channel) {
  for (Alarm& a : alarms_)
    if (a.channel == channel) a.active = false;
  // Latched: an alarm leaves the list only once it is both over and acknowledged.
  std::erase_if(alarms_, [](const Alarm& a) { return !a.active && a.acknowledged; });
}

bool GroundModel::acknowledge(uint64_t id) {
  for (Alarm& a : alarms_)
    if (a.id == id) {
      a.acknowledged = true;
      std::erase_if(alarms_, [](const Alarm& x) { return !x.active && x.acknowledged; });
      return true;
    }
  return false;
}

void GroundModel::acknowledge_all() {
  for (Alarm& a : alarms_) a.acknowledged = true;
  std::erase_if(alarms_, [](const Alarm& x) { return !x.active && x.acknowledged; });
}

bool GroundModel::stale(const TopicState& t, int64_t now_ns) const {
  if (t.event_like) return false;
  const double limit_s = std::max(kStaleFloorS, kStalePeriods * t.period_s);
  return seconds(now_ns - t.last_ns) > limit_s;
}

void GroundModel::refresh(int64_t now_ns, double now_utc_s, const std::vector<std::string>& discovered) {
  for (auto& [name, p] : processes_) {
    // Discovery speaks for the participant that sends the heartbeats: the process itself, or a
    // replay of its archive (whose heartbeats name processes that are not on the domain).
    const std::string& sender = p.participant.empty() ? name : p.participant;
    const bool gone = std::find(discovered.begin(), discovered.end(), sender) == discovered.end();
    const bool lost = gone || seconds(now_ns - p.last_ns) > kHeartbeatLostS;
    if (lost && !p.lost) raise("process:" + name, Level::red, seconds(now_ns - p.last_ns), now_utc_s);
    if (!lost && p.lost) clear("process:" + name);
    if (lost != p.lost) ++changes_;
    p.lost = lost;
  }
  std::erase_if(ended_, [&](const EndedProcess& e) { return seconds(now_ns - e.last_ns) > kEndedShownS; });
}

bool GroundModel::latest(const std::string& channel, double& value) const {
  const auto colon = channel.rfind(':');
  if (colon == std::string::npos) return false;
  const auto t = topics_.find(channel.substr(0, colon));
  if (t == topics_.end()) return false;
  const auto& names = t->second.layout->numbers;
  const auto it = std::find(names.begin(), names.end(), channel.substr(colon + 1));
  if (it == names.end()) return false;
  value = t->second.numbers[static_cast<std::size_t>(it - names.begin())];
  return true;
}

std::vector<EventEntry> GroundModel::take_events() {
  std::vector<EventEntry> out(new_events_.begin(), new_events_.end());
  new_events_.clear();
  for (const EventEntry& e : out) {
    event_history_.push_back(e);
    if (event_history_.size() > kEventHistory) event_history_.pop_front();
  }
  return out;
}

nlohmann::json GroundModel::status_json(int64_t now_ns, double now_utc_s) const {
  using nlohmann::json;
  json topics = json::array();
  for (const auto& [name, t] : topics_) {
    const double age = seconds(now_ns - t.last_ns);
    const double span = seconds(t.last_ns - t.first_ns);
    topics.push_back({{"topic", name}, {"age_s", age}, {"period_s", t.period_s}, {"stale", stale(t, now_ns)},
                      {"rate_hz", span > 0 ? static_cast<double>(t.count - 1) / span : 0.0}, {"count", t.count}});
  }
  json processes = json::array();
  for (const auto& [name, p] : processes_)
    processes.push_back({{"name", name}, {"pid", p.pid}, {"heartbeat_age_s", seconds(now_ns - p.last_ns)},
                         {"lost", p.lost}, {"realtime", p.realtime}, {"restarts", p.restarts},
                         {"uptime_s", p.uptime_s}, {"fault", p.fault}, {"safe", p.safe}, {"ended", false}});
  for (const EndedProcess& e : ended_)
    processes.push_back({{"name", e.name}, {"pid", e.pid}, {"heartbeat_age_s", seconds(now_ns - e.last_ns)},
                         {"lost", true}, {"uptime_s", e.uptime_s}, {"ended", true}});
  // Health topics come once a second: stale after three.
  const auto health_stale = [&](int64_t last_ns) { return seconds(now_ns - last_ns) > 3.0; };
  json tasks = json::array();
  for (const auto& [key, t] : tasks_) {
    const auto slash = key.find('/');
    tasks.push_back({{"process", key.substr(0, slash)}, {"task", key.substr(slash + 1)}, {"rate_hz", t.rate_hz},
                     {"lateness_p99_us", t.lateness_p99_us}, {"exec_p99_us", t.exec_p99_us}, {"slips", t.slips},
                     {"age_s", seconds(now_ns - t.last_ns)}, {"stale", health_stale(t.last_ns)}});
  }
  json links = json::array();
  for (const auto& [key, l] : links_) {
    const auto a = key.find(' '), b = key.rfind(' ');
    links.push_back({{"process", key.substr(0, a)}, {"topic", key.substr(a + 1, b - a - 1)},
                     {"direction", key.substr(b + 1) == "0" ? "out" : "in"}, {"samples", l.samples},
                     {"lost", l.lost}, {"age_s", seconds(now_ns - l.last_ns)}, {"stale", health_stale(l.last_ns)}});
  }
  json channels = json::array();
  for (const auto& [name, c] : channels_) {
    const auto colon = name.rfind(':');
    const auto t = topics_.find(name.substr(0, colon));
    const bool is_stale = t == topics_.end() || stale(t->second, now_ns);
    channels.push_back({{"channel", name}, {"value", c.seen ? number_json(c.value) : json()},
                        {"age_s", t == topics_.end() ? json() : json(seconds(now_ns - t->second.last_ns))},
                        {"stale", is_stale}, {"level", is_stale ? "stale" : level_name(c.level)}});
  }
  json alarms = json::array();
  for (const Alarm& a : alarms_)
    alarms.push_back({{"id", a.id}, {"channel", a.channel}, {"level", level_name(a.level)},
                      {"value", number_json(a.value)}, {"raised_t", a.raised_utc_s}, {"active", a.active},
                      {"acknowledged", a.acknowledged}});
  return {{"type", "status"}, {"t", now_utc_s},     {"topics", topics},    {"processes", processes},
          {"tasks", tasks},   {"links", links},     {"channels", channels}, {"alarms", alarms}};
}

nlohmann::json GroundModel::limits_json() const {
  using nlohmann::json;
  const auto opt = [](const std::optional<double>& v) { return v ? json(*v) : json(); };
  json out = json::array();
  for (const auto& [name, c] : channels_)
    out.push_back({{"channel", name}, {"yellow_low", opt(c.limit.yellow_low)}, {"yellow_high", opt(c.limit.yellow_high)},
                   {"red_low", opt(c.limit.red_low)}, {"red_high", opt(c.limit.red_high)},
                   {"hysteresis", c.limit.hysteresis}, {"unit", c.limit.unit}});
  return out;
}

}  // namespace gondola::ground

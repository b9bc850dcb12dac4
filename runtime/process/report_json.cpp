#include "runtime/process/report_json.hpp"

#include <unistd.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <stdexcept>
#include <thread>

#include "runtime/fixed_text.hpp"

namespace gondola::process {

nlohmann::json histogram_us(const Histogram& h) {
  auto us = [](int64_t ns) { return static_cast<double>(ns) / 1000.0; };
  return {{"p50", us(h.quantile(0.5))},    {"p90", us(h.quantile(0.9))}, {"p99", us(h.quantile(0.99))},
          {"p999", us(h.quantile(0.999))}, {"max", us(h.max())},        {"mean", h.mean() / 1000.0}};
}

nlohmann::json task_json(const Task& task, bool with_timing) {
  const TaskStats& s = task.stats();
  nlohmann::json j = {{"rate_hz", task.rate().hz()}, {"ticks", s.ticks.load()}, {"slips", s.slips.load()}};
  nlohmann::json names = nlohmann::json::array();
  for (auto* c : task.components()) names.push_back(c->name());
  j["components"] = names;
  if (with_timing) {
    j["realtime"] = s.realtime.load();
    j["priority"] = task.options().priority;
    j["cpu"] = task.options().cpu;
    j["lateness_us"] = histogram_us(s.lateness_ns);
    j["exec_us"] = histogram_us(s.exec_ns);
    nlohmann::json by_component = nlohmann::json::object();
    for (std::size_t i = 0; i < task.components().size(); ++i)
      by_component[task.components()[i]->name()] = histogram_us(task.component_exec_ns(i));
    j["exec_us_by_component"] = by_component;
    const uint64_t releases = s.ticks.load() + s.slips.load();
    j["slip_pct"] = releases ? 100.0 * static_cast<double>(s.slips.load()) / static_cast<double>(releases) : 0.0;
    j["longest_slip_releases"] = s.longest_slip.load();
    if (const auto c = s.thread_counters())
      j["thread"] = {{"page_faults", c->minor_faults + c->major_faults},
                     {"involuntary_switches", c->involuntary_switches},
                     {"voluntary_switches", c->voluntary_switches}};
  }
  return j;
}

namespace {

std::string first_line(const char* path) {
  std::ifstream in(path);
  std::string s;
  std::getline(in, s);
  return s;
}

std::string cpu_model() {
  std::ifstream in("/proc/cpuinfo");
  std::string line;
  while (std::getline(in, line))
    if (line.rfind("model name", 0) == 0) return line.substr(line.find(':') + 2);
  return "unknown";
}

}  // namespace

nlohmann::json machine_description() {
  char host[256] = {};
  gethostname(host, sizeof host - 1);
  return {{"host", host},
          {"cpu", cpu_model()},
          {"cpus", std::thread::hardware_concurrency()},
          {"kernel", first_line("/proc/sys/kernel/osrelease")}};
}

nlohmann::json machine_json(const std::map<std::string, CpuShare>& shares) {
  nlohmann::json j = nlohmann::json::object();
  for (const auto& [name, c] : shares)
    j[name] = {{"steal_pct", c.steal_pct}, {"irq_pct", c.irq_pct}, {"softirq_pct", c.softirq_pct}};
  return j;
}

std::string timing_note(const nlohmann::json& tasks, const nlohmann::json& machine) {
  std::string note;
  char line[400];
  for (const auto& [name, t] : tasks.items()) {
    if (!t.contains("slip_pct") || t["slips"].get<uint64_t>() == 0) continue;
    const double period_ms = 1e3 / t["rate_hz"].get<double>();
    int n = std::snprintf(line, sizeof line, "%s: %.2f %% of releases skipped (%llu; at most %llu in a row, %.1f ms)",
                          name.c_str(), t["slip_pct"].get<double>(), t["slips"].get<unsigned long long>(),
                          t["longest_slip_releases"].get<unsigned long long>(),
                          t["longest_slip_releases"].get<double>() * period_ms);
    if (t.contains("thread"))
      n += std::snprintf(line + n, sizeof line - n, "; its thread: %llu page faults, %llu preemptions",
                         t["thread"]["page_faults"].get<unsigned long long>(),
                         t["thread"]["involuntary_switches"].get<unsigned long long>());
    const std::string cpu = "cpu" + std::to_string(t.value("cpu", -1));
    if (machine.contains(cpu)) {
      const auto& c = machine[cpu];
      n += std::snprintf(line + n, sizeof line - n, "; %s: steal %.2f %%, irq %.2f %%, softirq %.2f %%", cpu.c_str(),
                         c["steal_pct"].get<double>(), c["irq_pct"].get<double>(), c["softirq_pct"].get<double>());
    }
    if (machine.contains("cpu"))
      std::snprintf(line + n, sizeof line - n, "; whole machine: steal %.2f %%", machine["cpu"]["steal_pct"].get<double>());
    if (!note.empty()) note += '\n';
    note += line;
  }
  return note;
}

namespace {
class JsonSink final : public MetricSink {
 public:
  explicit JsonSink(nlohmann::json& j) : j_(j) {}
  void metric(const std::string& name, double value) override { j_[name] = value; }

 private:
  nlohmann::json& j_;
};
}  // namespace

nlohmann::json component_metrics(const Component& component) {
  nlohmann::json j = nlohmann::json::object();
  JsonSink sink(j);
  component.report(sink);
  j["state"] = lifecycle_name(component.state());
  return j;
}

nlohmann::json event_json(const EventRecord& r) {
  return {{"t_s", static_cast<double>(r.time_ns) * 1e-9},
          {"component", std::string(text_of(r.component))},
          {"severity", severity_name(r.severity)},
          {"key", std::string(text_of(r.key))},
          {"count", r.count},
          {"text", std::string(text_of(r.text))}};
}

void print_event(const EventRecord& r) {
  if (r.severity < Severity::warning) return;
  std::fprintf(stderr, "[%10.3f s] %s %s: %s", static_cast<double>(r.time_ns) * 1e-9, severity_name(r.severity),
               std::string(text_of(r.component)).c_str(), std::string(text_of(r.text)).c_str());
  if (r.count > 1) std::fprintf(stderr, " (x%u)", r.count);
  std::fprintf(stderr, "\n");
}

std::size_t drain_events(const std::vector<Component*>& components, nlohmann::json& log, bool quiet) {
  std::size_t n = 0;
  EventRecord r;
  for (auto* c : components) {
    while (c->events().records().pop(r)) {
      ++n;
      log.push_back(event_json(r));
      if (!quiet) print_event(r);
    }
  }
  return n;
}

void write_json(const std::string& dir, const std::string& name, const nlohmann::json& j) {
  std::filesystem::create_directories(dir);
  const std::string path = (std::filesystem::path(dir) / name).string();
  std::ofstream out(path);
  if (!out) throw std::runtime_error("cannot write " + path);
  out << j.dump(2) << "\n";
}

}  // namespace gondola::process

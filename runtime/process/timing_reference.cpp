#include "runtime/process/timing_reference.hpp"

#include <cmath>
#include <cstdio>
#include <cstring>
#include <sstream>
#include <vector>

#include "runtime/process/report_json.hpp"
#include "runtime/machine_time.hpp"

namespace gondola::process {

namespace {

constexpr int kCyclictestHistogramUs = 2000;  // buckets of 1 us up to this; beyond, overflows

const TaskSpec* find_task(const DeploymentSpec& spec, const std::string& path, const ProcessSpec** process) {
  for (const auto& p : spec.processes)
    for (const auto& t : p.tasks)
      if (p.name + "/" + t.name == path) {
        *process = &p;
        return &t;
      }
  return nullptr;
}

std::string run_and_read(const std::string& command) {
  std::string out;
  if (FILE* f = popen((command + " 2>/dev/null").c_str(), "r")) {
    char buf[4096];
    while (std::size_t n = fread(buf, 1, sizeof buf, f)) out.append(buf, n);
    pclose(f);
  }
  return out;
}

double whole_machine_steal_pct(const std::map<std::string, CpuTimes>& before) {
  const auto shares = cpu_shares(before, read_cpu_times());
  auto it = shares.find("cpu");
  return it == shares.end() ? 0.0 : it->second.steal_pct;
}

}  // namespace

nlohmann::json parse_cyclictest_histogram(const std::string& text) {
  std::istringstream in(text);
  std::string line;
  std::vector<std::pair<long, long>> buckets;  // (latency µs, count)
  long total = 0, overflows = 0;
  double avg = -1, max = -1;
  auto value_after = [&line](const char* key, auto& into) {
    if (line.rfind(key, 0) == 0) into = std::stol(line.substr(std::strlen(key)));
  };
  while (std::getline(in, line)) {
    if (line.empty()) continue;
    if (line[0] == '#') {
      value_after("# Total:", total);
      value_after("# Histogram Overflows:", overflows);
      if (line.rfind("# Avg Latencies:", 0) == 0) avg = std::stod(line.substr(16));
      if (line.rfind("# Max Latencies:", 0) == 0) max = std::stod(line.substr(16));
      continue;
    }
    long us = 0, count = 0;
    if (std::sscanf(line.c_str(), "%ld %ld", &us, &count) == 2) buckets.emplace_back(us, count);
  }
  if (total <= 0 || avg < 0 || max < 0 || buckets.empty()) return nullptr;
  // The smallest latency with at least q of the samples at or below it (overflows lie above all).
  auto quantile = [&](double q) -> nlohmann::json {
    const double needed = q * static_cast<double>(total);
    long seen = 0;
    for (const auto& [us, count] : buckets) {
      seen += count;
      if (static_cast<double>(seen) >= needed) return us;
    }
    return nullptr;  // among the overflows: beyond the histogram
  };
  return {{"samples", total}, {"overflows", overflows}, {"avg_us", avg},     {"max_us", max},
          {"p50_us", quantile(0.5)}, {"p99_us", quantile(0.99)}, {"p999_us", quantile(0.999)}};
}

std::string fastest_realtime_task(const DeploymentSpec& spec, const std::string& host) {
  std::string best;
  double best_hz = 0;
  for (const auto& p : spec.processes) {
    if (!host.empty() && p.host != host) continue;
    for (const auto& t : p.tasks)
      if (t.priority > 0 && t.rate.hz() > best_hz) {
        best_hz = t.rate.hz();
        best = p.name + "/" + t.name;
      }
  }
  return best;
}

nlohmann::json measure_timing_reference(const DeploymentSpec& spec, const std::string& task_path, double seconds,
                                        const std::string& gondola_exe) {
  const ProcessSpec* process = nullptr;
  const TaskSpec* task = find_task(spec, task_path, &process);
  if (!task) return nullptr;
  nlohmann::json j = {{"task", task_path}, {"seconds", seconds}};
  char args[160];
  std::snprintf(args, sizeof args, " --rate %s --seconds %g --priority %d --cpu %d --json", task->rate.str().c_str(),
                seconds, task->priority, task->cpu);
  auto before = read_cpu_times();
  try {
    const auto probe = nlohmann::json::parse(run_and_read(gondola_exe + " bench timing" + args));
    const double releases = probe["ticks"].get<double>() + probe["slips"].get<double>();
    j["probe"] = {{"slip_pct", releases > 0 ? 100.0 * probe["slips"].get<double>() / releases : 0.0},
                  {"lateness_us", probe["lateness_us"]},
                  {"exec_us", probe["exec_us"]},
                  {"realtime", probe["realtime"]},
                  {"steal_pct", whole_machine_steal_pct(before)}};
  } catch (const std::exception& e) {
    j["probe"] = {{"error", std::string("the timing probe gave no result: ") + e.what()}};
  }
  if (task->cpu >= 0) {
    try {
      j["gaps"] = nlohmann::json::parse(
          run_and_read(gondola_exe + " bench gaps --cpu " + std::to_string(task->cpu) + " --seconds 2 --json"));
    } catch (const std::exception&) {
    }
  }
  before = read_cpu_times();
  const long interval_us = std::lround(1e6 / task->rate.hz());
  std::ostringstream cyclictest;
  cyclictest << "cyclictest -m -q -h " << kCyclictestHistogramUs << " -p " << task->priority << " -i " << interval_us
             << " -D " << seconds;
  if (task->cpu >= 0) cyclictest << " -a " << task->cpu;
  nlohmann::json c = parse_cyclictest_histogram(run_and_read(cyclictest.str()));
  if (c.is_object()) {
    c["command"] = cyclictest.str();
    c["steal_pct"] = whole_machine_steal_pct(before);
    j["cyclictest"] = c;
  } else {
    j["cyclictest"] = {{"error", "cyclictest did not run (Debian package rt-tests; needs root for -p)"}};
  }
  return j;
}

std::string compare_with_reference(const nlohmann::json& reference, const nlohmann::json& launch_report) {
  if (!reference.is_object()) return "";
  const std::string path = reference["task"];
  const std::string process = path.substr(0, path.find('/')), task = path.substr(path.find('/') + 1);
  char line[256];
  std::string out = "  timing of " + path + " against a bare task at its rate, priority and CPU, the same minute:\n";
  const auto& p = reference["probe"];
  if (p.contains("slip_pct")) {
    std::snprintf(line, sizeof line, "    probe      (%4.0f s before)  slips %6.3f %%  lateness p99 %6.1f us  steal %.2f %%\n",
                  reference["seconds"].get<double>(), p["slip_pct"].get<double>(),
                  p["lateness_us"]["p99"].get<double>(), p["steal_pct"].get<double>());
    out += line;
  }
  const auto& c = reference["cyclictest"];
  if (c.contains("avg_us")) {
    const double p99 = c["p99_us"].is_number() ? c["p99_us"].get<double>() : NAN;
    std::snprintf(line, sizeof line,
                  "    cyclictest (%4.0f s before)                 lateness p99 %6.1f us  steal %.2f %%  (avg %.0f, max %.0f us)\n",
                  reference["seconds"].get<double>(), p99, c["steal_pct"].get<double>(), c["avg_us"].get<double>(),
                  c["max_us"].get<double>());
    out += line;
  } else {
    out += "    cyclictest: " + c.value("error", std::string("?")) + "\n";
  }
  if (reference.contains("gaps")) {
    const auto& g = reference["gaps"];
    std::snprintf(line, sizeof line,
                  "    the machine took %.1f %% of CPU %d in gaps (p50 %.0f us, max %.0f us; most often %.1f ms apart), "
                  "steal or not\n",
                  g["taken_pct"].get<double>(), g["cpu"].get<int>(), g["gap_us"]["p50"].get<double>(),
                  g["gap_us"]["max"].get<double>(), g["most_common_spacing_ms"].get<double>());
    out += line;
  }
  const nlohmann::json* proc = nullptr;
  if (launch_report.contains("processes") && launch_report["processes"].contains(process))
    proc = &launch_report["processes"][process]["report"];
  if (proc && proc->is_object() && (*proc)["tasks"].contains(task)) {
    const auto& t = (*proc)["tasks"][task];
    const double steal = (*proc)["machine"].contains("cpu") ? (*proc)["machine"]["cpu"]["steal_pct"].get<double>() : 0;
    std::snprintf(line, sizeof line,
                  "    %-10s (%4.0f s)         slips %6.3f %%  lateness p99 %6.1f us  steal %.2f %%  exec p99.9 %.1f us",
                  path.c_str(), (*proc)["wall_time_s"].get<double>(), t["slip_pct"].get<double>(),
                  t["lateness_us"]["p99"].get<double>(), steal, t["exec_us"]["p999"].get<double>());
    out += line;
    if (p.contains("slip_pct") && p["slip_pct"].get<double>() > 0) {
      std::snprintf(line, sizeof line, "  (%.1fx the probe's slips)", t["slip_pct"].get<double>() / p["slip_pct"].get<double>());
      out += line;
    }
    out += "\n";
  }
  return out;
}

}  // namespace gondola::process

// Writes docs/performance.md from the measurements scripts/performance-report.sh leaves in one
// directory (every figure of one run, side by side, with the machine and the date). Nothing
// here measures: a missing or failed measurement is reported as such, never filled in.
//   performance_report DIR > docs/performance.md
#include <nlohmann/json.hpp>

#include <chrono>
#include <cstdio>
#include <ctime>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <sstream>
#include <string>
#include <thread>

namespace {

using nlohmann::json;
namespace fs = std::filesystem;

json read_json(const fs::path& file) {
  std::ifstream in(file);
  if (!in) return nullptr;
  try {
    return json::parse(in);
  } catch (const std::exception&) {
    return nullptr;
  }
}

// The value at a JSON pointer, or null when any part of the path is missing.
json at(const json& j, const char* pointer) {
  const json::json_pointer p(pointer);
  return j.is_object() && j.contains(p) ? j.at(p) : json();
}

std::string num(const json& v, int decimals = 2, const char* unit = "") {
  if (!v.is_number()) return "–";
  char text[64];
  std::snprintf(text, sizeof text, "%.*f%s", decimals, v.get<double>(), unit);
  return text;
}

std::string ratio(const json& a, const json& b, int decimals = 2) {
  if (!a.is_number() || !b.is_number() || b.get<double>() == 0.0) return "–";
  return num(a.get<double>() / b.get<double>(), decimals, "×");
}

std::string first_line(const char* file, const char* key = nullptr) {
  std::ifstream in(file);
  std::string line;
  while (std::getline(in, line)) {
    if (!key) return line;
    if (line.rfind(key, 0) == 0) {
      const auto colon = line.find(':');
      return colon == std::string::npos ? line : line.substr(line.find_first_not_of(" \t", colon + 1));
    }
  }
  return "unknown";
}

std::string utc_now() {
  const std::time_t now = std::chrono::system_clock::to_time_t(std::chrono::system_clock::now());
  char text[32];
  std::strftime(text, sizeof text, "%Y-%m-%d %H:%M UTC", std::gmtime(&now));
  return text;
}

void machine(std::ostream& out) {
  const bool rt = fs::exists("/sys/kernel/realtime");
  out << "Measured " << utc_now() << " on `" << first_line("/proc/sys/kernel/hostname") << "`: "
      << first_line("/proc/cpuinfo", "model name") << ", " << std::thread::hardware_concurrency() << " CPUs, Linux "
      << first_line("/proc/sys/kernel/osrelease") << (rt ? " (PREEMPT_RT)" : " (no PREEMPT_RT)")
      << ". One run of `make bench`; the figures of a section come from the same minute.\n\n";
}

void timing(std::ostream& out, const json& launch) {
  out << "## Real-time timing: a bare 13 kHz task, cyclictest, and the same task in a deployment\n\n";
  const json ref = at(launch, "/timing_reference");
  const json acs_fast = at(launch, "/processes/acs/report/tasks/fast");
  if (!ref.is_object() || !acs_fast.is_object()) {
    out << "Not measured: no launch report with its timing reference (see `performance/launch.log`).\n\n";
    return;
  }
  out << "`gondola launch deploy/sim-distributed.xml --probe S` first runs the timing probe (an empty task at the "
         "fastest rate, priority and CPU of the deployment) and cyclictest like it, then the deployment. Lateness "
         "of each release, µs:\n\n"
      << "| | mean | p50 | p99 | p99.9 | max | slips |\n|---|---|---|---|---|---|---|\n";
  const json probe = at(ref, "/probe");
  out << "| timing probe (" << num(at(ref, "/seconds"), 0) << " s) | " << num(at(probe, "/lateness_us/mean")) << " | "
      << num(at(probe, "/lateness_us/p50")) << " | " << num(at(probe, "/lateness_us/p99")) << " | "
      << num(at(probe, "/lateness_us/p999")) << " | " << num(at(probe, "/lateness_us/max"), 0) << " | "
      << num(at(probe, "/slip_pct"), 3, " %") << " |\n";
  const json cyclictest = at(ref, "/cyclictest");
  if (cyclictest.contains("avg_us")) {
    out << "| cyclictest (`" << at(cyclictest, "/command").get<std::string>() << "`) | " << num(at(cyclictest, "/avg_us"))
        << " | " << num(at(cyclictest, "/p50_us"), 0) << " | " << num(at(cyclictest, "/p99_us"), 0) << " | "
        << num(at(cyclictest, "/p999_us"), 0) << " | " << num(at(cyclictest, "/max_us"), 0) << " | |\n";
  } else {
    out << "| cyclictest | " << cyclictest.value("error", std::string("did not run")) << " | | | | | |\n";
  }
  out << "| acs/fast in the deployment (" << num(at(launch, "/wall_time_s"), 0) << " s, plant + az + scorer) | "
      << num(at(acs_fast, "/lateness_us/mean")) << " | " << num(at(acs_fast, "/lateness_us/p50")) << " | "
      << num(at(acs_fast, "/lateness_us/p99")) << " | " << num(at(acs_fast, "/lateness_us/p999")) << " | "
      << num(at(acs_fast, "/lateness_us/max"), 0) << " | " << num(at(acs_fast, "/slip_pct"), 3, " %") << " |\n\n";
  out << "cyclictest measures from the timer's expiry to the thread running; the probe from the release time, which it "
         "sleeps to 20 µs before and spins the rest (docs/architecture.md), so its typical lateness is lower. Ratios: probe p99 / "
         "cyclictest p99 "
      << ratio(at(probe, "/lateness_us/p99"), at(ref, "/cyclictest/p99_us"))
      << "; deployment slips / probe slips " << ratio(at(acs_fast, "/slip_pct"), at(probe, "/slip_pct"))
      << "; deployment p99.9 / probe p99.9 " << ratio(at(acs_fast, "/lateness_us/p999"), at(probe, "/lateness_us/p999"))
      << ". Execution time of a tick in the deployment: p50 " << num(at(acs_fast, "/exec_us/p50")) << " µs, p99.9 "
      << num(at(acs_fast, "/exec_us/p999")) << " µs. What the host itself took from that CPU meanwhile (`gondola "
         "bench gaps`): "
      << num(at(ref, "/gaps/taken_pct"), 1, " %") << ", gaps p99 " << num(at(ref, "/gaps/gap_us/p99"), 0)
      << " µs, most often every " << num(at(ref, "/gaps/most_common_spacing_ms"), 1) << " ms. Closed loop of that run: "
      << "az rate error " << num(at(launch, "/az/rate_err_rms_dps"), 4) << " deg/s RMS over "
      << num(at(launch, "/az/scored_frames"), 0) << " scored frames.\n\n";
}

void latency(std::ostream& out, const json& j) {
  out << "## Cross-process latency: gondola's ports and bridge against raw Fast DDS\n\n";
  if (!j.is_object() || !j.contains("gondola")) {
    out << "Not measured (`gondola bench latency` gave no report; see `performance/latency.log`).\n\n";
    return;
  }
  out << "`gondola bench latency --seconds " << num(at(j, "/seconds_per_path"), 0) << " --pinned`, "
      << num(at(j, "/rate_hz"), 0) << " Hz best effort, each path in two processes of this host, one after the "
      << "other. Measured: " << at(j, "/measured").get<std::string>() << ". One-way latency, µs:\n\n"
      << "| path | sent | received | lost | p50 | p99 | p99.9 | max |\n|---|---|---|---|---|---|---|---|\n";
  for (const char* path : {"gondola", "gondola_pinned", "raw"}) {
    const json p = at(j, (std::string("/") + path).c_str());
    if (!p.is_object()) continue;
    const std::string what = std::string(path) == "raw"
                                 ? "raw Fast DDS ping-pong (" + num(at(p, "/pings_per_s"), 0) + " pings/s)"
                                 : "gondola: " + p.value("path", std::string("?"));
    out << "| " << what << " | " << num(at(p, "/sent"), 0) << " | " << num(at(p, "/received"), 0) << " | "
        << num(at(p, "/lost"), 0) << " | " << num(at(p, "/latency_us/p50"), 1) << " | "
        << num(at(p, "/latency_us/p99"), 1) << " | " << num(at(p, "/latency_us/p999"), 1) << " | "
        << num(at(p, "/latency_us/max"), 0) << " |\n";
  }
  out << "\np50 ratio gondola (unpinned) / raw Fast DDS: " << num(at(j, "/ratio_p50"), 2, "×") << ".\n\n";
}

void simulated_time(std::ostream& out, const json& sim, const json& coverage) {
  out << "## Simulated time\n\n| run | simulated | wall | real-time factor | result |\n|---|---|---|---|---|\n";
  out << "| `gondola run deploy/sim.xml --scenario sine-scan --duration 300` (13 kHz plant + RW loop + scorer, 120 Hz "
         "frame) | "
      << num(at(sim, "/sim_time_s"), 0, " s") << " | " << num(at(sim, "/wall_time_s"), 2, " s") << " | "
      << num(at(sim, "/realtime_factor"), 1, "×") << " | az rate error " << num(at(sim, "/az/rate_err_rms_dps"), 6)
      << " deg/s RMS |\n";
  const json hours = at(coverage, "/hours");
  out << "| `gondola coverage` (science scan at 120 Hz, HEALPix map) | "
      << (hours.is_number() ? num(hours.get<double>(), 0, " h") : "–") << " | "
      << num(at(coverage, "/wall_time_s"), 2, " s") << " | "
      << (hours.is_number() ? ratio(hours.get<double>() * 3600.0, at(coverage, "/wall_time_s"), 0) : "–")
      << " | sky fraction " << num(at(coverage, "/sky_fraction"), 4) << " |\n\n";
  const json plant = at(sim, "/components/plant");
  out << "Over that run the plant took " << num(at(plant, "/integrator_steps"), 0) << " RK4 steps for "
      << num(at(plant, "/ticks"), 0) << " ticks, " << num(at(plant, "/rhs_evaluations"), 0)
      << " right-hand-side evaluations, and searched " << num(at(plant, "/root_searches"), 0)
      << " ticks for a stick/slip root (sim/README.md).\n\n";
}

void google_benchmark(std::ostream& out, const fs::path& dir) {
  out << "## Google Benchmark\n\n| benchmark | real time | CPU time | counters |\n|---|---|---|---|\n";
  std::vector<fs::path> files;
  for (const auto& e : fs::directory_iterator(dir))
    if (e.path().filename().string().rfind("gbench_", 0) == 0 && e.path().extension() == ".json")
      files.push_back(e.path());
  std::sort(files.begin(), files.end());
  for (const auto& f : files) {
    const json j = read_json(f);
    if (!j.is_object() || !j.contains("benchmarks")) {
      out << "| " << f.filename().string() << " | not measured | | |\n";
      continue;
    }
    for (const json& b : j["benchmarks"]) {
      if (b.value("run_type", "iteration") != "iteration") continue;
      const std::string unit = b.value("time_unit", "ns");
      std::ostringstream counters;
      for (const auto& [k, v] : b.items()) {
        static const char* known[] = {"name", "family_index", "per_family_instance_index", "run_name", "run_type",
                                      "repetitions", "repetition_index", "threads", "iterations", "real_time",
                                      "cpu_time", "time_unit"};
        if (std::find(std::begin(known), std::end(known), k) != std::end(known) || !v.is_number()) continue;
        char value[32];
        std::snprintf(value, sizeof value, "%.4g", v.get<double>());
        counters << (counters.tellp() > 0 ? ", " : "") << k << " " << value;
      }
      out << "| `" << b.value("name", "?") << "` | " << num(b["real_time"], 3) << " " << unit << " | "
          << num(b["cpu_time"], 3) << " " << unit << " | " << counters.str() << " |\n";
    }
  }
  out << "\n";
}

}  // namespace

int main(int argc, char** argv) {
  if (argc != 2) {
    std::fprintf(stderr, "usage: performance_report DIR > docs/performance.md (DIR from scripts/performance-report.sh)\n");
    return 2;
  }
  const fs::path dir = argv[1];
  if (!fs::is_directory(dir)) {
    std::fprintf(stderr, "performance_report: %s is not a directory of measurements\n", argv[1]);
    return 2;
  }
  std::ostream& out = std::cout;
  out << "# Performance\n\n<!-- written by `make bench` (scripts/performance-report.sh); edits are overwritten -->\n\n";
  machine(out);
  timing(out, read_json(dir / "launch" / "report.json"));
  latency(out, read_json(dir / "latency.json"));
  simulated_time(out, read_json(dir / "sim" / "report.json"), read_json(dir / "coverage" / "coverage.json"));
  google_benchmark(out, dir);
  out << "Timing on a shared VM is noisy: these are one run's figures, for comparison side by side. No test asserts "
         "any of them.\n";
  return 0;
}

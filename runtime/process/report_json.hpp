#pragma once
// JSON for the parts of a run every report shares: task timing, component metrics, events.
#include <nlohmann/json.hpp>

#include "runtime/assembly.hpp"
#include "runtime/histogram.hpp"
#include "runtime/machine_time.hpp"
#include "runtime/task.hpp"

namespace gondola::process {

nlohmann::json histogram_us(const Histogram& h);  // {p50, p90, p99, p999, max, mean} in µs
nlohmann::json task_json(const Task& task, bool with_timing);
nlohmann::json component_metrics(const Component& component);
// Each CPU's steal, irq, softirq and busy time over a run, in %, keyed "cpu" (all) and "cpuN".
nlohmann::json machine_json(const std::map<std::string, CpuShare>& shares);
// The machine a measurement ran on: host name, CPU model, CPU count, kernel release.
nlohmann::json machine_description();
// Why a real-time run was degraded, one sentence per task that slipped (empty if none did):
// its slips and longest run of them, its thread's page faults and preemptions, and what the
// machine took from its CPU (steal, interrupts). `tasks` and `machine` as written above.
std::string timing_note(const nlohmann::json& tasks, const nlohmann::json& machine);

nlohmann::json event_json(const EventRecord& record);
// "[  12.345 s] warning az: gyro stale (x3)" on stderr.
void print_event(const EventRecord& record);

// Moves queued event records of every component to stderr (warnings and worse, unless quiet)
// and to `log` (all of them, as JSON objects). Returns how many it moved.
std::size_t drain_events(const std::vector<Component*>& components, nlohmann::json& log, bool quiet);

// Writes `j` (pretty, with a final newline) to DIR/name, creating DIR. Throws with the path on failure.
void write_json(const std::string& dir, const std::string& name, const nlohmann::json& j);

}  // namespace gondola::process

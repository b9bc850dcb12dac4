#pragma once
// One deployment (or one process of it) on simulated or real time, with a report: what `gondola
// run` does. The runner knows no application; observers (run_observer.hpp) add to it.
#include <atomic>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "runtime/process/run_observer.hpp"
#include "runtime/registry.hpp"

namespace gondola::process {

struct RunOptions {
  std::string deployment_file;
  std::string process;       // empty: all processes in this one
  std::optional<double> duration_s;  // default: an observer's (a scenario's), else 10 s
  bool realtime = false;     // false: simulated time, as fast as the CPU allows
  // Simulated time in step with the deployment's other processes over DDS (needs `process`;
  // runtime/dds/lockstep.hpp): what `gondola launch --sim-time` runs in each process.
  bool lockstep = false;
  std::string out_dir;       // empty: no files
  bool quiet = false;
  int domain = -1;           // DDS domain (real time, lockstep); -1: the deployment's
  std::string security_dir;  // DDS Security (gondola security init); empty: the deployment's, if any
  bool dds = true;           // real time only: run the DDS bridge (cross-process ports, telemetry, commands)
  // > 0: the launcher's n-th restart of this process after a failure. Every component with a safe
  // state then starts in it (the modes stopped, drives idle) until the ground resumes it.
  int restart = 0;
  std::vector<RunObserver*> observers;  // not owned; prepared in order before start, finished after
};

// Set by SIGINT/SIGTERM handlers: a run stops cleanly at the next check and still reports.
std::atomic<bool>& stop_requested();
void install_stop_handlers();

// Runs and returns the report (also written to out_dir/report.json when out_dir is set).
nlohmann::json run_deployment(const RunOptions& options, const Registry& registry);

}  // namespace gondola::process

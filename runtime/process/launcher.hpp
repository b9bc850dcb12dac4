#pragma once
// `gondola launch`: one OS process per <process> of a deployment (each `gondola run DEPLOY
// --process NAME --realtime`), supervised: stderr forwarded with the process name, SIGINT/SIGTERM
// forwarded and the children stopped in reverse order, per-process restart policy, no orphans
// if the launcher dies (the kernel kills the children: PR_SET_PDEATHSIG), shared-memory
// segments of killed processes cleaned, one report for the whole deployment.
#include <optional>
#include <string>

#include <functional>
#include <stdexcept>
#include <vector>

#include <nlohmann/json.hpp>

#include "runtime/deployment.hpp"
#include "runtime/registry.hpp"

namespace gondola::process {

struct LaunchOptions {
  std::string deployment_file;
  std::optional<double> duration_s;  // passed to every process; default: the scenario's, else until stopped
  std::string out_dir;               // each process writes out_dir/<process>/; the merged report out_dir/report.json
  std::string host;                  // only the processes of this host (empty: every process)
  int domain = -1;                   // DDS domain for every process (-1: the deployment's)
  std::string security_dir;          // DDS Security for every process (empty: the deployment's, if it names one)
  std::vector<std::string> run_arguments;  // added to each process's `gondola run` (e.g. --scenario NAME)
  const Registry* registry = nullptr;      // the component types the deployment is checked against
  // Run after the deployment's own checks, before anything starts (e.g. a scenario's check);
  // throws DeploymentError to refuse.
  std::function<void(const DeploymentSpec&)> check_before_start;
  // Sections of the first process report that has them, copied to the top of the merged report.
  std::vector<std::string> summary_keys;
  bool quiet = false;
  double stop_timeout_s = 5.0;       // SIGTERM, then SIGKILL after this
  double probe_s = 0;                // > 0: first measure the machine (timing_reference.hpp) this long
  // Every process on simulated time, in lockstep over DDS (runtime/dds/lockstep.hpp): each runs to
  // the end of the simulated duration by itself; no restarts; a process that fails stops the
  // others and the merged report has no result.
  bool sim_time = false;
};

// An option that cannot work (an output directory that cannot be made), before anything starts.
struct LaunchOptionError : std::invalid_argument {
  using std::invalid_argument::invalid_argument;
};

// Runs to completion (all processes ended, duration elapsed, or a signal) and returns the merged report.
nlohmann::json launch_deployment(const LaunchOptions& options);

}  // namespace gondola::process

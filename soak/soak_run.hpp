#pragma once
// `gondola soak`: a deployment across two hosts made of network namespaces joined by a veth
// (the first host of the deployment on one, the others on the second, which is also the ground),
// real time, a fault plan injected while it scans, and what every fault did measured from the
// watchers' logs (soak/analysis.hpp). Needs root (ip netns, nft).
#include <string>

#include <nlohmann/json.hpp>

#include "runtime/registry.hpp"

namespace gondola::soak {

struct SoakOptions {
  std::string deployment_file;
  std::string faults_file;
  std::string scenario = "sine-scan-short";  // the scan commanded at the start, and again after a restart
  std::string out_dir;
  double duration_s = 300;
  int domain = 218;
  std::string gondola_bin;  // this executable: started again as launcher and watcher in each namespace
  const Registry* registry = nullptr;
  bool quiet = false;
};

// Something the soak cannot do (not root, no `ip`), before anything starts.
struct SoakSetupError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

// Runs the soak to its end and returns its report (also written to out_dir/report.json);
// report["passed"] says whether every gate held.
nlohmann::json run_soak(const SoakOptions& options);

// The analysis of a soak's output directory again (its soak-log.json, watcher lines and
// launcher reports), rewriting DIR/report.json: `gondola soak analyse DIR`.
nlohmann::json analyse_soak_dir(const std::string& dir, const Registry& registry);

}  // namespace gondola::soak

#pragma once
// What a soak's faults did, from its fault log, the watchers' lines (soak/watch.hpp), the
// launchers' reports and the memory samples: for each fault the time to each safe state it
// should trigger, the time each side saw a process lost, the time to recovery and to an az rate
// error back under the bar; and the soak's gates, F Prime style: no process died unless killed,
// no reliable sample lost and no warning outside the faults' windows, memory growth < 5 %, each
// safe state within 1 s, the error back under 0.02 deg/s RMS within two scan periods.
#include <map>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "runtime/deployment.hpp"
#include "sim/closed_loop/scenario_file.hpp"

namespace gondola::soak {

inline constexpr double kSafeWithinS = 1.0;
inline constexpr double kRateBarDps = 0.02;
inline constexpr double kRateWindowS = 10.0;   // the RMS is taken over the scanning frames of this window
inline constexpr double kRssGrowthMax = 0.05;
inline constexpr double kStartupS = 20.0;      // the start: discovery, the first command, the first half-scan
inline constexpr double kWindowAfterS = 5.0;   // a fault's window ends this long after its recovery
// An event this close to a stall of the host (before it, or after its end) is the host's doing.
inline constexpr double kHostStallBeforeS = 0.5, kHostStallAfterS = 1.5;

struct SoakInputs {
  const DeploymentSpec* spec = nullptr;
  double t0 = 0;             // CLOCK_MONOTONIC s of the soak's start; fault times are relative to it
  double duration_s = 0;
  nlohmann::json faults;     // the soak's records of what it injected (soak_run.cpp)
  nlohmann::json watch[2];   // each side's watcher lines
  std::map<std::string, int> side_of_process;
  std::map<std::string, nlohmann::json> launches;  // host -> its launcher's report
  nlohmann::json rss;        // [{t_s, process, pid, rss_kib}]
  nlohmann::json host_stalls = nlohmann::json::array();  // HostStallProbe::stalls(): the machine stalled
  double scan_period_s = 47;
};

// The scorer's cumulative score (once a second) as running totals across its restarts (a
// restarted scorer starts again from zero): time from the soak's start, scored frames, their sum
// of squared errors.
struct ScoreSum {
  double t_s = 0, frames = 0, sum_sq = 0;
};
std::vector<ScoreSum> score_sums(const nlohmann::json& watch_lines, double t0);
// The RMS over the scanning frames of the kRateWindowS before sums[k]; NaN with fewer than 240
// (two seconds of frames).
double window_rms(const std::vector<ScoreSum>& sums, std::size_t k);

// The period of the scenario's last scan command (2 pi sqrt(A / alpha_pk) for a sine scan).
double scan_period_s(const closed_loop::Scenario& scenario);

nlohmann::json analyse(const SoakInputs& in);

// The per-fault table and the gates, as the soak prints them.
std::string summary_text(const nlohmann::json& report);

}  // namespace gondola::soak

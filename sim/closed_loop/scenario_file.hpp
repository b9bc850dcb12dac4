#pragma once
// Scenario files (sim/scenarios/NAME.xml): what an operator does during a closed-loop run —
// timed mode commands, parameter changes at given times, and parameter overrides before start.
//
//   <scenario name="sine-scan" duration_s="420">
//     <description>The canonical scan ...</description>
//     <param component="plant" name="gyro_seed" value="3"/>            (before start)
//     <command t_s="1" mode="sine_scan" center_az_deg="0" amplitude_deg="45" accel_dps2="0.8" el_deg="40"/>
//     <param t_s="300" component="pivot" name="g_3" value="90"/>       (commanded at t)
//     <stall task="fast" every_ms="40" for_ms="5"/>                    (a busy host, simulated time)
//     <delay to="az.rate_request" latency_ms="0.5" jitter_ms="8"/>     (a late link, simulated time)
//   </scenario>
#include <optional>
#include <string>
#include <vector>

#include "runtime/deployment.hpp"
#include "sim/closed_loop/scenario_player.hpp"

namespace gondola::closed_loop {

struct ScenarioParam {
  std::optional<double> at_s;  // none: set before start (deployment origin); else commanded at that time
  std::string component, name;
  std::string value;  // as the deployment writes it; the parameter parses and checks it
  Where where;
};

// A task held back for for_ms once every every_ms (at a random point of each interval unless
// regular), from from_s to until_s: what a busy host does to a real-time task, on simulated time.
struct ScenarioStall {
  std::string task;
  double every_ms = 0, for_ms = 0, from_s = 0, until_s = 1e7;
  bool regular = false;
  uint64_t seed = 1;
  Where where;
};

// A connection's samples reaching `to` latency_ms + 0..jitter_ms late, in order (a DDS link
// between processes), on simulated time.
struct ScenarioDelay {
  PortRef to;
  double latency_ms = 0, jitter_ms = 0;
  uint64_t seed = 1;
  Where where;
};

struct Scenario {
  std::string file, name, description;
  double duration_s = 0;
  std::vector<TimedCommand> commands;
  std::vector<ScenarioParam> params;
  std::vector<ScenarioStall> stalls;
  std::vector<ScenarioDelay> delays;
};

// Throws DeploymentError with file:line problems.
Scenario load_scenario(const std::string& path);
Scenario parse_scenario(const std::string& xml_text, const std::string& file_name);
// NAME (looked up in the scenarios folder next to the deployment's, ../sim/scenarios) or a path to a file.
std::string resolve_scenario(const std::string& name_or_path, const std::string& deployment_file);

// Checks a scenario against a whole deployment before anything starts: every <param> names a
// component of the deployment and one of its parameters with a value it accepts, commands have a
// ScenarioPlayer to play them, a <stall> names a task, a <delay> a sampled input connected from
// another task. Throws DeploymentError with the scenario's lines.
void check_scenario(const Scenario& scenario, const DeploymentSpec& deployment, const class Registry& registry);

// What a scenario cannot do on real time (timed parameters, stalls, delays: simulated time only),
// refused with the alternative. Throws DeploymentError.
void check_scenario_for_real_time(const Scenario& scenario);
// Across processes on simulated time (gondola launch --sim-time) a link between processes has its
// connection's latency_ticks: a <delay> of such a link is refused (one within a process is kept).
void check_scenario_for_lockstep(const Scenario& scenario, const DeploymentSpec& spec);

// "stop", "goto", "sine_scan", "science_scan" -> ObservingMode code; nullopt if unknown.
std::optional<uint8_t> mode_code(const std::string& name);

}  // namespace gondola::closed_loop

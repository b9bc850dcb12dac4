#pragma once
// What this machine gives a bare real-time task in the same minute as a deployment, so that the
// deployment's own timing can be read against it: the timing probe (`gondola bench timing`, an
// empty task at the deployment's fastest rate, priority and CPU), the gaps the machine itself
// leaves on that CPU (`gondola bench gaps`) and cyclictest (when installed), each with the
// machine's steal time while it ran.
#include <nlohmann/json.hpp>

#include "runtime/deployment.hpp"

namespace gondola::process {

// The fastest real-time task of the processes selected (host empty: all): "process/task", or "".
std::string fastest_realtime_task(const DeploymentSpec& spec, const std::string& host);

// Runs the probe and then cyclictest, `seconds` each, like that task. `gondola_exe` runs the probe.
nlohmann::json measure_timing_reference(const DeploymentSpec& spec, const std::string& task_path, double seconds,
                                        const std::string& gondola_exe);

// cyclictest's `-q -h N` output -> samples, overflows, avg_us, max_us and p50/p99/p999_us from its
// 1 us histogram (a quantile among the overflows is null); null if the text is not such output.
nlohmann::json parse_cyclictest_histogram(const std::string& text);

// The lines comparing a launched deployment's task with the reference, for the launch summary.
std::string compare_with_reference(const nlohmann::json& reference, const nlohmann::json& launch_report);

}  // namespace gondola::process

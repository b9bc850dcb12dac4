#pragma once
// What the application adds to a run without the runner knowing its types: an observer prepares
// the assembled process before it starts (parameters, schedules, simulated faults, timed parameter
// sets) and adds its sections and figures to the report at the end. The closed-loop instruments
// (sim/closed_loop/closed_loop_run.hpp) attach this way.
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "runtime/assembly.hpp"
#include "runtime/sim_executor.hpp"

namespace gondola::process {

// A parameter set sent to its component's task at a simulated time, like a ground command.
struct TimedParameterSet {
  double at_s = 0;
  std::string component, name, value;
};

// A task held back as a busy host would, on simulated time.
struct TaskStall {
  std::string task;
  StallPlan plan;
};

struct RunPlan {
  std::optional<double> duration_s;  // the command line's, else an observer's; default 10 s
  bool realtime = false;
  std::vector<TimedParameterSet> timed;  // simulated time only
  std::vector<TaskStall> stalls;         // simulated time only
  nlohmann::json report;                 // sections the observer wants in the report from the start
  int restart = 0;  // > 0: the launcher restarted this process; the ground commands it again, not a schedule
};

class RunObserver {
 public:
  virtual ~RunObserver() = default;
  // After the assembly of this process is built, before it starts. Throws DeploymentError for a
  // problem (the run does not start).
  virtual void prepare(Assembly& assembly, RunPlan& plan) = 0;
  // Once the run has ended: sections of the report, figures in out_dir (if not empty).
  virtual void finish(const Assembly& assembly, nlohmann::json& report, const std::string& out_dir) = 0;
};

}  // namespace gondola::process

#pragma once
// The deployment description: processes, periodic tasks, components with parameters, and the
// connections between their ports. Parsed from XML with every element's line kept, so each
// error can name file, line and element.
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "runtime/rate.hpp"

namespace gondola {

struct Where {
  std::string file;
  int line = 0;
  std::string element;
  std::string str() const;  // "file:line: <element>"
};

// One or more problems in a deployment, each naming its place. Nothing has started when thrown.
class DeploymentError : public std::runtime_error {
 public:
  struct Problem {
    Where where;
    std::string message;
  };
  explicit DeploymentError(std::vector<Problem> problems);
  DeploymentError(const Where& where, const std::string& message) : DeploymentError({Problem{where, message}}) {}
  const std::vector<Problem>& problems() const { return problems_; }

 private:
  std::vector<Problem> problems_;
};

struct ParamSpec {
  std::string name;
  std::string text;  // as written; parsed and range-checked against the component's declaration
  Where where;
};

struct ComponentSpec {
  std::string name;
  std::string type;
  std::vector<ParamSpec> params;
  Where where;
};

struct TaskSpec {
  std::string name;
  Rate rate;
  int priority = 0;
  int cpu = -1;
  std::vector<ComponentSpec> components;
  Where where;
};

enum class RestartPolicy { never, on_failure, always };

struct ProcessSpec {
  std::string name;
  std::string host;  // empty: any host
  RestartPolicy restart = RestartPolicy::never;
  int max_restarts = 3;
  std::vector<TaskSpec> tasks;
  Where where;
};

struct PortRef {
  std::string component;
  std::string port;
  std::string str() const { return component + "." + port; }
};

struct ConnectionSpec {
  PortRef from;
  PortRef to;
  std::optional<double> stale_ms;  // overrides the input's own staleness limit
  // On simulated time, each sample reaches the input this many periods of the writing task after
  // it was written (as a link between processes delays it); real time has the transport's own.
  int latency_ticks = 0;
  Where where;
};

struct TelemetrySpec {
  PortRef port;
  double rate_hz = 1.0;
  Where where;
};

struct DeploymentSpec {
  std::string file;
  std::string name;
  int domain = 0;
  std::string qos_file;  // resolved relative to the deployment file; empty = none
  // A test of the control laws with perfect knowledge: flight components may read the plant's truth.
  bool ideal_knowledge = false;
  std::string security_dir;  // DDS Security (gondola security init), resolved likewise; empty = off
  std::vector<ProcessSpec> processes;
  std::vector<ConnectionSpec> connections;
  std::vector<TelemetrySpec> telemetry;
  Where where;  // the <deployment> element: problems of the whole file (its QoS file) point here

  const ProcessSpec* find_process(const std::string& name) const;
  // The process and task holding a component, or nullptr.
  const ComponentSpec* find_component(const std::string& name, const ProcessSpec** process = nullptr,
                                      const TaskSpec** task = nullptr) const;
  // A connection's latency_ticks in ns: that many periods of the writer's task, rounded down so
  // that a sample always arrives by the writer's latency_ticks-th next release. 0 if none.
  int64_t latency_ns(const ConnectionSpec& connection) const;
};

// The fastest periodic task a deployment may ask for: the ceiling of task_rate_hz in
// deploy/deployment.xsd (tests/unit/deployment_test.cpp checks that the two agree).
inline constexpr double kMaxRateHz = 100000.0;

// Reads the XML and checks its structure: first against deploy/deployment.xsd (compiled in:
// elements, attributes, numbers, ranges, names), then what the schema cannot say (names unique,
// a parameter set once). What needs the component types (ports, parameters) is checked by
// validate_deployment().
DeploymentSpec load_deployment(const std::string& path);
DeploymentSpec parse_deployment(const std::string& xml_text, const std::string& file_name);
// A wiring file (root <wiring>, included by <wiring file=...> of deployments): connections and
// telemetry taps alone, so that several deployments place one graph.
DeploymentSpec load_wiring(const std::string& path);

}  // namespace gondola

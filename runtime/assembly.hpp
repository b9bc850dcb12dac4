#pragma once
// Turns a deployment into running objects: instantiates the components of one process (or of
// all), sets their parameters, checks every connection, and wires the in-process ones. The
// whole deployment is checked, not just the selected process, so an error in any process stops
// every process before anything starts.
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "runtime/deployment.hpp"
#include "runtime/registry.hpp"
#include "runtime/task.hpp"
#include "runtime/topic_names.hpp"

namespace gondola {

enum class Threading {
  single_thread,    // simulated time: every task on one thread, direct hand-offs everywhere
  thread_per_task,  // real time: lock-free channels between tasks
};

// A connection with one end in this process and the other elsewhere: the DDS bridge's work.
struct RemoteEndpoint {
  const ConnectionSpec* connection;
  PortBase* local_port;  // the output (outgoing) or the input (incoming) on this side
  bool outgoing;
  std::string topic() const { return port_topic(connection->from.component, connection->from.port); }
};

// Every check that needs the component types: unknown type, port or parameter (with the nearest
// name), parameter values, directions and IDL types of connections, inputs connected twice,
// telemetry taps, and each component's own configuration check. Throws DeploymentError.
void validate_deployment(const DeploymentSpec& spec, const Registry& registry);

class Assembly {
 public:
  // `process` empty: all processes in one assembly (simulated time, or one real-time process).
  Assembly(const DeploymentSpec& spec, const Registry& registry, const std::string& process, Threading threading);

  const DeploymentSpec& spec() const { return spec_; }
  const std::vector<std::unique_ptr<Task>>& tasks() const { return tasks_; }
  Component* component(const std::string& name) const;
  std::vector<Component*> components() const;
  const std::vector<RemoteEndpoint>& remote_endpoints() const { return remote_; }
  // The task a component runs in (nullptr if not in this assembly).
  Task* task_of(const std::string& component_name) const;

  // configure() and start() every component, in deployment order.
  void start();

 private:
  const DeploymentSpec& spec_;
  std::map<std::string, std::unique_ptr<Component>> components_;
  std::vector<std::string> order_;
  std::vector<std::unique_ptr<Task>> tasks_;
  std::map<std::string, Task*> task_of_;
  std::vector<RemoteEndpoint> remote_;
};

}  // namespace gondola

#include "runtime/process/latency_components.hpp"

#include <cstdio>

#include "runtime/clock.hpp"

namespace gondola::process {

void LatencySource::on_step(const Tick&) {
  sample_.written_ns(monotonic_ns());
  out.write(sample_);
}

const Registry& latency_registry() {
  static const Registry registry = [] {
    Registry r;
    r.add<LatencySource>("LatencySource", "bench: writes a LatencyProbe stamped with CLOCK_MONOTONIC each step");
    r.add<LatencySink>("LatencySink", "bench: the input a LatencySource's samples are timed to");
    return r;
  }();
  return registry;
}

namespace {

TaskSpec one_component_task(const char* name, const Rate& rate, const char* component, const char* type) {
  TaskSpec t;
  t.name = name;
  t.rate = rate;
  ComponentSpec c;
  c.name = component;
  c.type = type;
  t.components.push_back(c);
  return t;
}

}  // namespace

DeploymentSpec latency_deployment(const LatencyPathOptions& o) {
  DeploymentSpec spec;
  spec.file = spec.name = "bench-latency";
  spec.domain = o.domain;
  spec.qos_file = o.qos_file;
  char rate[64];
  std::snprintf(rate, sizeof rate, "%.6f", o.rate_hz);
  ProcessSpec source;
  source.name = kLatencySourceProcess;
  source.tasks.push_back(one_component_task("fast", Rate::parse(rate), "latency_source", "LatencySource"));
  source.tasks.back().priority = o.priority;
  source.tasks.back().cpu = o.cpu;
  ProcessSpec sink;
  sink.name = kLatencySinkProcess;
  sink.tasks.push_back(one_component_task("slow", Rate::parse("100"), "latency_sink", "LatencySink"));
  spec.processes = {source, sink};
  ConnectionSpec c;
  c.from = {"latency_source", "out"};
  c.to = {"latency_sink", "in"};
  spec.connections.push_back(c);
  return spec;
}

}  // namespace gondola::process

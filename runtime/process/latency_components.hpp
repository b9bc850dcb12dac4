#pragma once
// The two ends of `gondola bench latency`'s gondola path, as a deployment of two processes: a
// LatencySource writing a stamped sample every step of a fast task in one, a LatencySink's input
// fed through the DDS bridge in the other. Bench-only: in a registry of their own, never in a
// flight deployment (`gondola describe --all` does not list them).
#include <gondola/msg/bench.h>

#include "runtime/component.hpp"
#include "runtime/deployment.hpp"
#include "runtime/registry.hpp"

namespace gondola::process {

// Each step writes one LatencyProbe whose written_ns is CLOCK_MONOTONIC just before the port's
// write, not the step's release time: the bench times the port, not the task's wake-up. (The one
// component that reads a clock: timing the path is its whole purpose.)
class LatencySource final : public Component {
 public:
  explicit LatencySource(std::string name) : Component(std::move(name)) {}
  Output<msg::LatencyProbe> out{*this, "out"};

 protected:
  void on_step(const Tick&) override;

 private:
  msg::LatencyProbe sample_;
};

// Its input is where the bridge hands each sample over; the bench times that hand-over (a bridge
// observer), not this component's next step, which reads nothing of it.
class LatencySink final : public Component {
 public:
  explicit LatencySink(std::string name) : Component(std::move(name)) {}
  Input<msg::LatencyProbe> in{*this, "in", 1'000'000'000};

 protected:
  void on_step(const Tick&) override {}
};

struct LatencyPathOptions {
  int domain = 0;
  std::string qos_file;
  double rate_hz = 13000;  // the source's task
  int priority = 80;       // SCHED_FIFO, as the 13 kHz loop runs
  int cpu = -1;            // -1: unpinned, its outputs ring the bridge; N: pinned there, polled every 1 ms
};

inline constexpr const char* kLatencySourceProcess = "bench_source";
inline constexpr const char* kLatencySinkProcess = "bench_sink";

const Registry& latency_registry();
// latency_source.out (topic "latency_source/out") -> latency_sink.in, across the two processes;
// the sink's task steps at 100 Hz with normal scheduling.
DeploymentSpec latency_deployment(const LatencyPathOptions& options);

}  // namespace gondola::process

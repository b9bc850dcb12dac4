#include "runtime/process/bench_latency_peer.hpp"

#include <poll.h>
#include <unistd.h>

#include <atomic>
#include <chrono>
#include <memory>
#include <stdexcept>
#include <thread>

#include "runtime/assembly.hpp"
#include "runtime/clock.hpp"
#include "runtime/cpu_placement.hpp"
#include "runtime/dds/bridge.hpp"
#include "runtime/dds/raw_ping_pong.hpp"
#include "runtime/machine_time.hpp"
#include "runtime/process/latency_components.hpp"
#include "runtime/process/report_json.hpp"
#include "runtime/rt_executor.hpp"
#include "runtime/topic_names.hpp"

namespace gondola::process {

namespace {

const std::string kTopic = port_topic("latency_source", "out");  // the connection's topic, as the bridge names it

// Returns once standard input ends (the bench closed it, or exited).
void wait_for_end_of_input() {
  char buf[256];
  for (;;) {
    pollfd p{STDIN_FILENO, POLLIN, 0};
    if (poll(&p, 1, -1) < 0) continue;
    if (read(STDIN_FILENO, buf, sizeof buf) <= 0) return;
  }
}

// The gondola path's process: its share of the bench deployment, the real-time executor and the
// DDS bridge, built as `gondola run --realtime` builds them.
struct PathProcess {
  DeploymentSpec spec;
  Assembly assembly;
  RealtimeExecutor executor;
  dds::Bridge bridge;
  std::map<std::string, CpuTimes> cpu_before;

  PathProcess(const LatencyPeerOptions& o, const char* process)
      : spec(latency_deployment(path_options(o))),
        assembly(spec, latency_registry(), process, Threading::thread_per_task),
        bridge(assembly, bridge_options(o, process)) {}

  static LatencyPathOptions path_options(const LatencyPeerOptions& o) {
    LatencyPathOptions p;
    p.domain = o.domain;
    p.qos_file = o.qos_file;
    p.rate_hz = o.rate_hz;
    p.cpu = o.cpu;
    return p;
  }
  dds::BridgeOptions bridge_options(const LatencyPeerOptions& o, const char* process) {
    dds::BridgeOptions b;
    b.domain = o.domain;
    b.process = process;
    b.now_ns = [this] { return executor.now_ns(); };
    b.realtime = [this] { return executor.realtime(); };
    return b;
  }

  void start() {
    for (const auto& t : assembly.tasks()) executor.add(*t);
    assembly.start();
    bridge.start();
  }
  dds::TopicStats topic_stats(const char* direction) const {
    for (const auto& s : bridge.stats())
      if (s.topic == kTopic && s.direction == direction) return s;
    return {};
  }
  nlohmann::json machine() const { return machine_json(cpu_shares(cpu_before, read_cpu_times())); }
};

nlohmann::json run_source(const LatencyPeerOptions& o) {
  PathProcess p(o, kLatencySourceProcess);
  p.start();
  const int64_t give_up = monotonic_ns() + static_cast<int64_t>(o.match_timeout_s * 1e9);
  while (p.bridge.matched(kTopic) == 0) {
    if (monotonic_ns() > give_up)
      throw std::runtime_error("no reader of " + kTopic + " matched within " +
                               std::to_string(o.match_timeout_s) + " s on DDS domain " + std::to_string(o.domain) +
                               " (is the sink running?)");
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
  p.cpu_before = read_cpu_times();
  p.executor.start();
  std::this_thread::sleep_for(std::chrono::duration<double>(o.seconds));
  p.executor.stop();
  p.bridge.stop();  // its last pump sends what the port wrote before the stop
  // The participant stays a moment before it goes: the sink drops what a writer it has heard leave
  // sent (best effort acknowledges nothing to wait for), and the last samples' datagrams may still
  // be waiting for its receive thread when that news arrives (seen: the last sample lost, 1 run in 6).
  std::this_thread::sleep_for(std::chrono::milliseconds(300));
  const Task& task = *p.assembly.tasks().front();
  const dds::TopicStats out = p.topic_stats("out");
  return {{"writes", p.assembly.component("latency_source")->outputs().front()->writes()},
          {"sent", out.samples},
          {"tap_dropped", out.dropped},
          {"realtime", p.executor.realtime()},
          {"task", task_json(task, true)},
          {"machine", p.machine()}};
}

nlohmann::json run_sink(const LatencyPeerOptions& o) {
  PathProcess p(o, kLatencySinkProcess);
  struct Seen {
    Histogram latency_ns;
    uint64_t first_seq = 0, last_seq = 0;
  };
  auto seen = std::make_unique<Seen>();  // written by dds-in only; read here after the bridge stopped
  p.bridge.observe_inbound<msg::LatencyProbe>(kTopic, [s = seen.get()](const msg::LatencyProbe& m) {
    s->latency_ns.record(monotonic_ns() - m.written_ns());
    if (s->first_seq == 0) s->first_seq = m.header().seq();
    s->last_seq = m.header().seq();
  });
  p.cpu_before = read_cpu_times();
  p.start();
  p.executor.start();
  wait_for_end_of_input();
  p.executor.stop();
  p.bridge.stop();
  const dds::TopicStats in = p.topic_stats("in");
  return {{"received", in.samples},
          {"gaps", in.lost},
          {"duplicates", in.duplicates},
          {"writer_restarts", in.restarts},
          {"first_seq", seen->first_seq},
          {"last_seq", seen->last_seq},
          {"latency_us", histogram_us(seen->latency_ns)},
          {"machine", p.machine()}};
}

dds::PingPongOptions ping_pong_options(const LatencyPeerOptions& o) {
  dds::PingPongOptions p;
  p.domain = o.domain;
  p.qos_file = o.qos_file;
  p.rate_hz = o.rate_hz;
  p.seconds = o.seconds;
  p.match_timeout_s = o.match_timeout_s;
  return p;
}

nlohmann::json run_ping(const LatencyPeerOptions& o) {
  auto r = std::make_unique<dds::PingResult>();
  const auto before = read_cpu_times();
  dds::run_ping(ping_pong_options(o), *r);
  return {{"pings", r->pings},
          {"replies", r->replies},
          {"lost", r->lost},
          {"late_replies", r->late_replies},
          {"round_trip_us", histogram_us(r->round_trip_ns)},
          {"half_round_trip_us", histogram_us(r->half_round_trip_ns)},
          {"machine", machine_json(cpu_shares(before, read_cpu_times()))}};
}

nlohmann::json run_pong(const LatencyPeerOptions& o) {
  auto r = std::make_unique<dds::PongResult>();
  std::atomic<bool> stop{false};
  std::exception_ptr failure;
  std::thread pong([&] {
    try {
      dds::run_pong(ping_pong_options(o), stop, *r);
    } catch (...) {
      failure = std::current_exception();
    }
  });
  wait_for_end_of_input();
  stop = true;
  pong.join();
  if (failure) std::rethrow_exception(failure);
  return {{"echoed", r->echoed}, {"gaps", r->lost}, {"one_way_us", histogram_us(r->one_way_ns)}};
}

}  // namespace

std::optional<LatencyRole> latency_role(std::string_view name) {
  if (name == "source") return LatencyRole::source;
  if (name == "sink") return LatencyRole::sink;
  if (name == "ping") return LatencyRole::ping;
  if (name == "pong") return LatencyRole::pong;
  return std::nullopt;
}

nlohmann::json run_latency_peer(const LatencyPeerOptions& o) {
  // Before any thread exists (DDS's, the bridge's, the tasks'): they all inherit this CPU set.
  if (o.cpu >= 0) keep_off({o.cpu});
  switch (o.role) {
    case LatencyRole::source: return run_source(o);
    case LatencyRole::sink: return run_sink(o);
    case LatencyRole::ping: return run_ping(o);
    case LatencyRole::pong: return run_pong(o);
  }
  return nullptr;
}

}  // namespace gondola::process

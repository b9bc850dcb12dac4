#pragma once
// One side of `gondola bench latency`, in a process of its own (`gondola bench latency-peer ROLE`,
// started by the bench, bench_latency.hpp):
//  - source: the gondola path's sender, a LatencySource in a fast task behind this process's DDS
//    bridge (latency_components.hpp); it starts writing once the sink's reader is matched;
//  - sink: the receiver, a LatencySink's input behind its bridge; each sample is timed the moment
//    the bridge has handed it to that input;
//  - ping, pong: raw Fast DDS, the yardstick (runtime/dds/raw_ping_pong.hpp).
// Senders (source, ping) measure for `seconds` once matched, then return; receivers (sink, pong)
// run until their standard input ends (the bench closes it, or dies), so none outlives the bench.
#include <optional>
#include <string>
#include <string_view>

#include <nlohmann/json.hpp>

namespace gondola::process {

enum class LatencyRole { source, sink, ping, pong };
std::optional<LatencyRole> latency_role(std::string_view name);

struct LatencyPeerOptions {
  LatencyRole role = LatencyRole::source;
  int domain = 0;
  std::string qos_file;
  double rate_hz = 13000;
  double seconds = 10;
  // The gondola path pinned: the source's task on this CPU (its outputs then polled every 1 ms,
  // docs/real-time.md), and every other thread of source and sink kept off it, as a deployment
  // does. -1: unpinned, the outputs ring the bridge's doorbell.
  int cpu = -1;
  double match_timeout_s = 10;
};

// Runs the role in this process and returns what it measured, as JSON.
nlohmann::json run_latency_peer(const LatencyPeerOptions& options);

}  // namespace gondola::process

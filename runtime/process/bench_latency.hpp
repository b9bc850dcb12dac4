#pragma once
// `gondola bench latency`: one-way latency between two processes of this host, through gondola's
// own ports and DDS bridges and, in the same run, through raw Fast DDS with the same message type,
// QoS profiles and transports, so that what gondola adds is read against what DDS itself costs.
//  - gondola: a LatencySource in a fast SCHED_FIFO task writes a sample stamped with
//    CLOCK_MONOTONIC every step (process 1); its bridge's tap, doorbell and dds-out writer send
//    it; in process 2 the dds-in WaitSet wakes and the bridge hands it to a LatencySink's input,
//    where it is timed (not at the sink's next step). Loss is counted from sequence numbers.
//  - gondola pinned (optional): the same with the source's task pinned to a CPU of its own, whose
//    outputs the bridge polls every 1 ms instead of being rung (docs/real-time.md says why).
//  - raw: a ping-pong of plain DataWriters and DataReaders (runtime/dds/raw_ping_pong.hpp);
//    one-way is half the round trip.
// Each path runs in two fresh processes (`gondola bench latency-peer ROLE`, bench_latency_peer.hpp),
// one path after the other.
#include <string>

#include <nlohmann/json.hpp>

namespace gondola::process {

struct LatencyBenchOptions {
  double rate_hz = 13000;     // the source's task, and the most pings a second
  double seconds = 10;        // per path
  int domain = 0;
  std::string qos_file;       // deploy/qos.xml
  int pinned_cpu = -1;        // >= 0: also the pinned path, its source's task on this CPU
  std::string gondola_exe;    // what runs `bench latency-peer` (this executable)
};

// The bar the gondola path is held to (issue 16): its p50 at most this many times raw Fast DDS's
// p50 in the same run, and no sample lost.
inline constexpr double kLatencyRatioBar = 1.5;

// Runs every path and returns the report (per path: latency p50..max in µs, samples sent, received
// and lost; the ratio gondola/raw at p50 and whether the bar is met). Throws std::runtime_error
// naming the peer that failed (its own message is on stderr above).
nlohmann::json run_latency_bench(const LatencyBenchOptions& options);

// A few lines for a person: each path's p50/p99/max and counts, the ratio against the bar.
std::string latency_summary(const nlohmann::json& report);

}  // namespace gondola::process

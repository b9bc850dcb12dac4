#include "runtime/process/bench_latency.hpp"

#include <chrono>
#include <cstdio>
#include <stdexcept>
#include <thread>

#include "runtime/process/child_process.hpp"
#include "runtime/process/report_json.hpp"

namespace gondola::process {

namespace {

const char* const kMeasured =
    "one-way latency between two processes of this host. gondola: from the source component's write to its output "
    "port (CLOCK_MONOTONIC just before it) to the moment the sink process's DDS bridge has handed the sample to the "
    "sink's input port (CLOCK_MONOTONIC just after), so not waiting for the sink's next step; through the source "
    "bridge's tap and dds-out writer, DDS, and the sink bridge's dds-in WaitSet. raw: half the round trip of a plain "
    "Fast DDS ping-pong with the same message type, QoS profiles and transports, readers woken by a WaitSet. "
    "lost: gaps in the sequence numbers plus samples written after the last one received";

std::string number_text(double x) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.9g", x);
  return buf;
}

std::vector<std::string> peer_args(const LatencyBenchOptions& o, const char* role, int cpu) {
  return {o.gondola_exe,  "bench",    "latency-peer",          role,       "--domain", std::to_string(o.domain),
          "--rate",       number_text(o.rate_hz), "--seconds", number_text(o.seconds), "--qos", o.qos_file,
          "--cpu",        std::to_string(cpu)};
}

nlohmann::json parse_answer(ChildProcess& peer, const std::string& text, int status) {
  if (status != 0)
    throw std::runtime_error("the " + peer.name() + " process ended with " + exit_text(status) +
                             " (its message, if any, is above)");
  try {
    return nlohmann::json::parse(text);
  } catch (const std::exception&) {
    throw std::runtime_error("the " + peer.name() + " process answered no JSON: '" + text + "'");
  }
}

struct Pair {
  nlohmann::json sender, receiver;
};

// The receiver first, then the sender; the sender measures and ends by itself; the receiver, told
// by the end of its input, ends after what was still on its way has arrived.
Pair run_pair(const LatencyBenchOptions& o, const char* receiver_role, const char* sender_role, int cpu) {
  ChildProcess receiver(receiver_role, peer_args(o, receiver_role, cpu));
  ChildProcess sender(sender_role, peer_args(o, sender_role, cpu));
  const std::string sent = sender.read_output();
  const int sender_status = sender.wait();
  // Best effort has no acknowledgement to wait for; a sample is ~0.1 ms on its way, rarely a few ms.
  std::this_thread::sleep_for(std::chrono::milliseconds(300));
  receiver.close_input();
  const std::string received = receiver.read_output();
  const int receiver_status = receiver.wait();
  Pair p;
  p.sender = parse_answer(sender, sent, sender_status);
  p.receiver = parse_answer(receiver, received, receiver_status);
  return p;
}

double steal_pct(const nlohmann::json& machine) {
  return machine.contains("cpu") ? machine["cpu"]["steal_pct"].get<double>() : 0.0;
}

nlohmann::json gondola_path(const LatencyBenchOptions& o, int cpu) {
  const Pair p = run_pair(o, "sink", "source", cpu);
  const nlohmann::json& source = p.sender;
  const nlohmann::json& sink = p.receiver;
  const uint64_t writes = source["writes"], first = sink["first_seq"], last = sink["last_seq"], gaps = sink["gaps"];
  // Written after the last sample that arrived: lost too (the sink's gap count cannot see them).
  const uint64_t after_last = writes > last ? writes - last : 0;
  const nlohmann::json& task = source["task"];
  return {{"path", cpu < 0 ? "the source's task unpinned: its port rings the bridge's doorbell"
                           : "the source's task pinned to CPU " + std::to_string(cpu) +
                                 ": the bridge polls its port every 1 ms"},
          {"latency_us", sink["latency_us"]},
          {"sent", writes},
          {"received", sink["received"]},
          {"lost", gaps + after_last},
          {"gaps", gaps},
          {"lost_after_last_received", after_last},
          // The writer's first samples may go out before the reader has matched it; not loss.
          {"before_first_received", first > 0 ? first - 1 : 0},
          {"tap_dropped", source["tap_dropped"]},
          {"duplicates", sink["duplicates"]},
          {"source_task",
           {{"realtime", task["realtime"]},
            {"cpu", task["cpu"]},
            {"ticks", task["ticks"]},
            {"slips", task["slips"]},
            {"slip_pct", task["slip_pct"]},
            {"lateness_us", task["lateness_us"]}}},
          {"steal_pct", steal_pct(source["machine"])}};
}

nlohmann::json raw_path(const LatencyBenchOptions& o) {
  const Pair p = run_pair(o, "pong", "ping", -1);
  const nlohmann::json& ping = p.sender;
  return {{"latency_us", ping["half_round_trip_us"]},
          {"round_trip_us", ping["round_trip_us"]},
          // The same one-way time read as gondola's is: the ping's CLOCK_MONOTONIC stamp to the pong's take.
          {"one_way_by_clock_us", p.receiver["one_way_us"]},
          {"sent", ping["pings"]},
          // One ping in flight: the rate the round trip allowed (at most --rate), for reading the
          // p50s side by side: the gondola path carried --rate, a stream, all the while.
          {"pings_per_s", ping["pings"].get<double>() / o.seconds},
          {"received", ping["replies"]},
          {"lost", ping["lost"]},
          {"late_replies", ping["late_replies"]},
          {"steal_pct", steal_pct(ping["machine"])}};
}

std::string path_line(const char* label, const nlohmann::json& path) {
  const auto& l = path["latency_us"];
  char line[320];
  std::snprintf(line, sizeof line, "  %-34s p50 %7.1f us  p99 %7.1f us  max %8.1f us   sent %llu  received %llu  lost %llu\n",
                label, l["p50"].get<double>(), l["p99"].get<double>(), l["max"].get<double>(),
                path["sent"].get<unsigned long long>(), path["received"].get<unsigned long long>(),
                path["lost"].get<unsigned long long>());
  return line;
}

}  // namespace

nlohmann::json run_latency_bench(const LatencyBenchOptions& o) {
  nlohmann::json report = {{"bench", "latency"},         {"rate_hz", o.rate_hz}, {"seconds_per_path", o.seconds},
                           {"dds_domain", o.domain},      {"qos_file", o.qos_file}, {"measured", kMeasured},
                           {"machine", machine_description()}};
  report["gondola"] = gondola_path(o, -1);
  if (o.pinned_cpu >= 0) report["gondola_pinned"] = gondola_path(o, o.pinned_cpu);
  report["raw"] = raw_path(o);
  const double gondola_p50 = report["gondola"]["latency_us"]["p50"], raw_p50 = report["raw"]["latency_us"]["p50"];
  const double ratio = raw_p50 > 0 ? gondola_p50 / raw_p50 : 0.0;
  const uint64_t lost = report["gondola"]["lost"];
  report["ratio_p50"] = ratio;
  report["bar"] = {{"ratio_p50_at_most", kLatencyRatioBar},
                   {"ratio_met", ratio > 0 && ratio <= kLatencyRatioBar},
                   {"lost_at_most", 0},
                   {"lost_met", lost == 0}};
  return report;
}

std::string latency_summary(const nlohmann::json& r) {
  char head[320];
  std::snprintf(head, sizeof head,
                "gondola bench latency: %.0f Hz, %.1f s per path, DDS domain %d. One-way: the source's port write to "
                "the sink's input port\n(as the sink's bridge hands the sample over, not at the sink's next step); raw: "
                "half a plain Fast DDS round trip\n",
                r["rate_hz"].get<double>(), r["seconds_per_path"].get<double>(), r["dds_domain"].get<int>());
  std::string out = head;
  out += path_line("gondola (unpinned, doorbell)", r["gondola"]);
  if (r.contains("gondola_pinned")) {
    const std::string label = "gondola (pinned CPU " + std::to_string(r["gondola_pinned"]["source_task"]["cpu"].get<int>()) +
                              ", 1 ms poll)";
    out += path_line(label.c_str(), r["gondola_pinned"]);
  }
  out += path_line("raw Fast DDS ping-pong (RTT/2)", r["raw"]);
  char pace[160];
  std::snprintf(pace, sizeof pace, "  (raw: one ping in flight, %.0f a second; gondola: a stream at %.0f Hz)\n",
                r["raw"]["pings_per_s"].get<double>(), r["rate_hz"].get<double>());
  out += pace;
  const auto& bar = r["bar"];
  char tail[240];
  std::snprintf(tail, sizeof tail, "  gondola/raw at p50: %.2f (bar: at most %.1f, %s); gondola lost %llu (bar: 0, %s)\n",
                r["ratio_p50"].get<double>(), bar["ratio_p50_at_most"].get<double>(),
                bar["ratio_met"].get<bool>() ? "met" : "NOT met", r["gondola"]["lost"].get<unsigned long long>(),
                bar["lost_met"].get<bool>() ? "met" : "NOT met");
  return out + tail;
}

}  // namespace gondola::process

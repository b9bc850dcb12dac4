#include <unistd.h>

#include <algorithm>
#include <cstdio>
#include <fstream>
#include <thread>

#include "runtime/process/bench_gaps.hpp"
#include "runtime/process/bench_latency.hpp"
#include "runtime/process/bench_latency_peer.hpp"
#include "runtime/process/bench_steal.hpp"
#include "runtime/process/bench_timing.hpp"
#include "app/cli.hpp"
#include "app/commands.hpp"

namespace gondola::app {

using process::run_timing_probe;
using process::TimingProbeOptions;
using process::GapOptions;
using process::run_gap_probe;
using process::StealOptions;
using process::run_cpu_thief;

namespace {

int cpu_option(const cli::Args& args, long fallback) {
  const long cpus = std::max(1L, static_cast<long>(std::thread::hardware_concurrency()));
  return static_cast<int>(args.integer_in("--cpu", fallback, -1, cpus - 1));  // -1: any CPU
}

void print(const nlohmann::json& j, bool json) { std::printf("%s\n", json ? j.dump().c_str() : j.dump(2).c_str()); }

int timing(const std::vector<std::string>& argv) {
  cli::Args args(argv, {"--json"}, {"--rate", "--seconds", "--priority", "--cpu", "--spin-us"});
  TimingProbeOptions o;
  o.rate_hz = args.number_in("--rate", 13000, 0.1, 100000);
  o.seconds = args.number_in("--seconds", 10, 0.01, 86400);
  o.priority = static_cast<int>(args.integer_in("--priority", 80, 1, 99));  // SCHED_FIFO's range
  o.cpu = cpu_option(args, -1);
  o.spin_us = args.number_in("--spin-us", 20, 0, 1000);
  if (!args.flag("--json")) std::fprintf(stderr, "timing probe: %.0f Hz for %.1f s ...\n", o.rate_hz, o.seconds);
  print(run_timing_probe(o), args.flag("--json"));
  return 0;
}

int steal(const std::vector<std::string>& argv) {
  cli::Args args(argv, {"--json", "--regular"}, {"--cpu", "--burst-ms", "--every-ms", "--seconds"});
  StealOptions o;
  o.cpu = cpu_option(args, 1);
  if (o.cpu < 0) throw cli::UsageError("--cpu: the thief takes one CPU; expected 0.." +
                                       std::to_string(std::thread::hardware_concurrency() - 1));
  o.every_ms = args.number_in("--every-ms", 50, 1, 60000);
  // At most half of each interval: a real-time thread busier than that meets the kernel's RT throttling.
  o.burst_ms = args.number_in("--burst-ms", 3, 0.01, o.every_ms / 2);
  o.seconds = args.number_in("--seconds", 10, 0.01, 86400);
  o.jitter = !args.flag("--regular");
  if (!args.flag("--json"))
    std::fprintf(stderr, "taking CPU %d for %.2f ms every %.1f ms for %.1f s ...\n", o.cpu, o.burst_ms, o.every_ms,
                 o.seconds);
  print(run_cpu_thief(o), args.flag("--json"));
  return 0;
}

int gaps(const std::vector<std::string>& argv) {
  cli::Args args(argv, {"--json"}, {"--cpu", "--seconds", "--threshold-us"});
  GapOptions o;
  o.cpu = cpu_option(args, 1);
  if (o.cpu < 0) throw cli::UsageError("--cpu: the probe watches one CPU; expected 0.." +
                                       std::to_string(std::thread::hardware_concurrency() - 1));
  o.seconds = args.number_in("--seconds", 2, 0.01, 60);
  o.threshold_us = args.number_in("--threshold-us", 5, 0.1, 1e6);
  if (!args.flag("--json")) std::fprintf(stderr, "watching CPU %d for %.1f s ...\n", o.cpu, o.seconds);
  print(run_gap_probe(o), args.flag("--json"));
  return 0;
}

// What both `latency` and its peers accept, checked alike.
struct LatencyCommon {
  double rate_hz, seconds;
  int domain;
  std::string qos_file;
};

LatencyCommon latency_common(const cli::Args& args) {
  LatencyCommon c;
  c.rate_hz = args.number_in("--rate", 13000, 1, 100000);  // 100 kHz: the deployment schema's ceiling
  c.seconds = args.number_in("--seconds", 10, 0.1, 3600);
  // A domain of its own per run by default, so that two benches side by side never meet.
  c.domain = static_cast<int>(args.integer_in("--domain", 100 + getpid() % 80, 0, 232));
  c.qos_file = args.get_or("--qos", "deploy/qos.xml");
  if (!std::ifstream(c.qos_file))
    throw cli::UsageError("--qos " + c.qos_file +
                          ": cannot be read (the Fast DDS profiles both paths use; run from the source tree's top "
                          "directory, or give --qos PATH/deploy/qos.xml)");
  return c;
}

int latency(const std::vector<std::string>& argv) {
  cli::Args args(argv, {"--json", "--pinned"}, {"--rate", "--seconds", "--domain", "--qos", "--cpu"});
  if (!args.positional().empty()) throw cli::UsageError("unexpected argument '" + args.positional().front() + "'");
  const LatencyCommon c = latency_common(args);
  process::LatencyBenchOptions o;
  o.rate_hz = c.rate_hz;
  o.seconds = c.seconds;
  o.domain = c.domain;
  o.qos_file = c.qos_file;
  o.gondola_exe = "/proc/self/exe";
  if (args.get("--cpu") && !args.flag("--pinned")) throw cli::UsageError("--cpu is the pinned path's CPU: add --pinned");
  if (args.flag("--pinned")) {
    const long cpus = static_cast<long>(std::thread::hardware_concurrency());
    if (cpus < 2) throw cli::UsageError("--pinned: a CPU of its own for the source needs a second CPU; this machine has one");
    o.pinned_cpu = static_cast<int>(args.integer_in("--cpu", cpus - 1, 0, cpus - 1));
  }
  std::fprintf(stderr, "latency bench: %.0f Hz, %.1f s for each of %d paths, DDS domain %d ...\n", o.rate_hz, o.seconds,
               o.pinned_cpu >= 0 ? 3 : 2, o.domain);
  const nlohmann::json report = process::run_latency_bench(o);
  std::fprintf(stderr, "%s", process::latency_summary(report).c_str());
  print(report, args.flag("--json"));
  return 0;
}

// Hidden: one side of `latency`, started by it (bench_latency_peer.hpp); its JSON on stdout.
int latency_peer(const std::vector<std::string>& argv) {
  cli::Args args(argv, {}, {"--rate", "--seconds", "--domain", "--qos", "--cpu"});
  const auto role = args.positional().size() == 1 ? process::latency_role(args.positional()[0]) : std::nullopt;
  if (!role) throw cli::UsageError("latency-peer is started by `gondola bench latency`: expected one role, source, sink, ping or pong");
  const LatencyCommon c = latency_common(args);
  process::LatencyPeerOptions o;
  o.role = *role;
  o.rate_hz = c.rate_hz;
  o.seconds = c.seconds;
  o.domain = c.domain;
  o.qos_file = c.qos_file;
  o.cpu = cpu_option(args, -1);
  std::printf("%s\n", process::run_latency_peer(o).dump().c_str());
  return 0;
}

}  // namespace

int cmd_bench(const std::vector<std::string>& argv) {
  const std::string probe = argv.empty() ? "" : argv[0];
  const std::vector<std::string> rest(argv.begin() + (argv.empty() ? 0 : 1), argv.end());
  if (probe == "timing") return timing(rest);
  if (probe == "steal") return steal(rest);
  if (probe == "gaps") return gaps(rest);
  if (probe == "latency") return latency(rest);
  if (probe == "latency-peer") return latency_peer(rest);
  throw cli::UsageError("expected a probe name: timing, gaps, steal or latency");
}

}  // namespace gondola::app

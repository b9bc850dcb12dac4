#include <algorithm>
#include <cstdio>
#include <thread>

#include "app/bench_timing.hpp"
#include "app/cli.hpp"
#include "app/commands.hpp"

namespace gondola::app {

int cmd_bench(const std::vector<std::string>& argv) {
  cli::Args args(argv, {"--json"}, {"--rate", "--seconds", "--priority", "--cpu", "--spin-us"});
  if (args.positional().size() != 1 || args.positional()[0] != "timing")
    throw cli::UsageError("expected a probe name: timing");
  TimingProbeOptions o;
  o.rate_hz = args.number_in("--rate", 13000, 0.1, 100000);
  o.seconds = args.number_in("--seconds", 10, 0.01, 86400);
  o.priority = static_cast<int>(args.integer_in("--priority", 80, 1, 99));  // SCHED_FIFO's range
  const long cpus = std::max(1L, static_cast<long>(std::thread::hardware_concurrency()));
  o.cpu = static_cast<int>(args.integer_in("--cpu", -1, -1, cpus - 1));  // -1: any CPU
  o.spin_us = args.number_in("--spin-us", 20, 0, 1000);
  if (!args.flag("--json")) std::fprintf(stderr, "timing probe: %.0f Hz for %.1f s ...\n", o.rate_hz, o.seconds);
  const auto j = run_timing_probe(o);
  if (args.flag("--json")) {
    std::printf("%s\n", j.dump().c_str());
  } else {
    std::printf("%s\n", j.dump(2).c_str());
  }
  return 0;
}

}  // namespace gondola::app

// `gondola topic list | echo TOPIC | hz TOPIC`: a running deployment's topics, as `ros2 topic`
// shows a ROS graph's. Discovery and reading live in runtime/dds/tools.hpp; this file parses and prints.
#include <cinttypes>
#include <cstdio>
#include <map>

#include "app/cli.hpp"
#include "app/commands.hpp"
#include "runtime/process/runner.hpp"
#include "app/tool_domain.hpp"
#include "runtime/clock.hpp"
#include "runtime/dds/rate_meter.hpp"
#include "runtime/dds/tools.hpp"

namespace gondola::app {

using process::install_stop_handlers;
using process::stop_requested;
namespace {

// "sim" or "fast, frame(2)": the processes behind a topic's endpoints.
std::string processes_of(const std::vector<dds::EndpointInfo>& endpoints) {
  if (endpoints.empty()) return "-";
  std::map<std::string, int> count;
  for (const auto& e : endpoints) ++count[e.participant];
  std::string out;
  for (const auto& [name, n] : count) {
    if (!out.empty()) out += ", ";
    out += name;
    if (n > 1) {
      out += '(';
      out += std::to_string(n);
      out += ')';
    }
  }
  return out;
}

std::string reliability_of(const dds::TopicInfo& t) {
  bool reliable = false, best_effort = false;
  for (const auto& e : t.writers) (e.reliable ? reliable : best_effort) = true;
  if (t.writers.empty())
    for (const auto& e : t.readers) (e.reliable ? reliable : best_effort) = true;
  return reliable && best_effort ? "mixed" : (reliable ? "reliable" : "best-effort");
}

int topic_list(const std::vector<std::string>& argv) {
  cli::Args args(argv, {"--verbose"}, with_domain_options({"--seconds"}));
  if (!args.positional().empty()) throw cli::UsageError("unexpected argument " + args.positional()[0]);
  const dds::Domain domain = tool_domain(args, kWatchingIdentity);
  const double seconds = args.number_in("--seconds", 3.0, 0.1, 600.0);
  const auto topics = dds::discover_topics(domain, seconds);
  if (topics.empty()) {
    std::fprintf(stderr, "no topics on domain %d within %g s (is the deployment running, on this domain?)\n", domain.id,
                 seconds);
    return 1;
  }
  std::size_t wn = 5, wt = 4, ww = 7;
  for (const auto& t : topics) {
    wn = std::max(wn, t.name.size());
    wt = std::max(wt, t.type.size());
    ww = std::max(ww, processes_of(t.writers).size());
  }
  const int n = static_cast<int>(wn), ty = static_cast<int>(wt), w = static_cast<int>(ww);
  std::printf("%-*s  %-*s  %-11s  %-*s  %s\n", n, "topic", ty, "type", "qos", w, "writers", "readers");
  for (const auto& t : topics) {
    std::printf("%-*s  %-*s  %-11s  %-*s  %s\n", n, t.name.c_str(), ty, t.type.c_str(), reliability_of(t).c_str(), w,
                processes_of(t.writers).c_str(), processes_of(t.readers).c_str());
    if (!args.flag("--verbose")) continue;
    for (const auto* side : {&t.writers, &t.readers})
      for (const auto& e : *side)
        std::printf("    %s %s %s (%s)\n", side == &t.writers ? "writer" : "reader", e.guid.c_str(),
                    e.participant.c_str(), e.reliable ? "reliable" : "best-effort");
  }
  return 0;
}

int topic_echo(const std::vector<std::string>& argv) {
  cli::Args args(argv, {}, with_domain_options({"--count", "--seconds", "--discovery"}));
  if (args.positional().size() != 1) throw cli::UsageError("expected one topic name, e.g. plant/pointing (gondola topic list shows them)");
  const dds::Domain domain = tool_domain(args, kWatchingIdentity);
  const long count = args.integer_in("--count", 0, 0, 1'000'000'000);  // 0: no limit
  const double seconds = args.number_in("--seconds", 0.0, 0.0, 1e7);
  const double discovery_s = args.number_in("--discovery", 5.0, 0.1, 600.0);
  install_stop_handlers();
  dds::TopicSubscription sub(domain, args.positional()[0], discovery_s);
  const int64_t end_ns = seconds > 0 ? monotonic_ns() + static_cast<int64_t>(seconds * 1e9) : INT64_MAX;
  long printed = 0;
  dds::TopicSample s;
  while (!stop_requested() && (count == 0 || printed < count) && monotonic_ns() < end_ns) {
    if (!sub.next(s, 0.1)) continue;
    std::printf("%s\n", s.json.c_str());
    std::fflush(stdout);
    ++printed;
  }
  return 0;
}

// Intervals in the unit that shows them: microseconds below a millisecond (a 13 kHz topic).
std::string interval_text(double s) {
  char buf[32];
  if (s < 1e-3) {
    std::snprintf(buf, sizeof buf, "%.1f us", s * 1e6);
  } else {
    std::snprintf(buf, sizeof buf, "%.3f ms", s * 1e3);
  }
  return buf;
}

void print_rate(const char* label, const dds::RateSummary& r) {
  if (r.intervals == 0) {
    std::printf("%s: %" PRIu64 " received in %.1f s, no interval to measure; lost %" PRIu64 "\n", label, r.received,
                r.seconds, r.lost);
  } else {
    std::printf("%s: rate %.2f Hz  interval min %s max %s std %s  received %" PRIu64 " lost %" PRIu64, label,
                r.rate_hz, interval_text(r.interval_min_s).c_str(), interval_text(r.interval_max_s).c_str(),
                interval_text(r.interval_std_s).c_str(), r.received, r.lost);
    if (r.duplicates) std::printf(" duplicates %" PRIu64, r.duplicates);
    if (r.restarts) std::printf(" writer restarts %" PRIu64, r.restarts);
    std::printf("\n");
  }
  std::fflush(stdout);
}

int topic_hz(const std::vector<std::string>& argv) {
  cli::Args args(argv, {}, with_domain_options({"--seconds", "--discovery"}));
  if (args.positional().size() != 1) throw cli::UsageError("expected one topic name, e.g. plant/pointing (gondola topic list shows them)");
  const dds::Domain domain = tool_domain(args, kWatchingIdentity);
  const double seconds = args.number_in("--seconds", 0.0, 0.0, 1e7);
  const double discovery_s = args.number_in("--discovery", 5.0, 0.1, 600.0);
  install_stop_handlers();
  dds::TopicSubscription sub(domain, args.positional()[0], discovery_s);
  const int64_t start = monotonic_ns();
  const int64_t end_ns = seconds > 0 ? start + static_cast<int64_t>(seconds * 1e9) : INT64_MAX;
  dds::RateMeter meter(start);
  int64_t next_print = start + 1'000'000'000;
  dds::TopicSample s;
  while (!stop_requested()) {
    const int64_t now = monotonic_ns();
    if (now >= next_print) {
      print_rate("last 1 s", meter.take_window(now));
      next_print += 1'000'000'000;
    }
    if (now >= end_ns) break;
    const int64_t until = std::min(next_print, end_ns);
    if (sub.next(s, static_cast<double>(until - now) * 1e-9, false))
      meter.add(s.arrival_ns, s.writer.data(), s.writer.size(), s.has_seq, s.seq);
  }
  print_rate("total", meter.total(monotonic_ns()));
  return 0;
}

}  // namespace

int cmd_topic(const std::vector<std::string>& argv) {
  if (argv.empty()) throw cli::UsageError("expected list, echo TOPIC or hz TOPIC");
  const std::vector<std::string> rest(argv.begin() + 1, argv.end());
  if (argv[0] == "list") return topic_list(rest);
  if (argv[0] == "echo") return topic_echo(rest);
  if (argv[0] == "hz") return topic_hz(rest);
  throw cli::UsageError("unknown topic command " + argv[0] + "; expected list, echo or hz");
}

}  // namespace gondola::app

// `gondola replay DIR --domain N [--speed X] [--from T --to T]`: an archive (gondola record) back
// onto DDS with its own types, at its recorded spacing.
#include <time.h>

#include <algorithm>
#include <cinttypes>
#include <cstdio>
#include <memory>
#include <set>
#include <string>

#include "app/cli.hpp"
#include "app/commands.hpp"
#include "app/tool_domain.hpp"
#include "ground/archive/dirfile_reader.hpp"
#include "runtime/clock.hpp"
#include "runtime/dds/telemetry_feed.hpp"
#include "runtime/process/runner.hpp"

namespace gondola::app {

using process::install_stop_handlers;
using process::stop_requested;

namespace {

// Sleeps until CLOCK_MONOTONIC reaches `deadline_ns`, waking every 100 ms to see a stop request.
void sleep_until(int64_t deadline_ns) {
  while (!stop_requested()) {
    const int64_t now = monotonic_ns();
    if (now >= deadline_ns) return;
    const int64_t until = std::min(deadline_ns, now + 100'000'000);
    timespec ts{static_cast<time_t>(until / 1'000'000'000), static_cast<long>(until % 1'000'000'000)};
    clock_nanosleep(CLOCK_MONOTONIC, TIMER_ABSTIME, &ts, nullptr);
  }
}

// "40.3": seconds as an operator types them back.
std::string seconds_text(double s) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.1f", s);
  return buf;
}

}  // namespace

int cmd_replay(const std::vector<std::string>& argv) {
  cli::Args args(argv, {}, with_domain_options({"--speed", "--from", "--to", "--wait", "--progress"}));
  if (args.positional().size() != 1)
    throw cli::UsageError("expected one archive directory (what gondola record DIR wrote)");
  const double speed = args.number_in("--speed", 1.0, 0.01, 1000.0);
  const double wait_s = args.number_in("--wait", 5.0, 0.0, 600.0);
  const double progress_s = args.number_in("--progress", 5.0, 0.5, 3600.0);
  const dds::Domain domain = tool_domain(args, kCommandingIdentity);
  std::unique_ptr<ground::archive::DirfileArchive> archive;
  try {
    archive = std::make_unique<ground::archive::DirfileArchive>(args.positional()[0]);
  } catch (const std::runtime_error& e) {
    throw cli::UsageError(e.what());
  }
  const auto& all = archive->samples();
  if (all.empty()) throw cli::UsageError("archive " + args.positional()[0] + " holds no samples");
  const double length_s = static_cast<double>(archive->last_utc_ns() - archive->first_utc_ns()) * 1e-9;
  const double from_s = args.number_in("--from", 0.0, 0.0, 1e9);
  const double to_s = args.number_in("--to", length_s, 0.0, 1e9);
  if (from_s > length_s)
    throw cli::UsageError("--from " + args.get_or("--from", "") + " is beyond the archive's end: it lasts " +
                          seconds_text(length_s) + " s (--from and --to count from its start)");
  if (to_s <= from_s)
    throw cli::UsageError("--to " + args.get_or("--to", "") + " must be after --from " + seconds_text(from_s) +
                          " (seconds from the archive's start)");
  const int64_t from_ns = archive->first_utc_ns() + static_cast<int64_t>(from_s * 1e9);
  const int64_t to_ns = archive->first_utc_ns() + static_cast<int64_t>(to_s * 1e9);
  const auto first = std::lower_bound(all.begin(), all.end(), from_ns,
                                      [](const dds::FlatSample& s, int64_t t) { return s.arrival_utc_ns < t; });
  const auto last = std::upper_bound(first, all.end(), to_ns,
                                     [](int64_t t, const dds::FlatSample& s) { return t < s.arrival_utc_ns; });
  if (first == last)
    throw cli::UsageError("no sample between " + seconds_text(from_s) + " s and " + seconds_text(to_s) +
                          " s of the archive (it lasts " + seconds_text(length_s) + " s)");

  install_stop_handlers();
  dds::TelemetryPublisher publisher(domain, "gondola replay");
  std::set<std::string> declared, refused;
  for (auto it = first; it != last; ++it) {
    const dds::TopicLayout& layout = *it->layout;
    if (declared.count(layout.topic) || refused.count(layout.topic)) continue;
    try {
      publisher.declare(layout);
      declared.insert(layout.topic);
    } catch (const std::runtime_error& e) {
      refused.insert(layout.topic);
      std::fprintf(stderr, "replay: skipping %s: %s\n", layout.topic.c_str(), e.what());
    }
  }
  if (declared.empty()) throw std::runtime_error("no topic of the archive can be published by this build");

  // A replay into the void is lost: wait (up to --wait) for a reader of every topic.
  const int64_t wait_until = monotonic_ns() + static_cast<int64_t>(wait_s * 1e9);
  std::size_t with_readers = 0;
  while (!stop_requested()) {
    with_readers = std::count_if(declared.begin(), declared.end(),
                                 [&](const std::string& t) { return publisher.matched_readers(t) > 0; });
    if (with_readers == declared.size() || monotonic_ns() >= wait_until) break;
    sleep_until(monotonic_ns() + 20'000'000);
  }
  std::fprintf(stderr, "replay: %s, %.1f s to %.1f s of %.1f s at speed %g on domain %d: %zu topics, %zu with readers\n",
               args.positional()[0].c_str(), from_s, to_s, length_s, speed, domain.id, declared.size(), with_readers);

  const int64_t t0 = first->arrival_utc_ns;
  const int64_t start = monotonic_ns();
  int64_t next_progress = start + static_cast<int64_t>(progress_s * 1e9);
  uint64_t published = 0;
  for (auto it = first; it != last && !stop_requested(); ++it) {
    if (!declared.count(it->layout->topic)) continue;
    sleep_until(start + static_cast<int64_t>(static_cast<double>(it->arrival_utc_ns - t0) / speed));
    if (stop_requested()) break;
    publisher.publish(it->layout->topic, it->numbers, it->texts);
    ++published;
    if (const int64_t now = monotonic_ns(); now >= next_progress) {
      std::fprintf(stderr, "replay: %.1f s of the archive, %" PRIu64 " samples\n",
                   from_s + static_cast<double>(it->arrival_utc_ns - t0) * 1e-9, published);
      next_progress += static_cast<int64_t>(progress_s * 1e9);
    }
  }
  // Reliable readers may still ask for a repair of the last samples before the writers go.
  sleep_until(monotonic_ns() + 500'000'000);
  std::fprintf(stderr, "replay: done, %" PRIu64 " samples of %zu topics in %.1f s%s\n", published, declared.size(),
               static_cast<double>(monotonic_ns() - start) * 1e-9, stop_requested() ? " (stopped)" : "");
  return 0;
}

}  // namespace gondola::app

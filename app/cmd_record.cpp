// `gondola record --domain N DIR [--seconds S]`: the ground's archive alone, every topic the
// ground reads (ground/ground_topics.hpp) as a getdata dirfile (ground/archive/).
#include <cinttypes>
#include <cstdio>
#include <memory>

#include "app/cli.hpp"
#include "app/commands.hpp"
#include "app/tool_domain.hpp"
#include "ground/archive/dirfile_recorder.hpp"
#include "ground/ground_topics.hpp"
#include "runtime/clock.hpp"
#include "runtime/dds/telemetry_feed.hpp"
#include "runtime/process/runner.hpp"

namespace gondola::app {

using process::install_stop_handlers;
using process::stop_requested;

namespace {

void print_counts(const char* label, const ground::archive::RecorderCounts& c, double seconds) {
  std::fprintf(stderr,
               "record: %s %.1f s: %zu topics, %zu streams, %zu fields, %" PRIu64 " samples, %.2f MB, %" PRIu64
               " text changes, %" PRIu64 " events\n",
               label, seconds, c.topics, c.streams, c.fields, c.samples, static_cast<double>(c.bytes) / 1e6,
               c.text_changes, c.events);
}

}  // namespace

int cmd_record(const std::vector<std::string>& argv) {
  cli::Args args(argv, {}, with_domain_options({"--seconds", "--progress"}));
  if (args.positional().size() != 1)
    throw cli::UsageError("expected one archive directory (new or empty), e.g. gondola record --domain 51 flight-001");
  const dds::Domain domain = tool_domain(args, kWatchingIdentity);
  const double seconds = args.number_in("--seconds", 0.0, 0.0, 1e7);  // 0: until SIGINT/SIGTERM
  const double progress_s = args.number_in("--progress", 5.0, 0.5, 3600.0);
  std::unique_ptr<ground::archive::DirfileRecorder> made;
  try {
    made = std::make_unique<ground::archive::DirfileRecorder>(args.positional()[0]);
  } catch (const std::runtime_error& e) {
    throw cli::UsageError(e.what());  // an archive that exists, or a directory that cannot be made
  }
  ground::archive::DirfileRecorder& recorder = *made;
  install_stop_handlers();
  dds::TelemetryFeed feed(domain, "gondola record", ground::ground_reads, [](const std::string& topic, const std::string& why) {
    std::fprintf(stderr, "record: skipping %s: %s\n", topic.c_str(), why.c_str());
  });
  std::fprintf(stderr, "record: domain %d into %s%s\n", domain.id, recorder.dir().c_str(),
               seconds > 0 ? "" : " until SIGINT");
  const int64_t start = monotonic_ns();
  const int64_t end_ns = seconds > 0 ? start + static_cast<int64_t>(seconds * 1e9) : INT64_MAX;
  int64_t next_progress = start + static_cast<int64_t>(progress_s * 1e9);
  while (!stop_requested() && monotonic_ns() < end_ns) {
    feed.poll([&](const dds::FlatSample& s) { recorder.record(s); }, 0.05);
    if (const int64_t now = monotonic_ns(); now >= next_progress) {
      print_counts("after", recorder.counts(), static_cast<double>(now - start) * 1e-9);
      next_progress += static_cast<int64_t>(progress_s * 1e9);
    }
  }
  recorder.close();
  const auto counts = recorder.counts();
  print_counts("done,", counts, static_cast<double>(monotonic_ns() - start) * 1e-9);
  if (!counts.first_error.empty()) {
    std::fprintf(stderr, "record: writing the archive failed: %s\n", counts.first_error.c_str());
    return 1;
  }
  if (counts.refused) std::fprintf(stderr, "record: %" PRIu64 " samples refused (a layout changed)\n", counts.refused);
  return 0;
}

}  // namespace gondola::app

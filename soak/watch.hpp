#pragma once
// What a soak sees of a running deployment from one host: `gondola soak-watch`, started by the
// soak in each network namespace, subscribes to the topics of `soak_signals()` and writes one
// JSON line per thing worth knowing, stamped with CLOCK_MONOTONIC (the same clock in every
// namespace of the machine, and the clock the soak's fault log uses):
//   {"t":..., "topic":..., "key":..., "what":"change",   "values":{...}}  a watched field changed
//   {"t":..., "topic":..., "key":..., "what":"sample",   "values":{...}}  every sample (events)
//   {"t":..., "topic":..., "key":..., "what":"periodic", "values":{...}}  every every_s (the score)
//   {"t":..., "topic":..., "key":..., "what":"stale"} / "fresh"          no sample for stale_after_s, and back
// The key tells writers of a shared topic apart (a heartbeat's process_name).
#include <string>
#include <vector>

#include "runtime/dds/domain.hpp"

namespace gondola::soak {

struct WatchedTopic {
  std::string topic;
  std::vector<std::string> key_fields;  // JSON paths ("process_name"); empty: one key
  std::vector<std::string> fields;      // JSON paths logged ("header.seq" style)
  double stale_after_s = 0;             // 0: never stale
  bool every_sample = false;            // log each sample; else only changes of `fields`
  double every_s = 0;                   // > 0: also log the fields this often
  std::string min_severity_field;       // with every_sample: log only if this field >= 2 (warnings)
  bool on_change = true;                // log when a field changes (false: every_s alone)
};

struct WatchOptions {
  dds::Domain domain;
  std::string out_file;
  double duration_s = 60;
  double discovery_s = 30;  // how long a topic may take to appear
  std::vector<WatchedTopic> topics;
};

// Runs for duration_s (or until SIGINT/SIGTERM); returns the number of lines written. A topic
// that never appears is written as {"what":"missing"} and watched no further.
long run_watch(const WatchOptions& options);

}  // namespace gondola::soak

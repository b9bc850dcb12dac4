#pragma once
// The ground station's view of a domain (ground/): every topic it wants, read with its own type
// and flattened into named numbers and texts, and the way back onto DDS for a replay. No Fast DDS
// type appears here, so ground/ never talks to DDS itself.
#include <cstdint>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "runtime/dds/domain.hpp"

namespace gondola::dds {

// One topic's members in IDL order, flattened with dotted paths ("header.seq", "rate_dps",
// "links[3]"): numbers are every integer, boolean, octet, enum and floating-point member (as a
// double: exact for every integer below 2^53), texts every char array (up to its first NUL).
struct TopicLayout {
  std::string topic;
  std::string type;
  bool reliable = false;  // as its writers write it
  std::vector<std::string> numbers;
  std::vector<std::string> texts;
};

struct FlatSample {
  const TopicLayout* layout = nullptr;  // owned by the feed, lives as long as it
  std::vector<double> numbers;          // one per layout->numbers
  std::vector<std::string> texts;       // one per layout->texts
  std::string writer_process;           // the participant (process) name of the writer, "" if not yet known
  int64_t arrival_ns = 0;               // CLOCK_MONOTONIC when taken
  int64_t arrival_utc_ns = 0;           // CLOCK_REALTIME when taken (archive time)
};

// Subscribes to every topic `wanted` accepts as discovery finds it (its type from the registered
// TypeObjects: a topic whose type this build does not know is skipped and reported once through
// `on_skipped`), best effort unless every writer is reliable.
class TelemetryFeed {
 public:
  using Wanted = std::function<bool(const std::string& topic)>;
  using Skipped = std::function<void(const std::string& topic, const std::string& why)>;
  TelemetryFeed(const Domain& domain, const std::string& participant_name, Wanted wanted, Skipped on_skipped = {});
  ~TelemetryFeed();
  TelemetryFeed(const TelemetryFeed&) = delete;
  TelemetryFeed& operator=(const TelemetryFeed&) = delete;

  // Subscribes to what discovery found since the last call, then hands every sample waiting on
  // any topic to `on_sample`, waiting up to `timeout_s` for the first. Returns how many it handed.
  std::size_t poll(const std::function<void(const FlatSample&)>& on_sample, double timeout_s);
  // Every topic subscribed so far, in the order they were subscribed.
  std::vector<const TopicLayout*> layouts() const;
  // The process names discovery sees on the domain now (a lost process drops out at its lease).
  std::vector<std::string> processes() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

// Publishes flat samples back onto DDS with their own types (gondola replay).
class TelemetryPublisher {
 public:
  TelemetryPublisher(const Domain& domain, const std::string& participant_name);
  ~TelemetryPublisher();
  TelemetryPublisher(const TelemetryPublisher&) = delete;
  TelemetryPublisher& operator=(const TelemetryPublisher&) = delete;

  // A writer for `layout.topic`; throws std::runtime_error naming the type if this build has no
  // TypeObject of it, or if a member of the layout is not in the type.
  void declare(const TopicLayout& layout);
  // One sample of a declared topic; members the layout lacks keep their defaults.
  void publish(const std::string& topic, const std::vector<double>& numbers, const std::vector<std::string>& texts);
  // Readers matched on `topic` now (a replay waits for its audience before it starts).
  int matched_readers(const std::string& topic) const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace gondola::dds

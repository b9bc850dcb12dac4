// TelemetryFeed (telemetry_feed.hpp): the ground station's readers, one per wanted topic, made as
// discovery finds the topics, each sample flattened (dynamic_flat.hpp).
#include "runtime/dds/telemetry_feed.hpp"

#include <chrono>
#include <cstring>
#include <set>
#include <thread>

#include <fastdds/dds/domain/DomainParticipant.hpp>
#include <fastdds/dds/subscriber/DataReader.hpp>
#include <fastdds/dds/subscriber/SampleInfo.hpp>
#include <fastrtps/types/DynamicDataFactory.h>
#include <fastrtps/types/DynamicPubSubType.h>

#include "runtime/clock.hpp"
#include "runtime/dds/discovery.hpp"
#include "runtime/dds/dynamic_flat.hpp"
#include "runtime/dds/dynamic_json.hpp"
#include "runtime/dds/glue.hpp"

namespace gondola::dds {

namespace {
// A ground process is descheduled now and then; the history should hold what arrives meanwhile
// (the fastest telemetry topic is 120 Hz: a second of it), so what it misses is the link's loss.
constexpr int kHistoryDepth = 256;
constexpr int kMaxSamplesPerPoll = 4096;

struct TopicReader {
  TopicLayout layout;
  ftypes::DynamicType_ptr type;
  fdds::DataReader* reader = nullptr;
  ftypes::DynamicData* data = nullptr;
};
}  // namespace

struct TelemetryFeed::Impl {
  Impl(const Domain& domain, const std::string& name, Wanted w, Skipped s)
      : p(domain, name), wanted(std::move(w)), skipped(std::move(s)) {
    register_type_objects();
  }
  ~Impl() {
    // The readers go first (with the participant's entities), then the samples they filled.
    p.participant.raw()->delete_contained_entities();
    for (auto& r : readers) ftypes::DynamicDataFactory::get_instance()->delete_data(r->data);
  }

  void subscribe_new() {
    const uint64_t changes = p.catalog.changes();
    if (changes == seen_changes) return;
    seen_changes = changes;
    for (const TopicInfo& t : p.catalog.topics()) {
      if (t.writers.empty() || subscribed.count(t.name) || refused.count(t.name) || !wanted(t.name)) continue;
      auto r = std::make_unique<TopicReader>();
      r->type = dynamic_type_of(t.type);
      if (!r->type) {
        refused.insert(t.name);
        if (skipped) skipped(t.name, "carries " + t.type + ", which this build of gondola has no TypeObject for");
        continue;
      }
      r->layout.topic = t.name;
      r->layout.type = t.type;
      r->layout.reliable = true;
      for (const auto& e : t.writers) r->layout.reliable = r->layout.reliable && e.reliable;
      flat_layout(r->type, r->layout.numbers, r->layout.texts);
      auto* pubsub = new ftypes::DynamicPubSubType(r->type);
      fdds::TypeSupport ts(pubsub);
      // As the generated types (glue.cpp): legacy TypeObject only, no XTypes TypeInformation.
      ts->auto_fill_type_information(false);
      ts->auto_fill_type_object(true);
      r->reader = p.participant.reader(t.name, ts, r->layout.reliable, kHistoryDepth);
      r->data = ftypes::DynamicDataFactory::get_instance()->create_data(r->type);
      subscribed.insert(t.name);
      readers.push_back(std::move(r));
    }
  }

  // The process a writer belongs to, from its GUID prefix (the first 12 bytes of the handle).
  std::string process_of(const fdds::SampleInfo& info) {
    eprosima::fastrtps::rtps::GuidPrefix_t prefix;
    std::memcpy(prefix.value, info.publication_handle.value, prefix.size);
    return p.catalog.participant_name(prefix);
  }

  std::size_t take(const std::function<void(const FlatSample&)>& on_sample) {
    std::size_t handed = 0;
    fdds::SampleInfo info;
    for (auto& r : readers) {
      while (handed < kMaxSamplesPerPoll && r->reader->take_next_sample(r->data, &info) == ReturnCode_t::RETCODE_OK) {
        if (!info.valid_data) continue;
        sample.layout = &r->layout;
        sample.arrival_ns = monotonic_ns();
        sample.arrival_utc_ns = wall_ns();
        sample.writer_process = process_of(info);
        flat_values(*r->data, r->type, sample.numbers, sample.texts);
        on_sample(sample);
        ++handed;
      }
    }
    return handed;
  }

  ListeningParticipant p;
  Wanted wanted;
  Skipped skipped;
  uint64_t seen_changes = ~uint64_t{0};
  std::set<std::string> subscribed, refused;
  std::vector<std::unique_ptr<TopicReader>> readers;
  FlatSample sample;  // reused: its vectors keep their capacity
};

TelemetryFeed::TelemetryFeed(const Domain& domain, const std::string& participant_name, Wanted wanted,
                             Skipped on_skipped)
    : impl_(std::make_unique<Impl>(domain, participant_name, std::move(wanted), std::move(on_skipped))) {}

TelemetryFeed::~TelemetryFeed() = default;

std::size_t TelemetryFeed::poll(const std::function<void(const FlatSample&)>& on_sample, double timeout_s) {
  const int64_t deadline = monotonic_ns() + static_cast<int64_t>(timeout_s * 1e9);
  for (;;) {
    impl_->subscribe_new();
    const std::size_t n = impl_->take(on_sample);
    if (n > 0 || monotonic_ns() >= deadline) return n;
    // A WaitSet would need rebuilding as readers come. A nap of 5 ms: the fastest telemetry is
    // 120 Hz, and each wake-up is one more on a host the flight processes may share.
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
}

std::vector<const TopicLayout*> TelemetryFeed::layouts() const {
  std::vector<const TopicLayout*> out;
  for (const auto& r : impl_->readers) out.push_back(&r->layout);
  return out;
}

std::vector<std::string> TelemetryFeed::processes() const { return impl_->p.catalog.participant_names(); }

}  // namespace gondola::dds

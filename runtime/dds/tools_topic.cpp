// discover_topics and TopicSubscription (tools.hpp): what `gondola topic list|echo|hz` read.
#include <cstring>
#include <sstream>

#include <fastdds/dds/domain/DomainParticipant.hpp>
#include <fastdds/dds/subscriber/DataReader.hpp>
#include <fastdds/dds/subscriber/SampleInfo.hpp>
#include <fastrtps/types/DynamicDataFactory.h>
#include <fastrtps/types/DynamicPubSubType.h>

#include "runtime/clock.hpp"
#include "runtime/dds/discovery.hpp"
#include "runtime/dds/dynamic_json.hpp"
#include "runtime/dds/glue.hpp"
#include "runtime/dds/tools.hpp"

namespace gondola::dds {

namespace {
int64_t seconds_ns(double s) { return static_cast<int64_t>(s * 1e9); }

// Room for ~0.3 s of a 13 kHz topic: the tool is an ordinary process, descheduled now and then,
// and what it reports as lost should be the writer's gaps, not its own queue overflowing.
constexpr int kHistoryDepth = 4096;

// Waits until something was found, every participant looks complete and nothing changed for
// `quiet_ns`; or until `deadline_ns`.
void wait_quiet(const TopicCatalog& catalog, int64_t quiet_ns, int64_t deadline_ns) {
  uint64_t seen = catalog.changes();
  int64_t last_change = monotonic_ns();
  poll_until(
      [&] {
        const uint64_t now_seen = catalog.changes();
        const int64_t now = monotonic_ns();
        if (now_seen != seen) {
          seen = now_seen;
          last_change = now;
        }
        return now - last_change >= quiet_ns && !catalog.topics().empty() && catalog.participants_complete();
      },
      deadline_ns);
}
}  // namespace

std::vector<TopicInfo> discover_topics(const Domain& domain, double max_seconds, double quiet_seconds) {
  ListeningParticipant p(domain, "gondola topic");
  wait_quiet(p.catalog, seconds_ns(quiet_seconds), monotonic_ns() + seconds_ns(max_seconds));
  return p.catalog.topics();
}

namespace {
std::string not_found_text(const std::string& topic, int domain, double seconds, const std::vector<std::string>& seen) {
  std::ostringstream m;
  m << "no topic " << topic << " on domain " << domain << " within " << seconds << " s";
  if (seen.empty()) {
    m << "; no topics at all (is the deployment running, and on --domain " << domain << "?)";
  } else {
    m << "; topics seen, nearest first:";
    for (const auto& s : seen) m << "\n  " << s;
  }
  return m.str();
}
}  // namespace

TopicNotFound::TopicNotFound(const std::string& topic, int domain, double seconds, std::vector<std::string> seen_topics)
    : std::runtime_error(not_found_text(topic, domain, seconds, seen_topics)), seen(std::move(seen_topics)) {}

struct TopicSubscription::Impl {
  Impl(const Domain& domain, const std::string& topic, double discovery_seconds) : p(domain, "gondola topic") {
    register_type_objects();
    std::optional<TopicInfo> info;
    if (!poll_until([&] { return (info = p.catalog.topic(topic)).has_value(); },
                    monotonic_ns() + seconds_ns(discovery_seconds)))
      throw TopicNotFound(topic, p.participant.domain(), discovery_seconds, nearest_topics(p.catalog.topics(), topic));
    type_name = info->type;
    type = dynamic_type_of(type_name);
    if (!type)
      throw std::runtime_error("topic " + topic + " carries " + type_name +
                               ", which this build of gondola has no TypeObject for (built from other idl/?)");
    // A topic with readers only (a command queue nobody writes yet) is read as its readers read
    // it, so that commands others send show up too.
    const auto& side = info->writers.empty() ? info->readers : info->writers;
    reliable = !side.empty();
    for (const auto& e : side) reliable = reliable && e.reliable;
    auto* pubsub = new ftypes::DynamicPubSubType(type);
    fdds::TypeSupport ts(pubsub);
    // As the generated types (glue.cpp): legacy TypeObject only, no XTypes TypeInformation.
    ts->auto_fill_type_information(false);
    ts->auto_fill_type_object(true);
    reader = p.participant.reader(topic, ts, reliable, kHistoryDepth);
    data = ftypes::DynamicDataFactory::get_instance()->create_data(type);
  }
  ~Impl() {
    // The reader goes first (with the participant's entities), then the sample it filled.
    p.participant.raw()->delete_contained_entities();
    ftypes::DynamicDataFactory::get_instance()->delete_data(data);
  }

  ListeningParticipant p;
  std::string type_name;
  ftypes::DynamicType_ptr type;
  bool reliable = false;
  fdds::DataReader* reader = nullptr;
  ftypes::DynamicData* data = nullptr;
};

TopicSubscription::TopicSubscription(const Domain& domain, const std::string& topic, double discovery_seconds)
    : impl_(std::make_unique<Impl>(domain, topic, discovery_seconds)) {}

TopicSubscription::~TopicSubscription() = default;

const std::string& TopicSubscription::type_name() const { return impl_->type_name; }
bool TopicSubscription::reliable() const { return impl_->reliable; }

bool TopicSubscription::next(TopicSample& out, double timeout_s, bool with_json) {
  fdds::SampleInfo info;
  const int64_t deadline = monotonic_ns() + seconds_ns(timeout_s);
  for (;;) {
    while (impl_->reader->take_next_sample(impl_->data, &info) == ReturnCode_t::RETCODE_OK) {
      if (!info.valid_data) continue;
      out.arrival_ns = monotonic_ns();
      out.has_seq = header_seq(*impl_->data, out.seq);
      const eprosima::fastrtps::rtps::octet* handle = info.publication_handle.value;  // 16 bytes (the GUID)
      std::memcpy(out.writer.data(), handle, out.writer.size());
      if (with_json) out.json = to_json(*impl_->data, impl_->type);
      return true;
    }
    const int64_t left = deadline - monotonic_ns();
    if (left <= 0) return false;
    impl_->reader->wait_for_unread_message(
        eprosima::fastrtps::Duration_t(static_cast<int32_t>(left / 1'000'000'000), static_cast<uint32_t>(left % 1'000'000'000)));
  }
}

}  // namespace gondola::dds

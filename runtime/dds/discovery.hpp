#pragma once
// What a participant has heard on its domain: every topic with its type, and the writers and
// readers on it with the participant (process) each belongs to. Filled by the DDS discovery
// callbacks (no data is read), so it also sees topics nobody writes to yet.
#include <cstdint>
#include <functional>
#include <map>
#include <mutex>
#include <optional>
#include <string>

#include <fastdds/dds/domain/DomainParticipantListener.hpp>
#include <fastdds/rtps/common/Guid.h>

#include "runtime/dds/participant.hpp"
#include "runtime/dds/topic_info.hpp"

namespace gondola::dds {

class TopicCatalog final : public eprosima::fastdds::dds::DomainParticipantListener {
 public:
  // Endpoints of this participant (the tool's own) are left out of topics().
  void ignore_participant(const eprosima::fastrtps::rtps::GuidPrefix_t& own);

  std::vector<TopicInfo> topics() const;  // sorted by name
  std::optional<TopicInfo> topic(const std::string& name) const;
  // How many discovery events (new or removed participants and endpoints) so far: a caller waits
  // for this to stop changing.
  uint64_t changes() const;
  // The name a participant announced, "" if it is not (or no longer) known.
  std::string participant_name(const eprosima::fastrtps::rtps::GuidPrefix_t& prefix) const;
  // Every other participant's name now, sorted (a dropped one has left).
  std::vector<std::string> participant_names() const;
  // Whether every other participant seen has announced both a writer and a reader, as every
  // gondola process does (heartbeat out, parameter commands in). One that has not is most likely
  // still in its endpoint exchange, which can take a heartbeat period (3 s) to repair.
  bool participants_complete() const;

  void on_participant_discovery(eprosima::fastdds::dds::DomainParticipant*,
                                eprosima::fastrtps::rtps::ParticipantDiscoveryInfo&& info) override;
  void on_publisher_discovery(eprosima::fastdds::dds::DomainParticipant*,
                              eprosima::fastrtps::rtps::WriterDiscoveryInfo&& info) override;
  void on_subscriber_discovery(eprosima::fastdds::dds::DomainParticipant*,
                               eprosima::fastrtps::rtps::ReaderDiscoveryInfo&& info) override;

 private:
  struct Endpoint {
    std::string topic, type;
    eprosima::fastrtps::rtps::GuidPrefix_t prefix;
    bool writer = false, reliable = false, transient_local = false;
  };
  void endpoint_seen(const eprosima::fastrtps::rtps::GUID_t& guid, bool present, Endpoint e);

  mutable std::mutex mutex_;
  std::map<eprosima::fastrtps::rtps::GuidPrefix_t, std::string> participants_;
  std::map<eprosima::fastrtps::rtps::GUID_t, Endpoint> endpoints_;
  std::optional<eprosima::fastrtps::rtps::GuidPrefix_t> own_;
  uint64_t changes_ = 0;
};

// A tools' participant: hears discovery from its first announcement on, and leaves itself out.
struct ListeningParticipant {
  ListeningParticipant(const Domain& domain, const std::string& name);
  TopicCatalog catalog;  // declared first: it outlives the participant that calls it
  Participant participant;
};

// Polls `done` every few milliseconds until it holds (true) or CLOCK_MONOTONIC passes
// `deadline_ns` (false). For waiting on discovery and matched status, which Fast DDS 2.9 reports
// by counters.
bool poll_until(const std::function<bool()>& done, int64_t deadline_ns);

}  // namespace gondola::dds

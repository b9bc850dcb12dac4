#include "runtime/dds/discovery.hpp"

#include <algorithm>
#include <sstream>
#include <thread>

#include <fastdds/dds/domain/DomainParticipant.hpp>

#include <fastdds/rtps/builtin/data/ReaderProxyData.h>
#include <fastdds/rtps/builtin/data/WriterProxyData.h>
#include <fastdds/rtps/participant/ParticipantDiscoveryInfo.h>
#include <fastdds/rtps/reader/ReaderDiscoveryInfo.h>
#include <fastdds/rtps/writer/WriterDiscoveryInfo.h>

#include "runtime/clock.hpp"
#include "runtime/fixed_text.hpp"

namespace gondola::dds {

namespace rtps = eprosima::fastrtps::rtps;

namespace {
std::string text_of_guid(const rtps::GUID_t& guid) {
  std::ostringstream s;
  s << guid;
  return s.str();
}
}  // namespace

void TopicCatalog::ignore_participant(const rtps::GuidPrefix_t& own) {
  std::lock_guard<std::mutex> lock(mutex_);
  own_ = own;
}

void TopicCatalog::on_participant_discovery(eprosima::fastdds::dds::DomainParticipant*,
                                            rtps::ParticipantDiscoveryInfo&& info) {
  std::lock_guard<std::mutex> lock(mutex_);
  const rtps::GuidPrefix_t prefix = info.info.m_guid.guidPrefix;
  if (info.status == rtps::ParticipantDiscoveryInfo::DISCOVERED_PARTICIPANT ||
      info.status == rtps::ParticipantDiscoveryInfo::CHANGED_QOS_PARTICIPANT) {
    participants_[prefix] = info.info.m_participantName.to_string();
  } else {
    // Removed or dropped (lease expired): its endpoints go with it.
    participants_.erase(prefix);
    std::erase_if(endpoints_, [&](const auto& kv) { return kv.second.prefix == prefix; });
  }
  ++changes_;
}

void TopicCatalog::on_publisher_discovery(eprosima::fastdds::dds::DomainParticipant*,
                                          rtps::WriterDiscoveryInfo&& info) {
  const auto& d = info.info;
  endpoint_seen(d.guid(), info.status != rtps::WriterDiscoveryInfo::REMOVED_WRITER,
                Endpoint{d.topicName().to_string(), d.typeName().to_string(), d.guid().guidPrefix, true,
                         d.m_qos.m_reliability.kind == eprosima::fastdds::dds::RELIABLE_RELIABILITY_QOS,
                         d.m_qos.m_durability.kind == eprosima::fastdds::dds::TRANSIENT_LOCAL_DURABILITY_QOS});
}

void TopicCatalog::on_subscriber_discovery(eprosima::fastdds::dds::DomainParticipant*,
                                           rtps::ReaderDiscoveryInfo&& info) {
  const auto& d = info.info;
  endpoint_seen(d.guid(), info.status != rtps::ReaderDiscoveryInfo::REMOVED_READER,
                Endpoint{d.topicName().to_string(), d.typeName().to_string(), d.guid().guidPrefix, false,
                         d.m_qos.m_reliability.kind == eprosima::fastdds::dds::RELIABLE_RELIABILITY_QOS,
                         d.m_qos.m_durability.kind == eprosima::fastdds::dds::TRANSIENT_LOCAL_DURABILITY_QOS});
}

void TopicCatalog::endpoint_seen(const rtps::GUID_t& guid, bool present, Endpoint e) {
  std::lock_guard<std::mutex> lock(mutex_);
  if (present) {
    endpoints_[guid] = std::move(e);
  } else {
    endpoints_.erase(guid);
  }
  ++changes_;
}

bool TopicCatalog::participants_complete() const {
  std::lock_guard<std::mutex> lock(mutex_);
  for (const auto& [prefix, name] : participants_) {
    if (own_ && prefix == *own_) continue;
    bool writer = false, reader = false;
    for (const auto& [guid, e] : endpoints_)
      if (e.prefix == prefix) (e.writer ? writer : reader) = true;
    if (!writer || !reader) return false;
  }
  return true;
}

std::vector<TopicInfo> TopicCatalog::topics() const {
  std::lock_guard<std::mutex> lock(mutex_);
  std::map<std::string, TopicInfo> by_name;
  for (const auto& [guid, e] : endpoints_) {
    if (own_ && e.prefix == *own_) continue;
    TopicInfo& t = by_name[e.topic];
    t.name = e.topic;
    if (t.type.empty()) t.type = e.type;
    auto name = participants_.find(e.prefix);
    EndpointInfo info{name == participants_.end() ? "?" : name->second, text_of_guid(guid), e.reliable,
                      e.transient_local};
    (e.writer ? t.writers : t.readers).push_back(std::move(info));
  }
  std::vector<TopicInfo> out;
  for (auto& [name, t] : by_name) out.push_back(std::move(t));
  return out;
}

std::optional<TopicInfo> TopicCatalog::topic(const std::string& name) const {
  for (auto& t : topics())
    if (t.name == name) return t;
  return std::nullopt;
}

uint64_t TopicCatalog::changes() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return changes_;
}

std::string TopicCatalog::participant_name(const rtps::GuidPrefix_t& prefix) const {
  std::lock_guard<std::mutex> lock(mutex_);
  auto it = participants_.find(prefix);
  return it == participants_.end() ? std::string() : it->second;
}

std::vector<std::string> TopicCatalog::participant_names() const {
  std::lock_guard<std::mutex> lock(mutex_);
  std::vector<std::string> out;
  for (const auto& [prefix, name] : participants_)
    if (!own_ || prefix != *own_) out.push_back(name);
  std::sort(out.begin(), out.end());
  return out;
}

ListeningParticipant::ListeningParticipant(const Domain& domain, const std::string& name)
    : participant(domain, name, "", &catalog, true, kGroundToolLeaseS) {
  catalog.ignore_participant(participant.raw()->guid().guidPrefix);
}

bool poll_until(const std::function<bool()>& done, int64_t deadline_ns) {
  for (;;) {
    if (done()) return true;
    if (monotonic_ns() >= deadline_ns) return false;
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
}

std::vector<std::string> nearest_topics(const std::vector<TopicInfo>& seen, const std::string& name) {
  std::vector<std::pair<std::size_t, std::string>> ranked;
  for (const auto& t : seen) ranked.emplace_back(edit_distance(name, t.name), t.name);
  std::sort(ranked.begin(), ranked.end());
  std::vector<std::string> out;
  for (auto& [d, n] : ranked) out.push_back(std::move(n));
  return out;
}

}  // namespace gondola::dds

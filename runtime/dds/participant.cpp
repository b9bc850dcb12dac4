#include "runtime/dds/participant.hpp"

#include <fstream>
#include <mutex>
#include <set>
#include <stdexcept>

#include <fastdds/dds/domain/DomainParticipant.hpp>
#include <fastdds/dds/domain/DomainParticipantFactory.hpp>
#include <fastdds/dds/publisher/DataWriter.hpp>
#include <fastdds/dds/publisher/Publisher.hpp>
#include <fastdds/dds/subscriber/DataReader.hpp>
#include <fastdds/dds/subscriber/Subscriber.hpp>
#include <fastdds/dds/topic/Topic.hpp>
#include <fastdds/rtps/transport/UDPv4TransportDescriptor.h>
#include <fastrtps/utils/IPLocator.h>

#include "runtime/dds/security.hpp"

namespace gondola::dds {

namespace {
std::mutex g_profiles_mutex;
std::set<std::string> g_loaded;
}  // namespace

void load_qos_profiles(const std::string& path) {
  if (path.empty()) return;
  std::lock_guard<std::mutex> lock(g_profiles_mutex);
  if (g_loaded.count(path)) return;
  std::ifstream probe(path);
  if (!probe) throw std::runtime_error("QoS profile file " + path + " cannot be read (does it exist?)");
  if (fdds::DomainParticipantFactory::get_instance()->load_XML_profiles_file(path) != ReturnCode_t::RETCODE_OK)
    throw std::runtime_error("QoS profile file " + path +
                             " was rejected by Fast DDS (malformed XML or unknown elements; see its log above); "
                             "expected Fast DDS profiles XML like deploy/qos.xml");
  g_loaded.insert(path);
}

Participant::Participant(const Domain& domain, const std::string& name, const std::string& qos_file,
                         fdds::DomainParticipantListener* listener, bool joins_late, double lease_s)
    : domain_(domain.id), security_(domain.security) {
  load_qos_profiles(qos_file);
  profiles_ = !qos_file.empty();
  auto* factory = fdds::DomainParticipantFactory::get_instance();
  fdds::DomainParticipantQos qos;
  if (!profiles_ || factory->get_participant_qos_from_profile("gondola_participant", qos) != ReturnCode_t::RETCODE_OK) {
    qos = fdds::PARTICIPANT_QOS_DEFAULT;
    // As deploy/qos.xml: UDPv4 alone, since the built-in shared memory + UDP pair sent every
    // same-host sample twice (why: there).
    auto udp = std::make_shared<eprosima::fastdds::rtps::UDPv4TransportDescriptor>();
    udp->sendBufferSize = udp->receiveBufferSize = 1 << 20;
    qos.transport().use_builtin_transports = false;
    qos.transport().user_transports = {udp};
  }
  qos.name(name);
  if (lease_s > 0) {
    auto& discovery = qos.wire_protocol().builtin.discovery_config;
    discovery.leaseDuration = eprosima::fastrtps::Duration_t(lease_s);
    discovery.leaseDuration_announcementperiod = eprosima::fastrtps::Duration_t(lease_s / 4);
  }
  add_security_properties(qos, domain.security);
  if (joins_late && domain.security.on()) {
    // Fast DDS 2.9.1 matches the security handshake endpoints of a newly discovered participant
    // through one shared scratch record, unlocked, from whichever thread received its announcement
    // (multicast or unicast): two participants discovered at once can abort the process on an
    // assertion (fixed upstream after 2.9; docs/platform-notes.md). A tool meets every process at
    // once: it listens on unicast alone (one thread), announcing itself on the domain's multicast
    // group, which every process answers to its unicast locator.
    auto& builtin = qos.wire_protocol().builtin;
    eprosima::fastrtps::rtps::Locator_t group;
    eprosima::fastrtps::rtps::IPLocator::setIPv4(group, 239, 255, 0, 1);  // port 0: the domain's
    builtin.initialPeersList.push_back(group);
    builtin.metatrafficMulticastLocatorList.clear();
    eprosima::fastrtps::rtps::Locator_t unicast;  // any address, the participant's own port
    builtin.metatrafficUnicastLocatorList.push_back(unicast);
  }
  participant_ = factory->create_participant(static_cast<fdds::DomainId_t>(domain_), qos, listener,
                                             fdds::StatusMask::none());
  if (!participant_)
    throw std::runtime_error("cannot create a DDS participant on domain " + std::to_string(domain_) +
                             " (transport or security settings in " + (qos_file.empty() ? "defaults" : qos_file) + ")");
  publisher_ = participant_->create_publisher(fdds::PUBLISHER_QOS_DEFAULT);
  subscriber_ = participant_->create_subscriber(fdds::SUBSCRIBER_QOS_DEFAULT);
  if (!publisher_ || !subscriber_) throw std::runtime_error("cannot create a DDS publisher/subscriber");
}

Participant::~Participant() {
  if (!participant_) return;
  participant_->delete_contained_entities();
  fdds::DomainParticipantFactory::get_instance()->delete_participant(participant_);
}

fdds::Topic* Participant::topic(const std::string& name, const std::string& type_name,
                                const std::function<fdds::TypeSupport()>& type_support) {
  if (auto it = topics_.find(name); it != topics_.end()) {
    if (it->second->get_type_name() != type_name)
      throw std::runtime_error("topic " + name + " carries " + it->second->get_type_name() + ", not " + type_name);
    return it->second;
  }
  if (participant_->find_type(type_name).empty() && type_support().register_type(participant_) != ReturnCode_t::RETCODE_OK)
    throw std::runtime_error("cannot register DDS type " + type_name);
  fdds::Topic* t = participant_->create_topic(name, type_name, fdds::TOPIC_QOS_DEFAULT);
  if (!t) throw std::runtime_error("cannot create DDS topic " + name + " (" + type_name + ")");
  topics_.emplace(name, t);
  return t;
}

fdds::DataWriter* Participant::writer(const std::string& topic_name, const TypeGlue& glue, bool reliable) {
  return writer_on(topic(topic_name, glue.type_name, glue.type_support), reliable);
}

fdds::DataReader* Participant::reader(const std::string& topic_name, const TypeGlue& glue, bool reliable,
                                      bool late_joiner) {
  return reader_on(topic(topic_name, glue.type_name, glue.type_support), reliable, 0, late_joiner);
}

fdds::DataWriter* Participant::writer(const std::string& topic_name, fdds::TypeSupport type, bool reliable) {
  return writer_on(topic(topic_name, type.get_type_name(), [&] { return type; }), reliable);
}

fdds::DataReader* Participant::reader(const std::string& topic_name, fdds::TypeSupport type, bool reliable,
                                      int history_depth) {
  return reader_on(topic(topic_name, type.get_type_name(), [&] { return type; }), reliable, history_depth);
}

std::string Participant::refused(const std::string& what, const std::string& topic) const {
  std::string text = "cannot create a DDS " + what + " on " + topic;
  if (security_.on())
    text += ": identity '" + security_.identity + "' may not " + (what == "writer" ? "publish" : "subscribe to") +
            " it (its permissions: " + security_.dir + "/identities/" + security_.identity + "/permissions.xml)";
  return text;
}

fdds::DataWriter* Participant::writer_on(fdds::Topic* t, bool reliable) {
  const std::string profile = reliable ? "gondola_command_writer" : "gondola_sampled_writer";
  fdds::DataWriterQos qos = publisher_->get_default_datawriter_qos();
  if (!profiles_ || publisher_->get_datawriter_qos_from_profile(profile, qos) != ReturnCode_t::RETCODE_OK) {
    qos.reliability().kind = reliable ? fdds::RELIABLE_RELIABILITY_QOS : fdds::BEST_EFFORT_RELIABILITY_QOS;
    qos.history().kind = fdds::KEEP_LAST_HISTORY_QOS;
    qos.history().depth = 64;
    qos.data_sharing().off();  // as deploy/qos.xml: never data-sharing (why: there)
    if (reliable) {
      // As deploy/qos.xml: a lost command is repaired in tens of ms, not at the 3 s default, and
      // a late-joining TRANSIENT_LOCAL reader (a commander's ack reader) still gets what was kept.
      qos.reliable_writer_qos().times.heartbeatPeriod = eprosima::fastrtps::Duration_t(0, 20'000'000);
      qos.durability().kind = fdds::TRANSIENT_LOCAL_DURABILITY_QOS;
    }
  }
  fdds::DataWriter* w = publisher_->create_datawriter(t, qos);
  if (!w) throw std::runtime_error(refused("writer", t->get_name()));
  return w;
}

fdds::DataReader* Participant::reader_on(fdds::Topic* t, bool reliable, int history_depth, bool late_joiner) {
  const std::string profile = reliable ? "gondola_command_reader" : "gondola_sampled_reader";
  fdds::DataReaderQos qos = subscriber_->get_default_datareader_qos();
  if (!profiles_ || subscriber_->get_datareader_qos_from_profile(profile, qos) != ReturnCode_t::RETCODE_OK) {
    qos.reliability().kind = reliable ? fdds::RELIABLE_RELIABILITY_QOS : fdds::BEST_EFFORT_RELIABILITY_QOS;
    qos.history().kind = fdds::KEEP_LAST_HISTORY_QOS;
    qos.data_sharing().off();
    if (reliable) {
      qos.history().depth = 64;
    } else {
      // As deploy/qos.xml: 79 ms of a 13 kHz stream, what a writer's tap holds.
      history_depth = history_depth > 0 ? history_depth : 1024;
    }
  }
  if (late_joiner) qos.durability().kind = fdds::TRANSIENT_LOCAL_DURABILITY_QOS;
  if (history_depth > 0) {
    qos.history().kind = fdds::KEEP_LAST_HISTORY_QOS;
    qos.history().depth = history_depth;
    qos.resource_limits().max_samples = history_depth;
    qos.resource_limits().max_samples_per_instance = history_depth;
    // Unkeyed types; without max_instances = 1 a deeper per-instance limit is not applied
    // (docs/platform-notes.md).
    qos.resource_limits().max_instances = 1;
  }
  fdds::DataReader* r = subscriber_->create_datareader(t, qos);
  if (!r) throw std::runtime_error(refused("reader", t->get_name()));
  return r;
}

namespace {

template <class Qos>
void every_sample_in_order(Qos& qos) {
  qos.reliability().kind = fdds::RELIABLE_RELIABILITY_QOS;
  qos.history().kind = fdds::KEEP_ALL_HISTORY_QOS;
  qos.durability().kind = fdds::VOLATILE_DURABILITY_QOS;
  qos.data_sharing().off();
}

}  // namespace

fdds::DataWriter* Participant::ordered_writer(const std::string& topic_name, const TypeGlue& glue,
                                              fdds::DataWriterListener* listener) {
  fdds::Topic* t = topic(topic_name, glue.type_name, glue.type_support);
  fdds::DataWriterQos qos = publisher_->get_default_datawriter_qos();
  every_sample_in_order(qos);
  qos.reliable_writer_qos().times.heartbeatPeriod = eprosima::fastrtps::Duration_t(0, 20'000'000);
  qos.reliability().max_blocking_time = eprosima::fastrtps::Duration_t(0, 100'000'000);
  fdds::DataWriter* w = publisher_->create_datawriter(
      t, qos, listener, listener ? fdds::StatusMask::publication_matched() : fdds::StatusMask::none());
  if (!w) throw std::runtime_error(refused("writer", topic_name));
  return w;
}

fdds::DataReader* Participant::ordered_reader(const std::string& topic_name, const TypeGlue& glue,
                                              fdds::DataReaderListener* listener) {
  fdds::Topic* t = topic(topic_name, glue.type_name, glue.type_support);
  fdds::DataReaderQos qos = subscriber_->get_default_datareader_qos();
  every_sample_in_order(qos);
  fdds::DataReader* r = subscriber_->create_datareader(
      t, qos, listener, listener ? fdds::StatusMask::subscription_matched() : fdds::StatusMask::none());
  if (!r) throw std::runtime_error(refused("reader", topic_name));
  return r;
}

}  // namespace gondola::dds

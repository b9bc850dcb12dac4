// The security test's insider: a participant holding a real identity of the deployment (its
// certificate and key, signed by the deployment's CA) that grants itself the right to command with
// permissions and governance signed by a CA of its own, so that its own middleware lets it create
// the command writer. The flight side must refuse it (the permissions are not signed by the
// deployment's CA) and say so. Prints "matched N" (the command readers it reached) and exits 0.
//   rogue_commander DOMAIN IDENTITY_CA CERT KEY OWN_CA GOVERNANCE PERMISSIONS SECONDS
#include <cstdio>
#include <cstdlib>
#include <string>
#include <thread>

#include <fastdds/dds/domain/DomainParticipant.hpp>
#include <fastdds/dds/domain/DomainParticipantFactory.hpp>
#include <fastdds/dds/publisher/DataWriter.hpp>
#include <fastdds/dds/publisher/Publisher.hpp>
#include <fastdds/dds/topic/Topic.hpp>
#include <gondola/msg/modes.h>
#include <gondola/msg/modesPubSubTypes.h>

namespace fdds = eprosima::fastdds::dds;

int main(int argc, char** argv) {
  if (argc != 9) {
    std::fprintf(stderr, "usage: rogue_commander DOMAIN IDENTITY_CA CERT KEY OWN_CA GOVERNANCE PERMISSIONS SECONDS\n");
    return 2;
  }
  const auto uri = [](const char* file) { return std::string("file://") + file; };
  fdds::DomainParticipantQos qos = fdds::PARTICIPANT_QOS_DEFAULT;
  qos.name("rogue commander");
  auto& p = qos.properties().properties();
  p.emplace_back("dds.sec.auth.plugin", "builtin.PKI-DH");
  p.emplace_back("dds.sec.auth.builtin.PKI-DH.identity_ca", uri(argv[2]));
  p.emplace_back("dds.sec.auth.builtin.PKI-DH.identity_certificate", uri(argv[3]));
  p.emplace_back("dds.sec.auth.builtin.PKI-DH.private_key", uri(argv[4]));
  p.emplace_back("dds.sec.access.plugin", "builtin.Access-Permissions");
  p.emplace_back("dds.sec.access.builtin.Access-Permissions.permissions_ca", uri(argv[5]));
  p.emplace_back("dds.sec.access.builtin.Access-Permissions.governance", uri(argv[6]));
  p.emplace_back("dds.sec.access.builtin.Access-Permissions.permissions", uri(argv[7]));
  p.emplace_back("dds.sec.crypto.plugin", "builtin.AES-GCM-GMAC");
  auto* factory = fdds::DomainParticipantFactory::get_instance();
  fdds::DomainParticipant* participant = factory->create_participant(std::atoi(argv[1]), qos);
  if (!participant) {
    std::fprintf(stderr, "rogue_commander: cannot create the participant\n");
    return 2;
  }
  fdds::TypeSupport type(new gondola::msg::ModeCommandPubSubType());
  type.register_type(participant);
  fdds::Topic* topic = participant->create_topic("cmd/modes/command", type.get_type_name(), fdds::TOPIC_QOS_DEFAULT);
  fdds::Publisher* publisher = participant->create_publisher(fdds::PUBLISHER_QOS_DEFAULT);
  fdds::DataWriterQos wqos = fdds::DATAWRITER_QOS_DEFAULT;
  wqos.reliability().kind = fdds::RELIABLE_RELIABILITY_QOS;
  fdds::DataWriter* writer = topic && publisher ? publisher->create_datawriter(topic, wqos) : nullptr;
  if (!writer) {
    std::fprintf(stderr, "rogue_commander: its own middleware refused the command writer\n");
    return 2;
  }
  gondola::msg::ModeCommand stop;  // mode 0: stop
  const int tenths = static_cast<int>(std::atof(argv[8]) * 10);
  int matched = 0;
  for (int i = 0; i < tenths; ++i) {
    fdds::PublicationMatchedStatus status;
    writer->get_publication_matched_status(status);
    matched = std::max(matched, status.current_count);
    stop.command_id(0x52000000u + static_cast<uint32_t>(i));
    writer->write(&stop);
    std::this_thread::sleep_for(std::chrono::milliseconds(100));
  }
  std::printf("matched %d\n", matched);
  participant->delete_contained_entities();
  factory->delete_participant(participant);
  return 0;
}

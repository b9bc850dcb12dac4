#pragma once
// DDS Security (OMG DDS Security 1.1, the plugins built into Fast DDS 2.9): a participant's
// identity and permissions from a directory made by `gondola security init`, and what the flight
// side hears of the participants it keeps out. Layout of the directory (docs/security.md):
//   ca.pem                           the CA that signs identities, permissions and governance
//   governance.p7s                   what the domain protects, and how (signed)
//   identities/<name>/cert.pem       one identity per process and ground role
//   identities/<name>/key.pem        its private key
//   identities/<name>/permissions.p7s  what it may publish and subscribe to (signed)
#include <map>
#include <mutex>
#include <set>
#include <string>
#include <vector>

#include <fastdds/dds/domain/DomainParticipantListener.hpp>

#include "runtime/dds/domain.hpp"

namespace eprosima::fastdds::dds {
class DomainParticipantQos;
}

namespace gondola::dds {

namespace fdds = eprosima::fastdds::dds;

// The files of `identity` in `dir`, in the order the plugins need them.
struct SecurityFiles {
  std::string ca, governance, certificate, private_key, permissions;
};
SecurityFiles security_files(const Security& security);

// Throws std::runtime_error naming a missing file (or identity) and how to make it.
void check_security_files(const Security& security);

// Adds the authentication, access-control and cryptography plugins' properties. Throws
// check_security_files' error. Security off: nothing.
void add_security_properties(fdds::DomainParticipantQos& qos, const Security& security);

// Listens to discovery and to Fast DDS's security log for participants kept out: one without an
// identity (ignored by every secure participant), one failing authentication, one whose
// permissions are not signed by our CA or do not allow this domain, and endpoints their
// permissions do not allow. Each participant is reported once. Callbacks come from Fast DDS's
// threads; take_denials() from the bridge's.
class SecurityWatch : public fdds::DomainParticipantListener {
 public:
  SecurityWatch();
  ~SecurityWatch() override;
  SecurityWatch(const SecurityWatch&) = delete;
  SecurityWatch& operator=(const SecurityWatch&) = delete;

  void on_participant_discovery(fdds::DomainParticipant* participant,
                                eprosima::fastrtps::rtps::ParticipantDiscoveryInfo&& info) override;
  void onParticipantAuthentication(fdds::DomainParticipant* participant,
                                   eprosima::fastrtps::rtps::ParticipantAuthenticationInfo&& info) override;

  // Fast DDS's security log: "<what> <guid> (<why>)". Public for the log tap.
  void on_security_log(const std::string& message);

  // "'gondola cmd' (no identity): ...": denials since the last call, oldest first.
  std::vector<std::string> take_denials();

 private:
  struct Seen {
    std::string name;
    std::string subject;  // the identity certificate's subject, empty without one
  };
  void deny(const std::string& guid_prefix, const std::string& why);

  std::mutex mutex_;
  std::map<std::string, Seen> seen_;  // by GUID prefix, as Fast DDS prints it
  std::set<std::string> denied_;
  std::vector<std::string> pending_;
};

}  // namespace gondola::dds

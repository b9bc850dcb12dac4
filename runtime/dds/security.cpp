#include "runtime/dds/security.hpp"

#include <filesystem>
#include <memory>
#include <sstream>
#include <stdexcept>
#include <utility>

#include <fastdds/dds/domain/qos/DomainParticipantQos.hpp>
#include <fastdds/dds/log/Log.hpp>
#include <fastdds/rtps/common/Token.h>
#include <fastdds/rtps/participant/ParticipantDiscoveryInfo.h>

namespace gondola::dds {

namespace fs = std::filesystem;
namespace rtps = eprosima::fastrtps::rtps;

SecurityFiles security_files(const Security& s) {
  const fs::path dir(s.dir), id = fs::path(s.dir) / "identities" / s.identity;
  return {(dir / "ca.pem").string(), (dir / "governance.p7s").string(), (id / "cert.pem").string(),
          (id / "key.pem").string(), (id / "permissions.p7s").string()};
}

void check_security_files(const Security& security) {
  if (security.identity.empty())
    throw std::runtime_error("DDS Security directory " + security.dir + ": no identity to speak as (a process name, "
                             "or a ground role: ground, ground-readonly)");
  const SecurityFiles f = security_files(security);
  for (const std::string& file : {f.ca, f.governance, f.certificate, f.private_key, f.permissions}) {
    if (fs::exists(file)) continue;
    if (!fs::exists(fs::path(security.dir) / "identities" / security.identity))
      throw std::runtime_error("DDS Security: no identity '" + security.identity + "' in " + security.dir +
                               "/identities (made by gondola security init for the deployment's processes and the "
                               "ground roles ground and ground-readonly)");
    throw std::runtime_error("DDS Security: " + file + " is missing; make the directory with "
                             "gondola security init DEPLOY.xml --out " + security.dir);
  }
}

void add_security_properties(fdds::DomainParticipantQos& qos, const Security& security) {
  if (!security.on()) return;
  check_security_files(security);
  const SecurityFiles f = security_files(security);
  const auto uri = [](const std::string& file) { return "file://" + fs::absolute(file).string(); };
  auto& p = qos.properties().properties();
  p.emplace_back("dds.sec.auth.plugin", "builtin.PKI-DH");
  p.emplace_back("dds.sec.auth.builtin.PKI-DH.identity_ca", uri(f.ca));
  p.emplace_back("dds.sec.auth.builtin.PKI-DH.identity_certificate", uri(f.certificate));
  p.emplace_back("dds.sec.auth.builtin.PKI-DH.private_key", uri(f.private_key));
  p.emplace_back("dds.sec.access.plugin", "builtin.Access-Permissions");
  p.emplace_back("dds.sec.access.builtin.Access-Permissions.permissions_ca", uri(f.ca));
  p.emplace_back("dds.sec.access.builtin.Access-Permissions.governance", uri(f.governance));
  p.emplace_back("dds.sec.access.builtin.Access-Permissions.permissions", uri(f.permissions));
  p.emplace_back("dds.sec.crypto.plugin", "builtin.AES-GCM-GMAC");
}

namespace {

template <class T>
std::string text(const T& value) {
  std::ostringstream s;
  s << value;
  return s.str();
}

// Fast DDS tells of denied permissions only in its log: one consumer for the process, handing
// security errors to every watch alive.
class SecurityLogTap : public fdds::LogConsumer {
 public:
  static SecurityLogTap& instance() {
    static SecurityLogTap* tap = [] {
      auto owned = std::make_unique<SecurityLogTap>();
      SecurityLogTap* raw = owned.get();
      fdds::Log::RegisterConsumer(std::move(owned));  // the log owns it, for the process's life
      return raw;
    }();
    return *tap;
  }
  void add(SecurityWatch* w) {
    std::lock_guard<std::mutex> lock(mutex_);
    watches_.insert(w);
  }
  void remove(SecurityWatch* w) {
    std::lock_guard<std::mutex> lock(mutex_);
    watches_.erase(w);
  }
  void Consume(const fdds::Log::Entry& entry) override {
    if (entry.kind != fdds::Log::Kind::Error || !entry.context.category ||
        std::string(entry.context.category).rfind("SECURITY", 0) != 0)
      return;
    std::lock_guard<std::mutex> lock(mutex_);
    for (SecurityWatch* w : watches_) w->on_security_log(entry.message);
  }

 private:
  std::mutex mutex_;
  std::set<SecurityWatch*> watches_;
};

}  // namespace

SecurityWatch::SecurityWatch() { SecurityLogTap::instance().add(this); }
SecurityWatch::~SecurityWatch() { SecurityLogTap::instance().remove(this); }

void SecurityWatch::on_participant_discovery(fdds::DomainParticipant*, rtps::ParticipantDiscoveryInfo&& info) {
  if (info.status != rtps::ParticipantDiscoveryInfo::DISCOVERED_PARTICIPANT) return;
  const std::string prefix = text(info.info.m_guid.guidPrefix);
  Seen seen{info.info.m_participantName.to_string(), ""};
  if (const std::string* sn = rtps::DataHolderHelper::find_property_value(info.info.identity_token_, "dds.cert.sn"))
    seen.subject = *sn;
  const bool no_identity = info.info.identity_token_.class_id().empty();
  {
    std::lock_guard<std::mutex> lock(mutex_);
    seen_[prefix] = seen;
  }
  if (no_identity) deny(prefix, "no DDS Security identity; nothing it writes is delivered");
}

void SecurityWatch::onParticipantAuthentication(fdds::DomainParticipant*, rtps::ParticipantAuthenticationInfo&& info) {
  if (info.status == rtps::ParticipantAuthenticationInfo::UNAUTHORIZED_PARTICIPANT)
    deny(text(info.guid.guidPrefix), "failed authentication (certificate not signed by this deployment's CA?)");
}

void SecurityWatch::on_security_log(const std::string& message) {
  // The messages of Fast DDS 2.9's SecurityManager that keep a participant or endpoint out.
  static const char* const kDenials[][2] = {
      {"Error validating remote permissions for ", "permissions refused"},
      {"Error checking remote participant ", "not allowed on this domain"},
      {"Not receive remote permissions of participant ", "sent no permissions"},
      {"Error checking create remote writer ", "writer refused by its permissions"},
      {"Error checking create remote reader ", "reader refused by its permissions"},
  };
  for (const auto& [lead, what] : kDenials) {
    const auto at = message.find(lead);
    if (at == std::string::npos) continue;
    std::size_t from = at + std::string(lead).size();
    while (from < message.size() && message[from] == ' ') ++from;
    const std::size_t end = message.find_first_of("| (", from);
    const std::string prefix = message.substr(from, end == std::string::npos ? std::string::npos : end - from);
    const auto open = message.find('(', from), close = message.rfind(')');
    std::string why = what;
    if (open != std::string::npos && close != std::string::npos && close > open)
      why += ": " + message.substr(open + 1, close - open - 1);
    deny(prefix, why);
    return;
  }
}

void SecurityWatch::deny(const std::string& prefix, const std::string& why) {
  std::lock_guard<std::mutex> lock(mutex_);
  if (!denied_.insert(prefix).second) return;
  const auto it = seen_.find(prefix);
  std::string who = it == seen_.end() || it->second.name.empty() ? "participant " + prefix
                                                                 : "'" + it->second.name + "'";
  if (it != seen_.end() && !it->second.subject.empty()) who += " (" + it->second.subject + ")";
  pending_.push_back(who + ": " + why);
}

std::vector<std::string> SecurityWatch::take_denials() {
  std::lock_guard<std::mutex> lock(mutex_);
  return std::exchange(pending_, {});
}

}  // namespace gondola::dds

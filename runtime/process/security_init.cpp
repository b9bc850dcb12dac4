#include "runtime/process/security_init.hpp"

#include <unistd.h>

#include <cstdio>
#include <ctime>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>

#include "runtime/assembly.hpp"
#include "runtime/bridge_plan.hpp"
#include "runtime/dds/security.hpp"

namespace gondola::process {

namespace fs = std::filesystem;

std::vector<Grant> deployment_grants(const DeploymentSpec& spec, const Registry& registry) {
  std::vector<Grant> grants;
  for (const ProcessSpec& p : spec.processes) {
    const Assembly assembly(spec, registry, p.name, Threading::single_thread);
    Grant g{p.name, {}, {}};
    for (const PlannedEndpoint& e : bridge_plan(assembly)) (e.outgoing ? g.publish : g.subscribe).insert(e.topic);
    g.publish.insert(kSystemTopicsWritten.begin(), kSystemTopicsWritten.end());
    g.subscribe.insert(kSystemTopicsRead.begin(), kSystemTopicsRead.end());
    grants.push_back(std::move(g));
  }
  grants.push_back({kGroundCommanding, {"cmd/*", kParameterSetTopic}, {"*"}});
  grants.push_back({kGroundReadOnly, {}, {"*"}});
  return grants;
}

namespace {

// Every domain id a deployment or --domain can name (0..232).
constexpr const char* kAllDomains = "<domains><id_range><min>0</min><max>232</max></id_range></domains>";

std::string topic_rule(const char* expression, const char* protection) {
  std::ostringstream x;
  x << "      <topic_rule>\n"
    << "        <topic_expression>" << expression << "</topic_expression>\n"
    << "        <enable_discovery_protection>true</enable_discovery_protection>\n"
    << "        <enable_liveliness_protection>false</enable_liveliness_protection>\n"
    << "        <enable_read_access_control>true</enable_read_access_control>\n"
    << "        <enable_write_access_control>true</enable_write_access_control>\n"
    << "        <metadata_protection_kind>" << protection << "</metadata_protection_kind>\n"
    << "        <data_protection_kind>" << (std::string(protection) == "ENCRYPT" ? "ENCRYPT" : "NONE")
    << "</data_protection_kind>\n"
    << "      </topic_rule>\n";
  return x.str();
}

std::string utc_text(std::time_t t) {
  std::tm tm{};
  gmtime_r(&t, &tm);
  char buf[32];
  std::strftime(buf, sizeof buf, "%Y-%m-%dT%H:%M:%S", &tm);
  return buf;
}

std::string shell_quoted(const std::string& s) {
  std::string q = "'";
  for (char c : s) q += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return q + "'";
}

// Runs openssl with `args`; returns what it printed on standard output. Throws with its
// messages if it fails.
std::string openssl(const std::vector<std::string>& args) {
  std::string line = "openssl";
  for (const auto& a : args) {
    line += ' ';
    line += shell_quoted(a);
  }
  std::string errors = (fs::temp_directory_path() / "gondola-openssl-").string();
  errors += std::to_string(::getpid());
  FILE* pipe = popen((line + " 2>" + shell_quoted(errors)).c_str(), "r");
  if (!pipe) throw std::runtime_error("cannot run openssl (is it installed? Debian package openssl)");
  std::string out;
  char buf[4096];
  while (std::size_t n = std::fread(buf, 1, sizeof buf, pipe)) out.append(buf, n);
  const int status = pclose(pipe);
  std::ifstream err_in(errors);
  std::stringstream err;
  err << err_in.rdbuf();
  fs::remove(errors);
  if (status != 0) throw std::runtime_error("security init: `" + line + "` failed: " + err.str());
  return out;
}

void write_file(const fs::path& path, const std::string& text) {
  std::ofstream out(path);
  out << text;
  if (!out) throw std::runtime_error("security init: cannot write " + path.string());
}

void make_key(const fs::path& key) {
  openssl({"genpkey", "-algorithm", "EC", "-pkeyopt", "ec_paramgen_curve:P-256", "-out", key.string()});
  fs::permissions(key, fs::perms::owner_read | fs::perms::owner_write);
}

// Identities and permissions are valid this long; the CA ten times as long.
constexpr int kValidityDays = 365;

fs::path ca_key_of(const fs::path& dir) { return dir / "private" / "ca.key"; }

void sign(const fs::path& dir, const fs::path& document, const fs::path& signed_document) {
  openssl({"smime", "-sign", "-text", "-in", document.string(), "-out", signed_document.string(), "-signer",
           (dir / "ca.pem").string(), "-inkey", ca_key_of(dir).string()});
}

// Everything in `dir` (which exists and is empty): the CA, the governance, each identity.
void make_all(const DeploymentSpec& spec, const std::vector<Grant>& grants, const fs::path& dir,
              std::vector<std::string>& made) {
  fs::create_directories(dir / "private");
  fs::permissions(dir / "private", fs::perms::owner_all);
  const fs::path ca_key = ca_key_of(dir);
  make_key(ca_key);
  openssl({"req", "-x509", "-new", "-key", ca_key.string(), "-sha256", "-days", std::to_string(10 * kValidityDays),
           "-subj", "/O=gondola/CN=gondola " + spec.name + " CA", "-out", (dir / "ca.pem").string()});
  write_file(dir / "governance.xml", governance_xml());
  sign(dir, dir / "governance.xml", dir / "governance.p7s");

  const std::time_t now = std::time(nullptr);
  for (const Grant& g : grants) {
    const dds::SecurityFiles f = dds::security_files({dir.string(), g.identity});
    const fs::path id = fs::path(f.certificate).parent_path();
    fs::create_directories(id);
    make_key(f.private_key);
    const fs::path request = id / "cert.csr";
    openssl({"req", "-new", "-key", f.private_key, "-subj", "/O=gondola/CN=" + g.identity, "-out", request.string()});
    openssl({"x509", "-req", "-in", request.string(), "-CA", f.ca, "-CAkey", ca_key.string(), "-CAcreateserial",
             "-CAserial", (dir / "private" / "ca.srl").string(), "-days", std::to_string(kValidityDays), "-sha256",
             "-out", f.certificate});
    fs::remove(request);
    // The subject as Fast DDS compares it with the grant's (RFC 2253, most significant last).
    std::string subject = openssl({"x509", "-in", f.certificate, "-noout", "-subject", "-nameopt", "RFC2253"});
    subject = subject.substr(subject.find('=') + 1);
    while (!subject.empty() && (subject.back() == '\n' || subject.back() == ' ')) subject.pop_back();
    const fs::path permissions = id / "permissions.xml";
    write_file(permissions,
               permissions_xml(g, subject, utc_text(now - 3600), utc_text(now + kValidityDays * 86400)));
    sign(dir, permissions, f.permissions);
    made.push_back(g.identity);
  }
}

}  // namespace

std::string governance_xml() {
  std::ostringstream x;
  x << "<?xml version=\"1.0\" encoding=\"utf-8\"?>\n"
    << "<!-- Made by gondola security init. Commands and parameter sets: encrypted and signed; every\n"
    << "     other topic: signed. Only authenticated participants join; each endpoint is checked\n"
    << "     against its participant's permissions. The first matching rule applies. -->\n"
    << "<dds xmlns:xsi=\"http://www.w3.org/2001/XMLSchema-instance\"\n"
    << "     xsi:noNamespaceSchemaLocation=\"omg_shared_ca_governance.xsd\">\n"
    << "  <domain_access_rules>\n"
    << "    <domain_rule>\n"
    << "      " << kAllDomains << "\n"
    << "      <allow_unauthenticated_participants>false</allow_unauthenticated_participants>\n"
    << "      <enable_join_access_control>true</enable_join_access_control>\n"
    << "      <discovery_protection_kind>ENCRYPT</discovery_protection_kind>\n"
    << "      <liveliness_protection_kind>SIGN</liveliness_protection_kind>\n"
    << "      <rtps_protection_kind>NONE</rtps_protection_kind>\n"
    << "      <topic_access_rules>\n"
    << topic_rule("cmd/*", "ENCRYPT") << topic_rule(kParameterSetTopic.c_str(), "ENCRYPT")
    << topic_rule("*", "SIGN")
    << "      </topic_access_rules>\n"
    << "    </domain_rule>\n"
    << "  </domain_access_rules>\n"
    << "</dds>\n";
  return x.str();
}

std::string permissions_xml(const Grant& g, const std::string& subject, const std::string& not_before,
                            const std::string& not_after) {
  const auto topics = [](const std::set<std::string>& names) {
    std::string t;
    for (const auto& n : names) t += "            <topic>" + n + "</topic>\n";
    return t;
  };
  std::ostringstream x;
  x << "<?xml version=\"1.0\" encoding=\"utf-8\"?>\n"
    << "<!-- Made by gondola security init: what identity " << g.identity << " may publish and subscribe to. -->\n"
    << "<dds xmlns:xsi=\"http://www.w3.org/2001/XMLSchema-instance\"\n"
    << "     xsi:noNamespaceSchemaLocation=\"omg_shared_ca_permissions.xsd\">\n"
    << "  <permissions>\n"
    << "    <grant name=\"" << g.identity << "\">\n"
    << "      <subject_name>" << subject << "</subject_name>\n"
    << "      <validity><not_before>" << not_before << "</not_before><not_after>" << not_after
    << "</not_after></validity>\n"
    << "      <allow_rule>\n"
    << "        " << kAllDomains << "\n";
  for (const auto& [kind, names] : {std::pair{"publish", &g.publish}, std::pair{"subscribe", &g.subscribe}})
    if (!names->empty())
      x << "        <" << kind << ">\n          <topics>\n" << topics(*names) << "          </topics>\n        </" << kind
        << ">\n";
  x << "      </allow_rule>\n"
    << "      <default>DENY</default>\n"
    << "    </grant>\n"
    << "  </permissions>\n"
    << "</dds>\n";
  return x.str();
}

std::vector<std::string> init_security(const DeploymentSpec& spec, const Registry& registry, const std::string& out) {
  const std::vector<Grant> grants = deployment_grants(spec, registry);  // before anything is written
  const fs::path dir(out);
  if (fs::exists(dir) && !(fs::is_directory(dir) && fs::is_empty(dir)))
    throw std::runtime_error("--out " + out + " exists and is not empty; security init never overwrites keys: "
                             "name a new directory (to rotate every key, make a new one and deploy it)");
  const bool existed = fs::exists(dir);
  std::vector<std::string> made;
  try {
    make_all(spec, grants, dir, made);
  } catch (...) {
    // Half a key directory is worse than none: leave it as it was.
    if (existed) {
      for (const auto& entry : fs::directory_iterator(dir)) fs::remove_all(entry.path());
    } else {
      fs::remove_all(dir);
    }
    throw;
  }
  return made;
}

}  // namespace gondola::process

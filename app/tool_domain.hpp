#pragma once
// Where a ground tool (`gondola topic`, `cmd`, `param`, `lifecycle`) talks: --domain N, else the
// GONDOLA_DOMAIN environment variable (as ROS_DOMAIN_ID for ros2), else 0; with DDS Security,
// --security DIR (else GONDOLA_SECURITY) and --identity NAME (else GONDOLA_IDENTITY, else the
// tool's least identity that can do its job: ground-readonly to watch, ground to command).
#include <cstdlib>
#include <set>
#include <string>

#include "app/cli.hpp"
#include "runtime/dds/domain.hpp"

namespace gondola::app {

inline constexpr const char* kWatchingIdentity = "ground-readonly";
inline constexpr const char* kCommandingIdentity = "ground";

// A tool's own options, and those above that every ground tool takes.
inline std::set<std::string> with_domain_options(std::set<std::string> options) {
  options.insert({"--domain", "--security", "--identity"});
  return options;
}

inline std::string option_or_env(const cli::Args& args, const char* option, const char* env) {
  std::string text = args.get_or(option, "");
  if (const char* e = std::getenv(env); text.empty() && e) text = e;
  return text;
}

inline dds::Domain tool_domain(const cli::Args& args, const char* default_identity) {
  const std::string text = option_or_env(args, "--domain", "GONDOLA_DOMAIN");
  int id = 0;
  if (!text.empty()) {
    char* end = nullptr;
    const long d = std::strtol(text.c_str(), &end, 10);
    if (*end != '\0' || d < 0 || d > 232)
      throw cli::UsageError("domain " + text + " (--domain or GONDOLA_DOMAIN): expected a DDS domain id in 0..232");
    id = static_cast<int>(d);
  }
  dds::Security security{option_or_env(args, "--security", "GONDOLA_SECURITY"),
                         option_or_env(args, "--identity", "GONDOLA_IDENTITY")};
  if (!security.on() && !security.identity.empty())
    throw cli::UsageError("--identity " + security.identity +
                          " needs --security DIR (or GONDOLA_SECURITY): the directory gondola security init made");
  if (security.identity.empty()) security.identity = default_identity;
  return {id, security};
}

}  // namespace gondola::app

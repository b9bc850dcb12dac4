#pragma once
// `gondola security init DEPLOY.xml --out DIR`: a test CA, one identity per process of the
// deployment and per ground role, the domain's governance and each identity's permissions,
// signed (openssl). Each process may publish exactly what its bridge writes and subscribe to what
// it reads (runtime/bridge_plan.hpp); commands and parameter sets are writable by the ground's
// commanding identity alone. The layout is runtime/dds/security.hpp's; docs/security.md says how
// to keep and rotate the keys.
#include <set>
#include <string>
#include <vector>

#include "runtime/deployment.hpp"
#include "runtime/registry.hpp"

namespace gondola::process {

struct Grant {
  std::string identity;
  std::set<std::string> publish, subscribe;  // topic names or fnmatch expressions ("cmd/*")
};

// The ground's roles, beside the deployment's processes.
inline constexpr const char* kGroundCommanding = "ground";
inline constexpr const char* kGroundReadOnly = "ground-readonly";

// What every identity of the deployment may do: its processes, then the two ground roles.
std::vector<Grant> deployment_grants(const DeploymentSpec& spec, const Registry& registry);

// The governance document (every domain): who may join, and how each topic is protected.
std::string governance_xml();
// A permissions document for one identity, valid from `not_before` to `not_after`
// ("2026-12-17T22:00:00", UTC).
std::string permissions_xml(const Grant& grant, const std::string& subject_rfc2253, const std::string& not_before,
                            const std::string& not_after);

// Makes DIR (which must not exist yet, or be empty: keys are never overwritten) and everything
// in it. Returns the identities made. Throws std::runtime_error naming what failed.
std::vector<std::string> init_security(const DeploymentSpec& spec, const Registry& registry, const std::string& dir);

}  // namespace gondola::process

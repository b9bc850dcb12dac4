// `gondola security init DEPLOY.xml --out DIR`: the keys, certificates, governance and permissions
// of a secure deployment (runtime/process/security_init.hpp; docs/security.md).
#include <cstdio>

#include "app/cli.hpp"
#include "app/commands.hpp"
#include "runtime/process/deployment_check.hpp"
#include "runtime/process/security_init.hpp"

namespace gondola::app {

int cmd_security(const std::vector<std::string>& argv) {
  cli::Args args(argv, {}, {"--out"});
  if (args.positional().size() != 2 || args.positional()[0] != "init")
    throw cli::UsageError("expected: gondola security init DEPLOY.xml --out DIR");
  const auto out = args.get("--out");
  if (!out || out->empty())
    throw cli::UsageError("--out DIR is required: where the keys and documents go (a new directory)");
  const DeploymentSpec spec = process::load_checked_deployment(args.positional()[1], all_components());
  const auto made = process::init_security(spec, all_components(), *out);
  std::printf("DDS Security for deployment %s in %s:\n", spec.name.c_str(), out->c_str());
  std::printf("  ca.pem, governance.p7s; the CA's private key in %s/private/ (keep it off the gondola)\n",
              out->c_str());
  for (const auto& name : made) std::printf("  identities/%s/ (cert.pem, key.pem, permissions.p7s)\n", name.c_str());
  std::printf("run with: gondola launch %s --security %s; ground tools with --security %s "
              "[--identity ground|ground-readonly]\n",
              args.positional()[1].c_str(), out->c_str(), out->c_str());
  return 0;
}

}  // namespace gondola::app

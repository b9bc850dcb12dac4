// `gondola param set COMPONENT NAME VALUE`: a parameter command to a running deployment; the
// owning process applies it between its task's steps and acknowledges with the value in force.
#include <cstdio>

#include "app/cli.hpp"
#include "app/command_outcome.hpp"
#include "app/commands.hpp"
#include "app/tool_domain.hpp"

namespace gondola::app {

int cmd_param(const std::vector<std::string>& argv) {
  cli::Args args(argv, {}, with_domain_options({"--timeout"}));
  const auto& pos = args.positional();
  if (pos.empty() || pos[0] != "set") throw cli::UsageError("expected: set COMPONENT NAME VALUE");
  if (pos.size() != 4) throw cli::UsageError("expected: set COMPONENT NAME VALUE, e.g. set modes max_accel_dps2 0.9");
  if (pos[1].size() > 31 || pos[2].size() > 31)
    throw cli::UsageError("COMPONENT and NAME have at most 31 characters (ParameterSet, idl/system.idl)");
  // The value is checked on board by the parameter's own type (the same check as a deployment's).
  if (pos[3].empty() || pos[3].size() > 39)
    throw cli::UsageError("VALUE '" + pos[3] + "': expected 1 to 39 characters, e.g. 0.9, true or alpha_req");
  const double timeout_s = args.number_in("--timeout", 5.0, 0.1, 600.0);
  dds::Commander commander(tool_domain(args, kCommandingIdentity));
  const dds::CommandOutcome o = commander.set_parameter(pos[1], pos[2], pos[3], timeout_s);
  char now[160];
  std::snprintf(now, sizeof now, "%s.%s = %s", pos[1].c_str(), pos[2].c_str(), o.value.c_str());
  return report_outcome(o, now);
}

}  // namespace gondola::app

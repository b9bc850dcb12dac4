// `gondola resume COMPONENT` and `gondola safe COMPONENT`: a component of a running deployment out
// of fault or safe, or a running one into safe. Both travel as the framework's reserved names on
// the parameter-set path (runtime/task.cpp), so the owning task applies them between steps and
// acknowledges them like a parameter set, with the component's state now in force as the value.
#include <algorithm>
#include <cstdio>

#include "app/cli.hpp"
#include "app/command_outcome.hpp"
#include "app/commands.hpp"
#include "app/tool_domain.hpp"
#include "runtime/parameter.hpp"

namespace gondola::app {
namespace {

// Each COMPONENT in turn (a restarted process's components, all in safe, are resumed together);
// the exit status is the worst of their outcomes.
int send_lifecycle(const std::vector<std::string>& argv, std::string_view what) {
  cli::Args args(argv, {}, with_domain_options({"--timeout"}));
  const auto& pos = args.positional();
  const std::string example = "gondola " + std::string(what) + " az (or several: modes pivot el)";
  if (pos.empty()) throw cli::UsageError("expected: COMPONENT..., e.g. " + example);
  for (const std::string& name : pos)
    if (name.empty() || name.size() > 31)
      throw cli::UsageError("COMPONENT '" + name + "': expected 1 to 31 characters (ParameterSet, idl/system.idl)");
  const double timeout_s = args.number_in("--timeout", 5.0, 0.1, 600.0);
  dds::Commander commander(tool_domain(args, kCommandingIdentity));
  int status = 0;
  for (const std::string& name : pos) {
    const dds::CommandOutcome o = commander.set_parameter(name, std::string(what), "", timeout_s);
    char now[160];
    std::snprintf(now, sizeof now, "%s is %s", name.c_str(), o.value.c_str());
    status = std::max(status, report_outcome(o, now));
  }
  return status;
}

}  // namespace

int cmd_resume(const std::vector<std::string>& argv) { return send_lifecycle(argv, kResumeCommand); }
int cmd_safe(const std::vector<std::string>& argv) { return send_lifecycle(argv, kSafeCommand); }

}  // namespace gondola::app

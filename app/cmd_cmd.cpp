// `gondola cmd mode|pivot-mode|elevation`: a ground command to a component of a running deployment, and
// its acknowledgement (runtime/dds/tools.hpp does the DDS side).
#include <gondola/msg/elevation.h>
#include <gondola/msg/modes.h>
#include <gondola/msg/pivot.h>

#include <map>
#include <set>

#include "app/cli.hpp"
#include "app/command_outcome.hpp"
#include "app/commands.hpp"
#include "app/tool_domain.hpp"
#include "ground/mode_commands.hpp"

namespace gondola::app {
namespace {

// The command-line option of each ModeCommand member (ground/mode_commands.hpp has which
// members each mode takes and needs).
const std::map<std::string, std::string>& option_of_member() {
  static const std::map<std::string, std::string> options = {
      {"az_deg", "--az"},           {"el_deg", "--el"},           {"center_az_deg", "--center"},
      {"amplitude_deg", "--amplitude"}, {"accel_dps2", "--accel"}, {"el_step_deg", "--el-step"},
      {"el_step_every", "--el-step-every"}, {"el_step_count", "--el-step-count"}};
  return options;
}

std::string required_target(const cli::Args& args) {
  const auto to = args.get("--to");
  if (!to || to->empty()) throw cli::UsageError("--to COMPONENT is required (the component's name in the deployment)");
  return *to;
}

uint32_t count_option(const cli::Args& args, const std::string& name) {
  return static_cast<uint32_t>(args.integer_in(name, 0, 0, 1'000'000));
}

int cmd_mode(const std::vector<std::string>& argv) {
  std::set<std::string> mode_options;
  for (const auto& [member, option] : option_of_member()) mode_options.insert(option);
  std::set<std::string> options = with_domain_options(mode_options);
  options.insert({"--to", "--timeout"});
  cli::Args args(argv, {}, options);
  if (args.positional().size() != 1) throw cli::UsageError("expected one mode: stop, goto, sine_scan or science_scan");
  const std::string mode = args.positional()[0];
  const auto spec = ground::mode_specs().find(mode);
  if (spec == ground::mode_specs().end())
    throw cli::UsageError("unknown mode " + mode + "; expected stop, goto, sine_scan or science_scan");
  for (const auto& [member, option] : option_of_member())
    if (args.get(option) && !spec->second.members.count(member)) throw cli::UsageError(option + " does not apply to mode " + mode);
  for (const auto& member : spec->second.required) {
    if (args.get(option_of_member().at(member))) continue;
    std::string all;
    for (const auto& r : spec->second.required) all += " " + option_of_member().at(r) + " V";
    throw cli::UsageError("mode " + mode + " needs " + option_of_member().at(member) + " (its required options:" + all + ")");
  }

  msg::ModeCommand c;
  c.mode(spec->second.code);
  c.az_deg(args.number("--az", 0.0));
  c.el_deg(args.number("--el", 0.0));
  c.center_az_deg(args.number("--center", 0.0));
  c.amplitude_deg(args.number("--amplitude", 0.0));
  c.accel_dps2(args.number("--accel", 0.0));
  c.el_step_deg(args.number("--el-step", 0.0));
  c.el_step_every(count_option(args, "--el-step-every"));
  c.el_step_count(count_option(args, "--el-step-count"));
  const std::string target = required_target(args);
  const double timeout_s = args.number_in("--timeout", 5.0, 0.1, 600.0);
  dds::Commander commander(tool_domain(args, kCommandingIdentity));
  return report_outcome(commander.send(target, "command", c, timeout_s), mode + " on " + target);
}

int cmd_pivot_mode(const std::vector<std::string>& argv) {
  cli::Args args(argv, {"--confirm"}, with_domain_options({"--to", "--timeout"}));
  if (args.positional().size() != 1) throw cli::UsageError("expected one pivot mode: velocity or torque");
  const std::string mode = args.positional()[0];
  if (mode != "velocity" && mode != "torque") throw cli::UsageError("unknown pivot mode " + mode + "; expected velocity or torque");
  msg::PivotModeCommand c;
  c.mode(mode == "velocity" ? 0 : 1);  // PivotMode (idl/pivot.idl)
  c.confirm(args.flag("--confirm"));
  const std::string target = required_target(args);
  const double timeout_s = args.number_in("--timeout", 5.0, 0.1, 600.0);
  dds::Commander commander(tool_domain(args, kCommandingIdentity));
  return report_outcome(commander.send(target, "mode_command", c, timeout_s), mode + " mode on " + target);
}

int cmd_elevation(const std::vector<std::string>& argv) {
  cli::Args args(argv, {}, with_domain_options({"--to", "--timeout"}));
  if (args.positional().size() != 1 || args.positional()[0] != "clear-abort")
    throw cli::UsageError("expected one elevation action: clear-abort");
  msg::ElevationCommand c;
  c.action(1);  // ElevationCommandAction clear_abort (idl/elevation.idl)
  const std::string target = required_target(args);
  const double timeout_s = args.number_in("--timeout", 5.0, 0.1, 600.0);
  dds::Commander commander(tool_domain(args, kCommandingIdentity));
  return report_outcome(commander.send(target, "command", c, timeout_s), "clear-abort on " + target);
}

}  // namespace

int cmd_cmd(const std::vector<std::string>& argv) {
  if (argv.empty()) throw cli::UsageError("expected mode, pivot-mode or elevation");
  const std::vector<std::string> rest(argv.begin() + 1, argv.end());
  if (argv[0] == "mode") return cmd_mode(rest);
  if (argv[0] == "pivot-mode") return cmd_pivot_mode(rest);
  if (argv[0] == "elevation") return cmd_elevation(rest);
  throw cli::UsageError("unknown command kind " + argv[0] + "; expected mode, pivot-mode or elevation");
}

}  // namespace gondola::app

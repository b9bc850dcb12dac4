#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <system_error>

#include "app/cli.hpp"
#include "app/commands.hpp"
#include "runtime/process/deployment_check.hpp"
#include "runtime/registry.hpp"
#include "runtime/process/runner.hpp"
#include "runtime/assembly.hpp"
#include "runtime/deployment.hpp"
#include "sim/closed_loop/closed_loop_run.hpp"
#include "sim/closed_loop/scenario_file.hpp"

namespace gondola::app {

using process::RunOptions;
using process::install_stop_handlers;
using process::load_checked_deployment;

std::string scenarios_help() {
  namespace fs = std::filesystem;
  std::error_code ec;
  const fs::path exe = fs::read_symlink("/proc/self/exe", ec);
  // From the source tree, or from a build directory inside it.
  for (const fs::path& dir : {fs::path("sim/scenarios"), exe.parent_path() / ".." / "sim" / "scenarios"}) {
    std::vector<fs::path> files;
    for (const auto& e : fs::directory_iterator(dir, ec))
      if (e.path().extension() == ".xml") files.push_back(e.path());
    if (files.empty()) continue;
    std::sort(files.begin(), files.end());
    std::string text = "  scenarios (" + dir.lexically_normal().string() + "):\n";
    for (const fs::path& f : files) {
      char line[400];
      try {
        const closed_loop::Scenario s = closed_loop::load_scenario(f.string());
        // Its first sentence, to keep one line per scenario.
        std::string summary = s.description.substr(0, s.description.find(". "));
        if (summary.size() > 90) summary = summary.substr(0, 87) + "...";
        std::snprintf(line, sizeof line, "    %-16s %5.0f s  %s\n", f.stem().c_str(), s.duration_s, summary.c_str());
      } catch (const std::exception&) {
        std::snprintf(line, sizeof line, "    %-16s (does not load: gondola run DEPLOY.xml --scenario %s says why)\n",
                      f.stem().c_str(), f.stem().c_str());
      }
      text += line;
    }
    return text;
  }
  return "  scenarios: none found (sim/scenarios/ of the source tree); --scenario also takes a file\n";
}

int cmd_run(const std::vector<std::string>& argv) {
  cli::Args args(argv, {"--realtime", "--sim-time", "--quiet", "--no-dds"},
                 {"--duration", "--out", "--process", "--domain", "--scenario", "--security", "--restarted"});
  if (args.positional().size() != 1 || args.positional()[0].empty())
    throw cli::UsageError("expected one deployment file, e.g. deploy/sim.xml");
  RunOptions o;
  o.deployment_file = args.positional()[0];
  if (args.get("--duration")) o.duration_s = args.number_in("--duration", 10.0, 1e-6, 1e7);
  const std::string scenario = args.get_or("--scenario", "");
  o.realtime = args.flag("--realtime");
  o.lockstep = args.flag("--sim-time");
  o.process = args.get_or("--process", "");
  if (o.lockstep && (o.realtime || o.process.empty()))
    throw cli::UsageError("--sim-time runs one process of a deployment in lockstep with the others: give --process "
                          "NAME and leave out --realtime (gondola launch DEPLOY --sim-time starts them all)");
  // Simulated time runs without DDS (but for the lockstep's own): these would be silently ignored there.
  for (const char* realtime_only : {"--domain", "--no-dds", "--security"}) {
    const bool given = args.get(realtime_only) || args.flag(realtime_only);
    if (given && !o.realtime && !(o.lockstep && std::string(realtime_only) == "--domain"))
      throw cli::UsageError(std::string(realtime_only) + " applies to real time only" +
                            (o.lockstep ? std::string(" (a lockstep run on simulated time has no bridge)")
                                        : ": add --realtime, or leave it out"));
  }
  o.quiet = args.flag("--quiet");
  o.domain = static_cast<int>(args.integer_in("--domain", -1, 0, 232));
  o.dds = !args.flag("--no-dds");
  o.security_dir = args.get_or("--security", "");
  o.restart = static_cast<int>(args.integer_in("--restarted", 0, 0, 1000));
  std::string created_dir;
  if (args.get("--out")) {
    o.out_dir = *args.get("--out");
    created_dir = cli::make_output_dir("--out", o.out_dir);
  }
  install_stop_handlers();
  nlohmann::json report;
  try {
    report = closed_loop::run_closed_loop(o, scenario, all_components());
  } catch (const DeploymentError&) {  // refused before it started (the deployment's or scenario's problems)
    cli::remove_created_dir(created_dir);
    throw;
  }
  std::printf("%s\n", report.dump(2).c_str());
  if (!o.out_dir.empty()) std::fprintf(stderr, "report: %s/report.json\n", o.out_dir.c_str());
  return 0;
}

int cmd_check(const std::vector<std::string>& argv) {
  cli::Args args(argv, {}, {});
  if (args.positional().size() != 1 || args.positional()[0].empty())
    throw cli::UsageError("expected one deployment file, e.g. deploy/sim.xml");
  const DeploymentSpec spec = load_checked_deployment(args.positional()[0], all_components());
  std::printf("ok: %s (%zu processes, %zu connections)\n", spec.file.c_str(), spec.processes.size(),
              spec.connections.size());
  return 0;
}

}  // namespace gondola::app

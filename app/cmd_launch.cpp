#include <cstdio>

#include "app/cli.hpp"
#include "app/commands.hpp"
#include "runtime/lockstep_plan.hpp"
#include "runtime/process/launcher.hpp"
#include "runtime/process/timing_reference.hpp"
#include "runtime/registry.hpp"
#include "sim/closed_loop/scenario_file.hpp"

namespace gondola::app {

using process::LaunchOptions;
using process::launch_deployment;
using process::LaunchOptionError;
using process::compare_with_reference;

namespace {

// What an operator wants to see at the end: who ended how, what was lost, the headline numbers.
void print_launch_summary(const nlohmann::json& r, const std::string& out_dir) {
  std::fprintf(stderr, "\n%s: %.1f s on DDS domain %d\n", r["deployment"].get<std::string>().c_str(),
               r["wall_time_s"].get<double>(), r["dds_domain"].get<int>());
  for (const auto& [name, p] : r["processes"].items()) {
    const auto& last = p["exits"].empty() ? nlohmann::json() : p["exits"].back();
    uint64_t lost = 0, lost_reliable = 0, received = 0, slips = 0;
    if (p["report"].is_object()) {
      const nlohmann::json topics = p["report"].value("dds", nlohmann::json::array());
      for (const auto& t : topics)
        if (t["direction"] == "in") {
          received += t["samples"].get<uint64_t>();
          lost += t["lost"].get<uint64_t>();
          if (t["reliable"].get<bool>()) lost_reliable += t["lost"].get<uint64_t>();
        }
      const nlohmann::json tasks = p["report"].value("tasks", nlohmann::json::object());
      for (const auto& [task, t] : tasks.items()) slips += t.value("slips", 0ULL);
    }
    const char* status = last.is_object() ? last["status"].get_ref<const std::string&>().c_str() : "(never ended)";
    if (p["report"].is_object() && p["report"].contains("lockstep")) {  // simulated time: no bridge, no slips
      const auto& l = p["report"]["lockstep"];
      std::fprintf(stderr, "  %-8s %-22s lockstep frames sent %llu, received %llu; waited for the others %.1f s\n",
                   name.c_str(), status, l["frames_sent"].get<unsigned long long>(),
                   l["frames_received"].get<unsigned long long>(), l["waited_s"].get<double>());
      continue;
    }
    std::fprintf(stderr, "  %-8s %-22s restarts %d  received %llu  lost %llu (reliable %llu)  slips %llu\n",
                 name.c_str(), status, p["restarts"].get<int>(), static_cast<unsigned long long>(received),
                 static_cast<unsigned long long>(lost), static_cast<unsigned long long>(lost_reliable),
                 static_cast<unsigned long long>(slips));
  }
  if (r.contains("az") && r["az"]["rate_err_rms_dps"].is_number())
    std::fprintf(stderr, "  az rate error %.4f deg/s RMS (true %.4f, gyro noise %.4f), peak rate %.3f deg/s\n",
                 r["az"]["rate_err_rms_dps"].get<double>(), r["az"]["rate_err_rms_true_dps"].get<double>(),
                 r["az"]["gyro_noise_rms_dps"].get<double>(), r["az"]["peak_rate_dps"].get<double>());
  if (r.contains("timing_reference")) std::fprintf(stderr, "%s", compare_with_reference(r["timing_reference"], r).c_str());
  if (r.contains("figures"))
    for (const auto& f : r["figures"]) std::fprintf(stderr, "  figure: %s\n", f.get<std::string>().c_str());
  if (r.contains("result")) std::fprintf(stderr, "  result: %s\n", r["result"].get<std::string>().c_str());
  std::fprintf(stderr, "report: %s/report.json (%s)\n", out_dir.c_str(),
               r["all_processes_ok"].get<bool>() ? "all processes ended cleanly" : "a process failed");
}

}  // namespace

int cmd_launch(const std::vector<std::string>& argv) {
  cli::Args args(argv, {"--quiet", "--sim-time"},
                 {"--duration", "--out", "--host", "--domain", "--scenario", "--stop-timeout", "--probe", "--security"});
  if (args.positional().size() != 1) throw cli::UsageError("expected one deployment file");
  LaunchOptions o;
  o.deployment_file = args.positional()[0];
  if (args.get("--duration")) o.duration_s = args.number_in("--duration", 60, 0.1, 1e7);
  o.host = args.get_or("--host", "");
  const long domain = args.integer("--domain", -1);  // range-checked before the narrowing to int
  if (domain < -1 || domain > 232) throw cli::UsageError("--domain must be a DDS domain id in 0..232");
  o.domain = static_cast<int>(domain);
  o.security_dir = args.get_or("--security", "");
  o.sim_time = args.flag("--sim-time");
  o.registry = &all_components();
  o.summary_keys = {"az", "rw", "el", "figures", "scenario", "sim_time_s"};
  if (auto scenario = args.get("--scenario")) {
    o.run_arguments = {"--scenario", *scenario};
    o.check_before_start = [name = *scenario, sim_time = o.sim_time](const DeploymentSpec& spec) {
      const auto sc = closed_loop::load_scenario(closed_loop::resolve_scenario(name, spec.file));
      closed_loop::check_scenario(sc, spec, all_components());
      if (sim_time) {
        closed_loop::check_scenario_for_lockstep(sc, spec);
      } else {
        closed_loop::check_scenario_for_real_time(sc);
      }
    };
  }
  if (o.sim_time) {
    const std::function<void(const DeploymentSpec&)> scenario_check = o.check_before_start;
    o.check_before_start = [scenario_check](const DeploymentSpec& spec) {
      check_lockstep(spec);
      if (scenario_check) scenario_check(spec);
    };
  }
  o.quiet = args.flag("--quiet");
  o.stop_timeout_s = args.number_in("--stop-timeout", 5, 0.1, 600);
  o.probe_s = args.number_in("--probe", 0, 0, 600);
  if (o.sim_time && (o.probe_s > 0 || !o.security_dir.empty()))
    throw cli::UsageError(std::string(o.probe_s > 0 ? "--probe measures real time" : "--security is not carried on the lockstep's topic yet") +
                          "; leave it out with --sim-time");
  o.out_dir = args.get_or("--out", "launch-out");
  nlohmann::json report;
  try {
    report = launch_deployment(o);
  } catch (const LaunchOptionError& e) {
    throw cli::UsageError(e.what());
  }
  print_launch_summary(report, o.out_dir);
  return report["all_processes_ok"].get<bool>() ? 0 : 1;
}

}  // namespace gondola::app

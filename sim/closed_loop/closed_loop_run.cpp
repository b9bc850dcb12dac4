#include "sim/closed_loop/closed_loop_run.hpp"

#include <algorithm>
#include <cmath>

#include "runtime/fixed_text.hpp"
#include "sim/closed_loop/closed_loop_report.hpp"
#include "sim/closed_loop/closed_loop_scorer.hpp"
#include "sim/closed_loop/scenario_player.hpp"

namespace gondola::closed_loop {
namespace {

process::TaskStall stall_of(const ScenarioStall& st) {
  StallPlan plan;
  plan.every_ns = std::llround(st.every_ms * 1e6);
  plan.for_ns = std::llround(st.for_ms * 1e6);
  plan.random = !st.regular;
  plan.seed = st.seed;
  plan.from_ns = std::llround(st.from_s * 1e9);
  plan.until_ns = std::llround(st.until_s * 1e9);
  return {st.task, plan};
}

// A scenario's late links (<delay>), on simulated time, for the inputs of this process.
void apply_delays(Assembly& assembly, const Scenario& sc) {
  for (const auto& d : sc.delays) {
    Component* c = assembly.component(d.to.component);
    auto* in = c ? dynamic_cast<InputBase*>(c->find_port(d.to.port)) : nullptr;
    if (in && !in->delay(std::llround(d.latency_ms * 1e6), std::llround(d.jitter_ms * 1e6), d.seed))
      throw DeploymentError(d.where, d.to.str() + " cannot be delayed (a command queue, or not read in place)");
  }
}

}  // namespace

void ClosedLoopRun::prepare(Assembly& assembly, process::RunPlan& plan) {
  if (scenario_.empty()) return;
  const Scenario sc = load_scenario(resolve_scenario(scenario_, assembly.spec().file));
  check_scenario(sc, assembly.spec(), registry_);
  if (plan.realtime) check_scenario_for_real_time(sc);
  if (!plan.duration_s) plan.duration_s = sc.duration_s;

  // Parameter overrides before start and timed sets, for the components of this process
  // (check_scenario has checked the whole deployment).
  std::vector<DeploymentError::Problem> problems;
  for (const auto& p : sc.params) {
    Component* c = assembly.component(p.component);
    if (!c) continue;  // another process's
    if (p.at_s) {
      plan.timed.push_back({*p.at_s, p.component, p.name, p.value});
      continue;
    }
    Reason reason{};
    if (!c->set_parameter_text(p.name, p.value, SetOrigin::deployment, reason))
      problems.push_back({p.where, std::string(text_of(reason))});
  }
  if (!problems.empty()) throw DeploymentError(std::move(problems));
  for (const auto& st : sc.stalls) plan.stalls.push_back(stall_of(st));
  apply_delays(assembly, sc);
  for (Component* c : assembly.components()) {
    // A restarted process does not replay the scenario's commands: the ground commands it again.
    if (auto* p = dynamic_cast<ScenarioPlayer*>(c); p && plan.restart == 0) p->set_schedule(sc.commands);
    if (auto* s = dynamic_cast<ClosedLoopScorer*>(c)) {
      Reason reason{};
      s->set_parameter("max_trace_s", std::max(1.0, *plan.duration_s + 1.0), SetOrigin::deployment, reason);
    }
  }
  plan.report["scenario"] = {
      {"name", sc.name}, {"file", sc.file}, {"description", sc.description}, {"commands", sc.commands.size()}};
}

void ClosedLoopRun::finish(const Assembly& assembly, nlohmann::json& report, const std::string& out_dir) {
  add_closed_loop_report(assembly, report, out_dir);
}

nlohmann::json run_closed_loop(process::RunOptions options, const std::string& scenario, const Registry& registry) {
  ClosedLoopRun run(scenario, registry);
  options.observers.push_back(&run);
  return process::run_deployment(options, registry);
}

}  // namespace gondola::closed_loop

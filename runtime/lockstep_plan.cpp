#include "runtime/lockstep_plan.hpp"

#include <algorithm>
#include <functional>
#include <limits>
#include <set>

namespace gondola {

namespace {

std::string process_of(const DeploymentSpec& spec, const std::string& component, const TaskSpec** task = nullptr) {
  const ProcessSpec* p = nullptr;
  return spec.find_component(component, &p, task) ? p->name : std::string();
}

}  // namespace

LockstepPlan lockstep_plan(const DeploymentSpec& spec, const std::string& process) {
  LockstepPlan plan;
  for (const auto& p : spec.processes)
    if (p.name != process) plan.peers.push_back(p.name);
  std::vector<LockstepLinkPlan> links;  // every output read across processes, in file order
  for (const auto& c : spec.connections) {
    const TaskSpec* reader_task = nullptr;
    const std::string from = process_of(spec, c.from.component);
    const std::string to = process_of(spec, c.to.component, &reader_task);
    if (from.empty() || to.empty() || from == to) continue;
    auto it = std::find_if(links.begin(), links.end(),
                           [&](const LockstepLinkPlan& l) { return l.output.str() == c.from.str(); });
    if (it == links.end()) {
      LockstepLinkPlan l;
      l.index = static_cast<uint16_t>(links.size());
      l.output = c.from;
      l.from_process = from;
      links.push_back(l);
      it = links.end() - 1;
    }
    const int64_t latency = spec.latency_ns(c);
    it->readers.push_back({to, reader_task->rate, latency});
    if (to == process) {
      it->local_inputs.emplace_back(c.to, latency);
      auto [la, fresh] = plan.lookahead_ns.emplace(from, latency);
      if (!fresh) la->second = std::min(la->second, latency);
    }
  }
  plan.link_count = static_cast<uint16_t>(links.size());
  for (auto& l : links) {
    if (l.from_process == process) {
      plan.out.push_back(l);
    } else if (!l.local_inputs.empty()) {
      plan.in.push_back(l);
    }
  }
  return plan;
}

void check_lockstep(const DeploymentSpec& spec) {
  std::vector<DeploymentError::Problem> problems;
  // Processes joined by links of latency 0, and one such link per pair to name.
  std::map<std::string, std::map<std::string, const ConnectionSpec*>> zero;
  for (const auto& c : spec.connections) {
    const std::string from = process_of(spec, c.from.component);
    const ProcessSpec* to_process = nullptr;
    const ComponentSpec* to_component = spec.find_component(c.to.component, &to_process);
    if (from.empty() || !to_component || from == to_process->name) continue;
    if (spec.latency_ns(c) == 0) zero[from].emplace(to_process->name, &c);
  }
  // A loop of such links: depth-first search, reporting the first loop found.
  std::set<std::string> done, on_path;
  std::vector<const ConnectionSpec*> path;
  std::function<bool(const std::string&)> visit = [&](const std::string& p) {
    if (on_path.count(p)) return true;
    if (done.count(p)) return false;
    on_path.insert(p);
    for (const auto& [next, c] : zero[p]) {
      path.push_back(c);
      if (visit(next)) return true;
      path.pop_back();
    }
    on_path.erase(p);
    done.insert(p);
    return false;
  };
  for (const auto& p : spec.processes) {
    if (!visit(p.name)) continue;
    std::string names;
    for (const auto* c : path) names += (names.empty() ? "" : ", ") + c->from.str() + " -> " + c->to.str();
    problems.push_back({path.front()->where,
                        "on simulated time across processes these links form a loop with no latency (" + names +
                            "): each process would wait for the other forever; give one of them "
                            "latency_ticks=\"1\" (it then models one period of its writer's task)"});
    break;
  }
  if (!problems.empty()) throw DeploymentError(std::move(problems));
}

}  // namespace gondola

#include "runtime/assembly.hpp"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <sstream>

#include "runtime/fixed_text.hpp"

namespace gondola {

namespace {

using Problems = std::vector<DeploymentError::Problem>;
using Instances = std::map<std::string, std::unique_ptr<Component>>;

std::string list_of(const std::vector<std::string>& names) {
  std::string s;
  for (const auto& n : names) s += (s.empty() ? "" : ", ") + n;
  return s.empty() ? "(none)" : s;
}

// "; did you mean 'gyro'? ports: gyro, rate_request" (the hint only for a plausible typo).
std::string hint_and_list(const std::string& name, const std::vector<std::string>& candidates, const char* label) {
  const std::string_view hint = nearest_name(name, candidates);
  return (hint.empty() ? std::string("; ") : "; did you mean '" + std::string(hint) + "'? ") + label + ": " +
         list_of(candidates);
}

void apply_params(const ComponentSpec& cs, Component& c, Problems& problems) {
  for (const auto& p : cs.params) {
    if (!c.parameters().has(p.name)) {
      problems.push_back({p.where, "component '" + cs.name + "' (" + cs.type + ") has no parameter '" + p.name + "'" +
                                       hint_and_list(p.name, c.parameters().names(), "known parameters")});
      continue;
    }
    Reason reason{};
    // The cross-check runs once, in configure(), when every parameter is in place.
    if (!c.parameters().set_text(p.name, p.text, SetOrigin::deployment, reason, [](Reason&) { return true; }))
      problems.push_back({p.where, std::string(text_of(reason))});
  }
}

Instances instantiate(const DeploymentSpec& spec, const Registry& registry, Problems& problems,
                      std::vector<std::string>* order) {
  Instances out;
  for (const auto& proc : spec.processes)
    for (const auto& task : proc.tasks)
      for (const auto& cs : task.components) {
        if (cs.name.empty() || cs.type.empty() || out.count(cs.name)) continue;
        if (!registry.has(cs.type)) {
          problems.push_back({cs.where, registry.unknown_type_message(cs.type)});
          continue;
        }
        auto c = registry.create(cs.type, cs.name);
        apply_params(cs, *c, problems);
        out.emplace(cs.name, std::move(c));
        if (order) order->push_back(cs.name);
      }
  return out;
}

// The port a connection or tap names; nullptr, with a problem, if there is none. A component
// that could not be made (its unknown type is already reported) is skipped without another one.
PortBase* resolve(const DeploymentSpec& spec, const Instances& instances, const PortRef& ref, const Where& where,
                  const char* role, Problems& problems) {
  auto it = instances.find(ref.component);
  if (it == instances.end()) {
    if (spec.find_component(ref.component)) return nullptr;
    std::vector<std::string> names;
    for (const auto& proc : spec.processes)
      for (const auto& task : proc.tasks)
        for (const auto& c : task.components) names.push_back(c.name);
    std::sort(names.begin(), names.end());
    problems.push_back({where, std::string(role) + " names unknown component '" + ref.component + "'" +
                                   hint_and_list(ref.component, names, "components")});
    return nullptr;
  }
  PortBase* port = it->second->find_port(ref.port);
  if (!port)
    problems.push_back({where, std::string(role) + ": component '" + ref.component + "' has no port '" + ref.port + "'" +
                                   hint_and_list(ref.port, it->second->port_names(), "ports")});
  return port;
}

void check_connections(const DeploymentSpec& spec, const Instances& instances, Problems& problems) {
  std::map<std::string, const ConnectionSpec*> taken;
  for (const auto& c : spec.connections) {
    if (c.from.str() == c.to.str()) {
      problems.push_back({c.where, "from and to are the same port " + c.from.str() +
                                       "; a connection goes from an output to another component's input"});
      continue;
    }
    PortBase* from = resolve(spec, instances, c.from, c.where, "from", problems);
    PortBase* to = resolve(spec, instances, c.to, c.where, "to", problems);
    if (!from || !to) continue;
    auto* output = dynamic_cast<OutputBase*>(from);
    if (!output) {
      problems.push_back({c.where, "from=\"" + c.from.str() + "\" is an input; a connection goes from an output port"});
      continue;
    }
    auto* input = dynamic_cast<InputBase*>(to);
    if (!input) {
      problems.push_back({c.where, "to=\"" + c.to.str() + "\" is an output; a connection goes to an input port"});
      continue;
    }
    if (from->type_name() != to->type_name()) {
      problems.push_back({c.where, "type mismatch: " + c.from.str() + " carries " + from->type_name() + " but " +
                                       c.to.str() + " takes " + to->type_name()});
      continue;
    }
    if (output->truth() && !to->owner().simulation_side() && !spec.ideal_knowledge)
      problems.push_back({c.where, c.from.str() + " is the simulation's truth, which no sensor on board measures; " +
                                       c.to.component + " is flight software and must act on what the sensors say: "
                                       "connect it to the pointing solution (pointing.solution), or declare the "
                                       "deployment a test with perfect knowledge (<deployment ideal_knowledge=\"true\">)"});
    if (c.stale_ms && input->kind() != InputKind::Sampled)
      problems.push_back({c.where, "stale_ms applies to sampled inputs; " + c.to.str() + " is a command queue"});
    if (c.latency_ticks > 0) {
      const TaskSpec *from_task = nullptr, *to_task = nullptr;
      spec.find_component(c.from.component, nullptr, &from_task);
      spec.find_component(c.to.component, nullptr, &to_task);
      if (input->kind() != InputKind::Sampled)
        problems.push_back({c.where, "latency_ticks applies to sampled inputs; " + c.to.str() +
                                         " is a command queue, which takes each command at its writer's step"});
      else if (from_task == to_task)
        problems.push_back({c.where, "latency_ticks on a connection inside task '" + from_task->name + "': " +
                                         c.from.component + " and " + c.to.component +
                                         " run one after the other in each step, so the link has no latency to "
                                         "model; leave latency_ticks out, or place them in different tasks"});
    }
    // Between processes a command queue reads reliably, and a reliable reader never hears a
    // best-effort writer: the output must deliver every sample, wherever the two run.
    if (input->kind() == InputKind::Queued && output->delivery() != Delivery::every)
      problems.push_back({c.where, c.to.str() + " is a command queue; " + c.from.str() +
                                       " delivers sampled state (the newest sample only); connect an output "
                                       "declared with Delivery::every"});
    if (auto [it, fresh] = taken.emplace(c.to.str(), &c); !fresh)
      problems.push_back({c.where, "input " + c.to.str() + " is connected twice (also from " + it->second->from.str() +
                                       " at line " + std::to_string(it->second->where.line) +
                                       "); an input has exactly one writer"});
  }
  for (const auto& t : spec.telemetry) {
    PortBase* port = resolve(spec, instances, t.port, t.where, "telemetry port", problems);
    if (port && !dynamic_cast<OutputBase*>(port)) {
      problems.push_back({t.where, "telemetry port " + t.port.str() + " is an input; only outputs can be tapped"});
      continue;
    }
    // A tap decimates the samples its port writes; it cannot send more than one per step.
    const TaskSpec* task = nullptr;
    if (port && spec.find_component(t.port.component, nullptr, &task) && t.rate_hz > task->rate.hz()) {
      std::ostringstream msg;
      msg << "telemetry rate_hz=\"" << t.rate_hz << "\" is above the " << task->rate.str() << " Hz of task '"
          << task->name << "', which writes " << t.port.str()
          << "; a tap sends at most one sample per step: rate_hz at most " << task->rate.str();
      problems.push_back({t.where, msg.str()});
    }
  }
}

void configure_all(const DeploymentSpec& spec, Instances& instances, Problems& problems) {
  for (auto& [name, c] : instances) {
    try {
      c->configure();
    } catch (const std::exception& e) {
      const ComponentSpec* cs = spec.find_component(name);
      problems.push_back({cs ? cs->where : Where{spec.file, 0, "component"}, e.what()});
    }
  }
}

Instances checked_instances(const DeploymentSpec& spec, const Registry& registry, std::vector<std::string>* order) {
  Problems problems;
  Instances instances = instantiate(spec, registry, problems, order);
  check_connections(spec, instances, problems);
  if (problems.empty()) configure_all(spec, instances, problems);
  if (!problems.empty()) throw DeploymentError(std::move(problems));
  return instances;
}

}  // namespace

void validate_deployment(const DeploymentSpec& spec, const Registry& registry) {
  checked_instances(spec, registry, nullptr);
}

Assembly::Assembly(const DeploymentSpec& spec, const Registry& registry, const std::string& process,
                   Threading threading)
    : spec_(spec) {
  if (!process.empty() && !spec.find_process(process)) {
    std::vector<std::string> names;
    for (const auto& p : spec.processes) names.push_back(p.name);
    throw DeploymentError(Where{spec.file, 0, "process"}, "no process named '" + process + "'" +
                                                              hint_and_list(process, names, "processes"));
  }
  std::vector<std::string> order;
  Instances all = checked_instances(spec, registry, &order);
  for (const auto& proc : spec.processes) {
    if (!process.empty() && proc.name != process) continue;
    for (const auto& ts : proc.tasks) {
      auto task = std::make_unique<Task>(ts.name, ts.rate, TaskOptions{ts.priority, ts.cpu});
      for (const auto& cs : ts.components) {
        task->add(*all.at(cs.name));
        task_of_[cs.name] = task.get();
        order_.push_back(cs.name);
        components_.emplace(cs.name, std::move(all.at(cs.name)));
      }
      tasks_.push_back(std::move(task));
    }
  }
  for (const auto& c : spec.connections) {
    Component* from = component(c.from.component);
    Component* to = component(c.to.component);
    if (!from && !to) continue;
    if (from && to) {
      auto* out = static_cast<OutputBase*>(from->find_port(c.from.port));
      auto* in = static_cast<InputBase*>(to->find_port(c.to.port));
      const bool same_task = task_of(from->name()) == task_of(to->name());
      const Link link = same_task ? Link::same_task
                                  : threading == Threading::thread_per_task ? Link::cross_thread : Link::same_thread;
      out->connect(*in, link);
      // Real time has the transport's own latency; the lockstep link delays remote inputs itself.
      if (link == Link::same_thread && c.latency_ticks > 0) in->delay(spec.latency_ns(c), 0, 0);
    } else if (from) {
      remote_.push_back(RemoteEndpoint{&c, from->find_port(c.from.port), true});
    } else {
      auto* in = static_cast<InputBase*>(to->find_port(c.to.port));
      in->mark_connected("DDS topic " + c.from.str());
      remote_.push_back(RemoteEndpoint{&c, in, false});
    }
    if (to && c.stale_ms)
      static_cast<InputBase*>(to->find_port(c.to.port))->set_stale_after_ns(static_cast<int64_t>(*c.stale_ms * 1e6));
  }
}

Component* Assembly::component(const std::string& name) const {
  auto it = components_.find(name);
  return it == components_.end() ? nullptr : it->second.get();
}

std::vector<Component*> Assembly::components() const {
  std::vector<Component*> out;
  for (const auto& n : order_) out.push_back(components_.at(n).get());
  return out;
}

Task* Assembly::task_of(const std::string& component_name) const {
  auto it = task_of_.find(component_name);
  return it == task_of_.end() ? nullptr : it->second;
}

void Assembly::start() {
  for (auto* c : components()) c->start();
}

}  // namespace gondola

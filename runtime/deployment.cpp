#include "runtime/deployment.hpp"

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <map>
#include <set>

#include "runtime/deployment_schema.hpp"
#include "runtime/topic_names.hpp"
#include "runtime/xml_reader.hpp"

namespace gondola {

std::string Where::str() const {
  std::string s = file;
  if (line > 0) s.append(":").append(std::to_string(line));
  if (!element.empty()) s.append(": <").append(element).append(">");
  return s;
}

namespace {
// A file named in a deployment, relative to the deployment file's own directory.
std::filesystem::path relative_to(const std::string& deployment_file, const std::string& name) {
  std::filesystem::path path(name);
  return path.is_relative() ? std::filesystem::path(deployment_file).parent_path() / path : path;
}

std::string join_problems(const std::vector<DeploymentError::Problem>& problems) {
  std::string s;
  for (const auto& p : problems) {
    if (!s.empty()) s += "\n";
    s += p.where.str() + ": " + p.message;
  }
  return s;
}
}  // namespace

DeploymentError::DeploymentError(std::vector<Problem> problems)
    : std::runtime_error(join_problems(problems)), problems_(std::move(problems)) {}

const ProcessSpec* DeploymentSpec::find_process(const std::string& process_name) const {
  for (const auto& p : processes)
    if (p.name == process_name) return &p;
  return nullptr;
}

const ComponentSpec* DeploymentSpec::find_component(const std::string& component_name, const ProcessSpec** process,
                                                    const TaskSpec** task) const {
  for (const auto& p : processes)
    for (const auto& t : p.tasks)
      for (const auto& c : t.components)
        if (c.name == component_name) {
          if (process) *process = &p;
          if (task) *task = &t;
          return &c;
        }
  return nullptr;
}

int64_t DeploymentSpec::latency_ns(const ConnectionSpec& connection) const {
  const TaskSpec* task = nullptr;
  if (connection.latency_ticks <= 0 || !find_component(connection.from.component, nullptr, &task)) return 0;
  return task->rate.shortest_span_ns(static_cast<uint64_t>(connection.latency_ticks));
}

namespace {

// The schema has checked every element and attribute before these run: they convert values and
// check only what the schema cannot say.
using Parser = XmlReader;

std::string attribute_or(const Parser& p, xmlNode* node, const char* name, const std::string& fallback = {}) {
  return p.attr(node, name).value_or(fallback);
}

long whole_or(const Parser& p, xmlNode* node, const char* name, long fallback) {
  const auto v = p.attr(node, name);
  return v ? std::strtol(v->c_str(), nullptr, 10) : fallback;
}

std::optional<double> decimal(const Parser& p, xmlNode* node, const char* name) {
  const auto v = p.attr(node, name);
  if (!v) return std::nullopt;
  return std::strtod(v->c_str(), nullptr);
}

PortRef port_ref(const Parser& p, xmlNode* node, const char* name) {
  const std::string text = attribute_or(p, node, name);  // component.port, by the schema
  const auto dot = text.find('.');
  return PortRef{text.substr(0, dot), text.substr(dot + 1)};
}

ComponentSpec parse_component(Parser& p, xmlNode* node) {
  ComponentSpec c;
  c.where = p.where(node);
  c.name = attribute_or(p, node, "name");
  c.type = attribute_or(p, node, "type");
  std::set<std::string> seen;
  for (xmlNode* ch = node->children; ch; ch = ch->next) {
    if (!is_element(ch, "param")) continue;
    ParamSpec ps;
    ps.where = p.where(ch);
    ps.name = attribute_or(p, ch, "name");
    ps.text = text_content(ch);
    if (!seen.insert(ps.name).second)
      p.problem(ch, "parameter '" + ps.name + "' of component '" + c.name + "' is set twice");
    c.params.push_back(std::move(ps));
  }
  return c;
}

TaskSpec parse_task(Parser& p, xmlNode* node) {
  TaskSpec t;
  t.where = p.where(node);
  t.name = attribute_or(p, node, "name");
  try {
    t.rate = Rate::parse(attribute_or(p, node, "rate_hz"));
  } catch (const std::invalid_argument& e) {
    p.problem(node, e.what());
  }
  t.priority = static_cast<int>(whole_or(p, node, "priority", 0));
  t.cpu = static_cast<int>(whole_or(p, node, "cpu", -1));
  for (xmlNode* ch = node->children; ch; ch = ch->next)
    if (is_element(ch, "component")) t.components.push_back(parse_component(p, ch));
  return t;
}

ProcessSpec parse_process(Parser& p, xmlNode* node) {
  ProcessSpec proc;
  proc.where = p.where(node);
  proc.name = attribute_or(p, node, "name");
  proc.host = attribute_or(p, node, "host");
  const std::string restart = attribute_or(p, node, "restart", "never");
  proc.restart = restart == "always"       ? RestartPolicy::always
                 : restart == "on-failure" ? RestartPolicy::on_failure
                                           : RestartPolicy::never;
  proc.max_restarts = static_cast<int>(whole_or(p, node, "max_restarts", 3));
  for (xmlNode* ch = node->children; ch; ch = ch->next)
    if (is_element(ch, "task")) proc.tasks.push_back(parse_task(p, ch));
  return proc;
}

void check_unique_names(Parser& p, DeploymentSpec& d) {
  std::map<std::string, Where> processes, components;
  for (const auto& proc : d.processes) {
    if (auto [it, fresh] = processes.emplace(proc.name, proc.where); !fresh)
      p.problems().push_back({proc.where, "duplicate process name '" + proc.name + "' (first at line " +
                                              std::to_string(it->second.line) + ")"});
    std::map<std::string, Where> tasks;
    for (const auto& t : proc.tasks) {
      if (auto [it, fresh] = tasks.emplace(t.name, t.where); !fresh)
        p.problems().push_back({t.where, "duplicate task name '" + t.name + "' in process '" + proc.name +
                                             "' (first at line " + std::to_string(it->second.line) + ")"});
      for (const auto& c : t.components) {
        if (std::find(kReservedTopicRoots.begin(), kReservedTopicRoots.end(), c.name) != kReservedTopicRoots.end())
          p.problems().push_back({c.where, "component name '" + c.name +
                                               "' is reserved: DDS topics gondola/..., tlm/... and cmd/... are the "
                                               "system's own (runtime/topic_names.hpp); choose another name"});
        if (auto [it, fresh] = components.emplace(c.name, c.where); !fresh)
          p.problems().push_back({c.where, "component '" + c.name + "' is declared twice (first at line " +
                                               std::to_string(it->second.line) +
                                               "); a component runs in exactly one task"});
      }
    }
  }
}

// <connect> and <telemetry>, in a deployment or in a wiring file.
void parse_wiring_element(Parser& p, xmlNode* ch, DeploymentSpec& d) {
  if (is_element(ch, "connect")) {
    d.connections.push_back(
        ConnectionSpec{port_ref(p, ch, "from"), port_ref(p, ch, "to"), decimal(p, ch, "stale_ms"),
                       static_cast<int>(whole_or(p, ch, "latency_ticks", 0)), p.where(ch)});
  } else if (is_element(ch, "telemetry")) {
    d.telemetry.push_back(TelemetrySpec{port_ref(p, ch, "port"), decimal(p, ch, "rate_hz").value_or(1.0), p.where(ch)});
  }
}

void add_wiring(const DeploymentSpec& wiring, DeploymentSpec& d) {
  d.connections.insert(d.connections.end(), wiring.connections.begin(), wiring.connections.end());
  d.telemetry.insert(d.telemetry.end(), wiring.telemetry.begin(), wiring.telemetry.end());
}

}  // namespace

DeploymentSpec parse_deployment(const std::string& xml_text, const std::string& file_name) {
  XmlDocument doc(xml_text, file_name);
  Parser p(file_name);
  xmlNode* root = doc.root();
  if (!is_element(root, "deployment")) {
    throw DeploymentError(p.where(root), "the root element must be <deployment>");
  }
  // Structure first: what follows may rely on every element and attribute being well-formed.
  if (auto problems = schema_problems(doc.doc(), file_name); !problems.empty()) throw DeploymentError(std::move(problems));

  DeploymentSpec d;
  d.file = file_name;
  d.where = p.where(root);
  d.name = attribute_or(p, root, "name");
  d.domain = static_cast<int>(whole_or(p, root, "domain", 0));
  if (auto q = p.attr(root, "qos")) d.qos_file = relative_to(file_name, *q).string();
  if (auto k = p.attr(root, "ideal_knowledge")) d.ideal_knowledge = *k == "true" || *k == "1";
  if (auto s = p.attr(root, "security")) d.security_dir = relative_to(file_name, *s).string();
  for (xmlNode* ch = root->children; ch; ch = ch->next) {
    if (is_element(ch, "process")) {
      d.processes.push_back(parse_process(p, ch));
    } else if (is_element(ch, "wiring")) {
      const std::filesystem::path wp = relative_to(file_name, attribute_or(p, ch, "file"));
      if (!std::filesystem::is_regular_file(wp)) {
        p.problem(ch, "no wiring file " + wp.string() + " (file= is relative to this deployment's folder)");
        continue;
      }
      try {
        add_wiring(load_wiring(wp.string()), d);
      } catch (const DeploymentError& e) {
        for (const auto& problem : e.problems()) p.problems().push_back(problem);
      } catch (const std::exception& e) {
        p.problem(ch, std::string("wiring file ") + wp.string() + ": " + e.what());
      }
    } else {
      parse_wiring_element(p, ch, d);
    }
  }
  check_unique_names(p, d);
  p.throw_if_problems();
  return d;
}

DeploymentSpec load_wiring(const std::string& path) {
  const std::string text = read_text_file(path, "wiring");
  XmlDocument doc(text, path);
  Parser p(path);
  xmlNode* root = doc.root();
  if (!is_element(root, "wiring"))
    throw DeploymentError(p.where(root), "the root element of a wiring file must be <wiring>");
  if (auto problems = schema_problems(doc.doc(), path); !problems.empty()) throw DeploymentError(std::move(problems));
  DeploymentSpec w;
  for (xmlNode* ch = root->children; ch; ch = ch->next) parse_wiring_element(p, ch, w);
  p.throw_if_problems();
  return w;
}

DeploymentSpec load_deployment(const std::string& path) { return parse_deployment(read_text_file(path, "deployment"), path); }

}  // namespace gondola

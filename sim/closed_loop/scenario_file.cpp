#include "sim/closed_loop/scenario_file.hpp"

#include <algorithm>
#include <filesystem>

#include "runtime/fixed_text.hpp"
#include "runtime/registry.hpp"
#include "runtime/xml_reader.hpp"

namespace gondola::closed_loop {

std::optional<uint8_t> mode_code(const std::string& name) {
  if (name == "stop") return 0;
  if (name == "goto") return 1;
  if (name == "sine_scan") return 2;
  if (name == "science_scan") return 3;
  return std::nullopt;
}

namespace {

void parse_command(XmlReader& r, xmlNode* n, Scenario& s) {
  r.allowed_attributes(n, {"t_s", "mode", "az_deg", "el_deg", "center_az_deg", "amplitude_deg", "accel_dps2",
                           "el_step_deg", "el_step_every", "el_step_count"});
  TimedCommand c;
  const double t = r.number(n, "t_s", 0, 1e7, "s").value_or(0);
  c.at_ns = static_cast<int64_t>(t * 1e9 + 0.5);
  const std::string mode = r.required(n, "mode", "sine_scan");
  if (auto code = mode_code(mode)) {
    c.command.mode(*code);
  } else if (!mode.empty()) {
    r.problem(n, "mode=\"" + mode + "\" is not a mode; expected stop, goto, sine_scan or science_scan");
  }
  // Values are passed on as written; the modes component validates them like any command.
  c.command.az_deg(r.number(n, "az_deg", -1e6, 1e6, "deg").value_or(0));
  c.command.el_deg(r.number(n, "el_deg", -1e6, 1e6, "deg").value_or(0));
  c.command.center_az_deg(r.number(n, "center_az_deg", -1e6, 1e6, "deg").value_or(0));
  c.command.amplitude_deg(r.number(n, "amplitude_deg", -1e6, 1e6, "deg").value_or(0));
  c.command.accel_dps2(r.number(n, "accel_dps2", -1e6, 1e6, "deg/s^2").value_or(0));
  c.command.el_step_deg(r.number(n, "el_step_deg", -1e6, 1e6, "deg").value_or(0));
  c.command.el_step_every(static_cast<uint32_t>(r.integer(n, "el_step_every", 0, 1000000).value_or(0)));
  c.command.el_step_count(static_cast<uint32_t>(r.integer(n, "el_step_count", 0, 1000000).value_or(0)));
  s.commands.push_back(c);
}

void parse_param(XmlReader& r, xmlNode* n, Scenario& s) {
  r.allowed_attributes(n, {"t_s", "component", "name", "value"});
  ScenarioParam p;
  p.where = r.where(n);
  if (r.attr(n, "t_s")) p.at_s = r.number(n, "t_s", 0, 1e7, "s");
  p.component = r.required(n, "component", "pivot");
  p.name = r.required(n, "name", "g_3");
  p.value = r.required(n, "value", "1.5");
  s.params.push_back(p);
}

void parse_stall(XmlReader& r, xmlNode* n, Scenario& s) {
  r.allowed_attributes(n, {"task", "every_ms", "for_ms", "from_s", "until_s", "regular", "seed"});
  ScenarioStall st;
  st.where = r.where(n);
  st.task = r.required(n, "task", "fast");
  st.every_ms = r.number(n, "every_ms", 0.01, 1e7, "ms").value_or(0);
  if (!r.attr(n, "every_ms")) r.problem(n, "missing attribute 'every_ms' (e.g. every_ms=\"40\")");
  st.for_ms = r.number(n, "for_ms", 0.001, 1e7, "ms").value_or(0);
  if (!r.attr(n, "for_ms")) r.problem(n, "missing attribute 'for_ms' (e.g. for_ms=\"5\")");
  if (st.for_ms > st.every_ms)
    r.problem(n, "for_ms=\"" + r.attr(n, "for_ms").value_or("") + "\" is longer than every_ms=\"" +
                     r.attr(n, "every_ms").value_or("") + "\": a task stalled all the time never runs");
  st.from_s = r.number(n, "from_s", 0, 1e7, "s").value_or(0);
  st.until_s = r.number(n, "until_s", 0, 1e7, "s").value_or(1e7);
  if (const auto regular = r.attr(n, "regular")) {
    if (*regular != "true" && *regular != "false") r.problem(n, "regular=\"" + *regular + "\": expected true or false");
    st.regular = *regular == "true";
  }
  st.seed = static_cast<uint64_t>(r.integer(n, "seed", 0, 1L << 40).value_or(1));
  s.stalls.push_back(st);
}

void parse_delay(XmlReader& r, xmlNode* n, Scenario& s) {
  r.allowed_attributes(n, {"to", "latency_ms", "jitter_ms", "seed"});
  ScenarioDelay d;
  d.where = r.where(n);
  const std::string to = r.required(n, "to", "az.rate_request");
  const auto dot = to.find('.');
  if (!to.empty() && (dot == std::string::npos || dot == 0 || dot + 1 == to.size()))
    r.problem(n, "to=\"" + to + "\": expected component.port (e.g. az.rate_request)");
  else if (!to.empty())
    d.to = {to.substr(0, dot), to.substr(dot + 1)};
  d.latency_ms = r.number(n, "latency_ms", 0, 1e6, "ms").value_or(0);
  d.jitter_ms = r.number(n, "jitter_ms", 0, 1e6, "ms").value_or(0);
  d.seed = static_cast<uint64_t>(r.integer(n, "seed", 0, 1L << 40).value_or(1));
  s.delays.push_back(d);
}

}  // namespace

Scenario parse_scenario(const std::string& xml_text, const std::string& file_name) {
  XmlDocument doc(xml_text, file_name);
  XmlReader r(file_name);
  xmlNode* root = doc.root();
  if (!is_element(root, "scenario")) throw DeploymentError(r.where(root), "the root element must be <scenario>");
  Scenario s;
  s.file = file_name;
  r.allowed_attributes(root, {"name", "duration_s"});
  s.name = r.required(root, "name", "sine-scan");
  s.duration_s = r.number(root, "duration_s", 0.001, 1e7, "s").value_or(0);
  if (!r.attr(root, "duration_s")) r.problem(root, "missing attribute 'duration_s' (e.g. duration_s=\"420\")");
  for (xmlNode* ch = root->children; ch; ch = ch->next) {
    if (ch->type != XML_ELEMENT_NODE) continue;
    if (is_element(ch, "description")) {
      s.description = text_content(ch);
    } else if (is_element(ch, "command")) {
      parse_command(r, ch, s);
    } else if (is_element(ch, "param")) {
      parse_param(r, ch, s);
    } else if (is_element(ch, "stall")) {
      parse_stall(r, ch, s);
    } else if (is_element(ch, "delay")) {
      parse_delay(r, ch, s);
    } else {
      r.unexpected_child(ch, "scenario", "<description>, <command>, <param>, <stall> or <delay>");
    }
  }
  r.throw_if_problems();
  return s;
}

Scenario load_scenario(const std::string& path) { return parse_scenario(read_text_file(path, "scenario"), path); }

void check_scenario(const Scenario& scenario, const DeploymentSpec& deployment, const Registry& registry) {
  std::vector<DeploymentError::Problem> problems;
  std::vector<std::string> names;
  bool player = false;
  for (const auto& p : deployment.processes)
    for (const auto& t : p.tasks)
      for (const auto& c : t.components) {
        names.push_back(c.name);
        player = player || c.type == "ScenarioPlayer";
      }
  for (const auto& p : scenario.params) {
    const ComponentSpec* cs = deployment.find_component(p.component);
    if (!cs) {
      const std::string_view hint = nearest_name(p.component, names);
      problems.push_back({p.where, "no component '" + p.component + "' in deployment " + deployment.name +
                                       (hint.empty() ? "" : "; did you mean '" + std::string(hint) + "'?")});
      continue;
    }
    if (!registry.has(cs->type)) continue;  // the deployment's own check names unknown types
    auto instance = registry.create(cs->type, cs->name);
    Reason reason{};
    if (!instance->parameters().set_text(p.name, p.value, p.at_s ? SetOrigin::command : SetOrigin::deployment, reason,
                                         [](Reason&) { return true; }))
      problems.push_back({p.where, std::string(text_of(reason))});
  }
  std::vector<std::string> tasks;
  for (const auto& p : deployment.processes)
    for (const auto& t : p.tasks) tasks.push_back(t.name);
  for (const auto& st : scenario.stalls)
    if (std::find(tasks.begin(), tasks.end(), st.task) == tasks.end()) {
      const std::string_view hint = nearest_name(st.task, tasks);
      problems.push_back({st.where, "no task '" + st.task + "' in deployment " + deployment.name +
                                        (hint.empty() ? "" : "; did you mean '" + std::string(hint) + "'?")});
    }
  for (const auto& d : scenario.delays) {
    const ConnectionSpec* feeding = nullptr;
    for (const auto& c : deployment.connections)
      if (c.to.str() == d.to.str()) feeding = &c;
    const TaskSpec *from_task = nullptr, *to_task = nullptr;
    if (feeding) {
      deployment.find_component(feeding->from.component, nullptr, &from_task);
      deployment.find_component(feeding->to.component, nullptr, &to_task);
    }
    if (!feeding) {
      problems.push_back({d.where, "no connection of deployment " + deployment.name + " goes to " + d.to.str() +
                                       "; a <delay> names the input end of a <connect>"});
    } else if (from_task == to_task) {
      problems.push_back({d.where, d.to.str() + " is fed by " + feeding->from.str() +
                                       " in the same task; a <delay> models a link between tasks or processes"});
    }
  }
  if (!scenario.commands.empty() && !player)
    problems.push_back({Where{scenario.file, 0, "scenario"},
                        "the scenario has commands but deployment " + deployment.name +
                            " has no ScenarioPlayer component to play them"});
  if (!problems.empty()) throw DeploymentError(std::move(problems));
}

void check_scenario_for_real_time(const Scenario& sc) {
  for (const auto& p : sc.params)
    if (p.at_s)
      throw DeploymentError(p.where, "timed <param> needs simulated time; in real time send it as a parameter command");
  if (!sc.stalls.empty())
    throw DeploymentError(sc.stalls.front().where,
                          "<stall> models a busy host on simulated time; on real time take a CPU away with "
                          "`gondola bench steal`");
  if (!sc.delays.empty())
    throw DeploymentError(sc.delays.front().where,
                          "<delay> models a late link on simulated time; on real time the links have their own "
                          "latency (in the report: dds[].age_us)");
}

void check_scenario_for_lockstep(const Scenario& sc, const DeploymentSpec& spec) {
  for (const auto& d : sc.delays)
    for (const auto& c : spec.connections) {
      if (c.to.str() != d.to.str()) continue;
      const ProcessSpec *from = nullptr, *to = nullptr;
      if (spec.find_component(c.from.component, &from) && spec.find_component(c.to.component, &to) && from != to)
        throw DeploymentError(d.where, "<delay> of " + d.to.str() + ", which is fed from process " + from->name +
                                           ": across processes on simulated time a link's latency is its "
                                           "connection's latency_ticks; leave the <delay> out, or run the "
                                           "deployment in one process (gondola run, without --process)");
    }
}

std::string resolve_scenario(const std::string& name_or_path, const std::string& deployment_file) {
  namespace fs = std::filesystem;
  if (name_or_path.find('/') != std::string::npos || name_or_path.ends_with(".xml")) return name_or_path;
  const fs::path dir = fs::path(deployment_file).parent_path();
  for (const fs::path& candidate : {dir / "scenarios", dir / ".." / "sim" / "scenarios", fs::path("sim/scenarios")}) {
    const fs::path file = candidate / (name_or_path + ".xml");
    if (fs::exists(file)) return file.lexically_normal().string();
  }
  std::string known;
  for (const fs::path& candidate : {dir / ".." / "sim" / "scenarios", fs::path("sim/scenarios")}) {
    std::error_code ec;
    for (const auto& e : fs::directory_iterator(candidate, ec))
      if (e.path().extension() == ".xml") known += (known.empty() ? "" : ", ") + e.path().stem().string();
    if (!known.empty()) break;
  }
  throw DeploymentError(Where{name_or_path, 0, "scenario"},
                        "no scenario named '" + name_or_path + "'; known scenarios: " + (known.empty() ? "(none)" : known));
}

}  // namespace gondola::closed_loop

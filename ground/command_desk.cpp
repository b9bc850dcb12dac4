#include "ground/command_desk.hpp"

#include <gondola/msg/elevation.h>
#include <gondola/msg/modes.h>
#include <gondola/msg/pivot.h>

#include <cmath>

#include "ground/mode_commands.hpp"
#include "runtime/clock.hpp"
#include "runtime/registry.hpp"

namespace gondola::ground {

using nlohmann::json;

namespace {
constexpr double kAckTimeoutS = 5.0;

double utc_now_s() { return static_cast<double>(wall_ns()) * 1e-9; }

std::string text_member(const json& body, const char* name) {
  const auto it = body.find(name);
  if (it == body.end()) throw BadCommand(std::string("member \"") + name + "\" is missing");
  if (!it->is_string()) throw BadCommand(std::string("member \"") + name + "\" must be text");
  return it->get<std::string>();
}

double number_member(const json& body, const std::string& name) {
  const auto& v = body.at(name);
  if (!v.is_number()) throw BadCommand("member \"" + name + "\" must be a number, not " + v.dump());
  const double x = v.get<double>();
  if (!std::isfinite(x)) throw BadCommand("member \"" + name + "\" must be finite");
  return x;
}

uint32_t count_member(const json& body, const std::string& name) {
  const double x = number_member(body, name);
  if (x < 0 || x > 1e6 || x != std::floor(x)) throw BadCommand("member \"" + name + "\" must be a whole number in 0..1000000");
  return static_cast<uint32_t>(x);
}

template <class Map>
auto choice_member(const json& body, const char* name, const Map& choices) {
  const std::string text = text_member(body, name);
  const auto it = choices.find(text);
  if (it == choices.end()) {
    std::string all;
    for (const auto& [k, v] : choices) all += (all.empty() ? "" : ", ") + k;
    throw BadCommand(std::string("member \"") + name + "\" is \"" + text + "\"; expected one of " + all);
  }
  return it->second;
}

json outcome_json(const dds::CommandOutcome& o) {
  const char* status = o.status == dds::CommandOutcome::Status::accepted ? "accepted"
                       : o.status == dds::CommandOutcome::Status::refused ? "refused"
                                                                           : "timeout";
  return {{"status", status}, {"reason", o.reason}, {"command_id", o.command_id}, {"value", o.value}};
}

// The component of `type` in the deployment, or `fallback` (the name the shipped deployments use).
std::string component_of_type(const std::optional<DeploymentSpec>& d, const std::string& type, const std::string& fallback) {
  if (d)
    for (const auto& p : d->processes)
      for (const auto& t : p.tasks)
        for (const auto& c : t.components)
          if (c.type == type) return c.name;
  return fallback;
}

// A copy of a component checks one value alone; its whole-set checks are the board's.
bool no_cross_check(Reason&) { return true; }

json parameter_form(const ParameterInfo& p, const Parameters& values) {
  static const char* kTypes[] = {"bool", "integer", "choice", "number"};
  json f = {{"name", p.name}, {"type", kTypes[static_cast<int>(p.type)]}, {"unit", p.unit},
            {"description", p.description}, {"default", values.text(p.name)}};
  if (p.type == ParameterType::real || p.type == ParameterType::integer) {
    f["min"] = p.min;
    f["max"] = p.max;
  }
  if (p.type == ParameterType::choice) f["choices"] = p.choices;
  return f;
}
}  // namespace

CommandDesk::CommandDesk(const dds::Domain& domain, const std::optional<DeploymentSpec>& deployment,
                         const std::string& log_path, LogSink also_log)
    : commander_(std::make_unique<dds::Commander>(domain)), also_log_(std::move(also_log)) {
  if (deployment)
    for (const auto& p : deployment->processes)
      for (const auto& t : p.tasks)
        for (const auto& c : t.components) {
          auto component = all_components().create(c.type, c.name);
          Reason reason;
          for (const auto& param : c.params)
            component->parameters().set_text(param.name, param.text, SetOrigin::deployment, reason,
                                             no_cross_check);
          components_.emplace(c.name, std::move(component));
        }
  modes_ = component_of_type(deployment, "ObservingModes", "modes");
  pivot_ = component_of_type(deployment, "PivotLoop", "pivot");
  elevation_ = component_of_type(deployment, "ElevationDrive", "el");
  if (!log_path.empty()) {
    log_file_ = std::fopen(log_path.c_str(), "a");
    if (!log_file_) throw std::runtime_error("cannot write the command log " + log_path);
  }
}

CommandDesk::~CommandDesk() {
  if (log_file_) std::fclose(log_file_);
}

json CommandDesk::forms() const {
  // The mode form's bounds are the modes component's own limits where it declares them.
  const auto modes = components_.find(modes_);
  const auto modes_value = [&](const char* name, double fallback) {
    return modes != components_.end() && modes->second->parameters().has(name) ? modes->second->parameters().get(name)
                                                                                : fallback;
  };
  const auto el_range = [&](bool upper) {
    const ParameterInfo* info = modes != components_.end() ? modes->second->parameters().info("el_min_deg") : nullptr;
    return info ? (upper ? info->max : info->min) : (upper ? 90.0 : 0.0);
  };
  json mode_fields = json::array({
      {{"name", "mode"}, {"type", "choice"}, {"choices", {"stop", "goto", "sine_scan", "science_scan"}}},
      {{"name", "az_deg"}, {"type", "number"}, {"min", 0}, {"max", 360}, {"unit", "deg"}},
      {{"name", "el_deg"}, {"type", "number"}, {"min", el_range(false)}, {"max", el_range(true)}, {"unit", "deg"}},
      {{"name", "center_az_deg"}, {"type", "number"}, {"min", 0}, {"max", 360}, {"unit", "deg"}},
      {{"name", "amplitude_deg"}, {"type", "number"}, {"min", 0}, {"max", modes_value("max_amplitude_deg", 175)}, {"unit", "deg"}},
      {{"name", "accel_dps2"}, {"type", "number"}, {"min", 0}, {"max", modes_value("max_accel_dps2", 5)}, {"unit", "deg/s^2"}},
      {{"name", "el_step_deg"}, {"type", "number"}, {"min", -10}, {"max", 10}, {"unit", "deg"}},
      {{"name", "el_step_every"}, {"type", "integer"}, {"min", 0}, {"max", 1000}, {"unit", "turn-arounds"}},
      {{"name", "el_step_count"}, {"type", "integer"}, {"min", 0}, {"max", 1000000}, {"unit", "steps"}},
  });
  json mode_members_by_mode = json::object();
  for (const auto& [name, spec] : mode_specs())
    mode_members_by_mode[name] = {{"members", spec.members}, {"required", spec.required}};
  json forms = json::array();
  forms.push_back({{"kind", "mode"}, {"to", modes_}, {"label", "Observing mode"}, {"dangerous", false},
                   {"fields", mode_fields}, {"modes", mode_members_by_mode}});
  json pivot_choices = json::array(), el_choices = json::array();
  for (const auto& [name, code] : pivot_modes()) pivot_choices.push_back(name);
  for (const auto& [name, code] : elevation_actions()) el_choices.push_back(name);
  forms.push_back({{"kind", "pivot_mode"}, {"to", pivot_}, {"label", "Pivot mode (twice, the second with confirm)"},
                   {"dangerous", true},
                   {"fields", {{{"name", "mode"}, {"type", "choice"}, {"choices", pivot_choices}},
                               {{"name", "confirm"}, {"type", "bool"}, {"default", false}}}}});
  forms.push_back({{"kind", "elevation"}, {"to", elevation_}, {"label", "Elevation drive"}, {"dangerous", true},
                   {"fields", {{{"name", "action"}, {"type", "choice"}, {"choices", el_choices}}}}});
  json components = json::object();
  for (const auto& [name, c] : components_) {
    json params = json::array();
    for (const ParameterInfo* p : c->parameters().infos())
      if (p->commandable == Commandable::yes) params.push_back(parameter_form(*p, c->parameters()));
    if (!params.empty()) components[name] = params;
  }
  forms.push_back({{"kind", "parameter"}, {"label", "Parameter set"}, {"dangerous", true},
                   {"fields", {{{"name", "component"}, {"type", "text"}}, {{"name", "name"}, {"type", "text"}},
                               {{"name", "value"}, {"type", "text"}}}},
                   {"components", components}});
  return forms;
}

json CommandDesk::check_parameter(const json& body) {
  const std::string component = text_member(body, "component");
  const std::string name = text_member(body, "name");
  const std::string value = text_member(body, "value");
  const auto c = components_.find(component);
  if (components_.empty() || name == kResumeCommand || name == kSafeCommand) return nullptr;  // checked on board only
  if (c == components_.end()) {
    std::string all;
    for (const auto& [n, x] : components_) all += (all.empty() ? "" : ", ") + n;
    throw BadCommand("component \"" + component + "\" is not in the deployment; its components: " + all);
  }
  // The component's own check, on a copy: the same ranges and words as on board. The copy is
  // restored, so it keeps describing what the deployment set, not the last command.
  Parameters& params = c->second->parameters();
  const std::string before = params.has(name) ? params.text(name) : "";
  Reason reason;
  const bool ok = params.set_text(name, value, SetOrigin::command, reason, no_cross_check);
  if (ok) {
    Reason ignored;
    params.set_text(name, before, SetOrigin::deployment, ignored, no_cross_check);
    return nullptr;
  }
  return {{"status", "refused"}, {"reason", std::string(reason.data())}, {"command_id", 0}, {"value", before},
          {"checked_by", "ground (the component's own check; nothing sent)"}};
}

json CommandDesk::send(const json& body) {
  if (!body.is_object()) throw BadCommand("the body must be a JSON object with a \"kind\"");
  const std::string kind = text_member(body, "kind");
  if (kind == "mode") {
    const std::string mode = text_member(body, "mode");
    const ModeSpec spec = choice_member(body, "mode", mode_specs());
    for (const auto& m : spec.required)
      if (!body.contains(m)) throw BadCommand("mode " + mode + " needs member \"" + m + "\"");
    msg::ModeCommand c;
    c.mode(spec.code);
    const auto number = [&](const char* m) { return spec.members.count(m) && body.contains(m) ? number_member(body, m) : 0.0; };
    const auto count = [&](const char* m) { return spec.members.count(m) && body.contains(m) ? count_member(body, m) : 0u; };
    c.az_deg(number("az_deg"));
    c.el_deg(number("el_deg"));
    c.center_az_deg(number("center_az_deg"));
    c.amplitude_deg(number("amplitude_deg"));
    c.accel_dps2(number("accel_dps2"));
    c.el_step_deg(number("el_step_deg"));
    c.el_step_every(count("el_step_every"));
    c.el_step_count(count("el_step_count"));
    return outcome_json(commander_->send(modes_, "command", c, kAckTimeoutS));
  }
  if (kind == "pivot_mode") {
    msg::PivotModeCommand c;
    c.mode(choice_member(body, "mode", pivot_modes()));
    const auto confirm = body.find("confirm");
    if (confirm != body.end() && !confirm->is_boolean()) throw BadCommand("member \"confirm\" must be true or false");
    c.confirm(confirm != body.end() && confirm->get<bool>());
    return outcome_json(commander_->send(pivot_, "mode_command", c, kAckTimeoutS));
  }
  if (kind == "elevation") {
    msg::ElevationCommand c;
    c.action(choice_member(body, "action", elevation_actions()));
    return outcome_json(commander_->send(elevation_, "command", c, kAckTimeoutS));
  }
  if (kind == "parameter") {
    if (json refused = check_parameter(body); !refused.is_null()) return refused;
    return outcome_json(commander_->set_parameter(text_member(body, "component"), text_member(body, "name"),
                                                  text_member(body, "value"), kAckTimeoutS));
  }
  throw BadCommand("kind \"" + kind + "\" is not a command; expected mode, pivot_mode, elevation or parameter");
}

json CommandDesk::execute(const json& body, const std::string& who) {
  std::lock_guard<std::mutex> lock(mutex_);
  json entry = {{"t", utc_now_s()}, {"who", who}, {"what", body}};
  try {
    json answer = send(body);
    entry["answer"] = answer;
    entry["answered_t"] = utc_now_s();
    log(entry);
    return answer;
  } catch (const BadCommand& e) {
    entry["answer"] = {{"status", "malformed"}, {"reason", e.what()}};
    log(entry);
    throw;
  }
}

void CommandDesk::log(const json& entry) {
  std::lock_guard<std::mutex> lock(log_mutex_);
  if (log_file_) {
    std::fprintf(log_file_, "%s\n", entry.dump().c_str());
    std::fflush(log_file_);
  }
  if (also_log_) also_log_(entry);
  new_entries_.push_back(entry);
}

std::vector<json> CommandDesk::take_log() {
  std::lock_guard<std::mutex> lock(log_mutex_);
  return std::exchange(new_entries_, {});
}

}  // namespace gondola::ground

#include "runtime/component.hpp"

#include <algorithm>

#include <cstdarg>

#include "runtime/fixed_text.hpp"

namespace gondola {

const char* lifecycle_name(Lifecycle s) {
  switch (s) {
    case Lifecycle::unconfigured: return "unconfigured";
    case Lifecycle::configured: return "configured";
    case Lifecycle::running: return "running";
    case Lifecycle::safe: return "safe";
    case Lifecycle::fault: return "fault";
  }
  return "?";
}

PortBase::PortBase(Component& owner, std::string name, const std::string& type_name)
    : owner_(owner), name_(std::move(name)), type_name_(type_name), now_ns_(&owner.now_ref()) {}

std::string PortBase::full_name() const { return owner_.name() + "." + name_; }

InputBase::InputBase(Component& owner, std::string name, const std::string& type_name, InputKind kind)
    : PortBase(owner, std::move(name), type_name), kind_(kind) {
  owner.register_port(*this);
}

OutputBase::OutputBase(Component& owner, std::string name, const std::string& type_name, Delivery delivery)
    : PortBase(owner, std::move(name), type_name), delivery_(delivery) {
  owner.register_port(*this);
}

void InputBase::mark_connected(const std::string& by) {
  if (connected_)
    throw std::logic_error(full_name() + " is already connected from " + connected_from_ + "; cannot also take " + by);
  connected_ = true;
  connected_from_ = by;
}

Component::Component(std::string name) : name_(std::move(name)), parameters_(name_), events_(name_, now_ns_) {}

void Component::configure() {
  Reason reason{};
  if (!check_parameters(reason)) throw ConfigError(name_ + ": " + std::string(text_of(reason)));
  on_configure();
  on_parameters_changed();
  enter(Lifecycle::configured, EventLog::kNone);
}

void Component::start() {
  if (state() == Lifecycle::unconfigured) configure();
  on_start();
  events_.take_fatal();
  enter(Lifecycle::running, EventLog::kNone);
}

void Component::enter(Lifecycle s, EventLog::Id why) {
  // The key first: whoever sees the state (acquire) sees the event that caused it.
  fault_event_.store(why, std::memory_order_relaxed);
  state_.store(s, std::memory_order_release);
}

std::string_view Component::fault_key() const {
  if (state() != Lifecycle::fault) return {};
  const EventLog::Id id = fault_event_.load(std::memory_order_relaxed);
  return id == EventLog::kNone ? std::string_view() : std::string_view(events_.key(id));
}

void Component::step(const Tick& tick) {
  now_ns_ = tick.time_ns;
  for (auto* in : inputs_) in->refresh(tick.period_ns);
  if (!held()) {
    on_step(tick);
    settle_after_step();
  }
  // Also in the step that found the fault: what on_step wrote is overwritten before anyone reads it.
  if (held()) write_safe_outputs(tick);
}

bool Component::has_safe_state() const {
  return std::any_of(outputs_.begin(), outputs_.end(), [](const OutputBase* o) { return o->has_safe_sample(); });
}

void Component::write_safe_outputs(const Tick&) {
  for (auto* out : outputs_) out->write_safe();
}

void Component::settle_after_step() {
  EventLog::Id why = events_.take_fatal();
  if (why == EventLog::kNone) why = fault_requested_;
  if (why != EventLog::kNone) {
    enter(Lifecycle::fault, why);
  } else if (safe_requested_) {
    enter(Lifecycle::safe, EventLog::kNone);
  }
  fault_requested_ = EventLog::kNone;
  safe_requested_ = false;
}

void Component::fault(EventLog::Id why, const char* fmt, ...) {
  va_list args;
  va_start(args, fmt);
  events_.raisev(why, fmt, args);
  va_end(args);
  // A kind declared fatal is taken from the event log; any other kind still means fault here.
  if (fault_requested_ == EventLog::kNone) fault_requested_ = why;
}

bool Component::resume(Reason& reason) {
  const Lifecycle s = state();
  if (s != Lifecycle::safe && s != Lifecycle::fault) {
    format_text(reason, "%s is %s, not in fault or safe: nothing to resume", name_.c_str(), lifecycle_name(s));
    return false;
  }
  on_resume();
  events_.take_fatal();
  enter(Lifecycle::running, EventLog::kNone);
  return true;
}

bool Component::set_parameter(std::string_view name, double value, SetOrigin origin, Reason& reason) {
  const bool ok = parameters_.set(name, value, origin, reason, [this](Reason& r) { return check_parameters(r); });
  if (ok) on_parameters_changed();
  return ok;
}

bool Component::set_parameter_text(std::string_view name, std::string_view text, SetOrigin origin, Reason& reason) {
  const bool ok = parameters_.set_text(name, text, origin, reason, [this](Reason& r) { return check_parameters(r); });
  if (ok) on_parameters_changed();
  return ok;
}

PortBase* Component::find_port(std::string_view port_name) const {
  for (auto* p : inputs_)
    if (p->name() == port_name) return p;
  for (auto* p : outputs_)
    if (p->name() == port_name) return p;
  return nullptr;
}

std::vector<std::string> Component::port_names() const {
  std::vector<std::string> out;
  for (auto* p : inputs_) out.push_back(p->name());
  for (auto* p : outputs_) out.push_back(p->name());
  return out;
}

bool Component::command_safe(Reason& reason) {
  const Lifecycle s = state();
  if (s != Lifecycle::running) {
    format_text(reason, "%s is %s, not running: only a running component can be put in safe", name_.c_str(),
                lifecycle_name(s));
    return false;
  }
  enter(Lifecycle::safe, EventLog::kNone);
  return true;
}

}  // namespace gondola

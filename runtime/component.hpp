#pragma once
// The component base class. A component is a plain object with ports, parameters and events;
// it knows nothing of threads, processes, clocks or transports. Time comes in with each step.
#include <atomic>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

#include "runtime/events.hpp"
#include "runtime/parameter.hpp"
#include "runtime/port.hpp"
#include "runtime/tick.hpp"

namespace gondola {

// configured -> running -> (safe | fault) -> running again by a resume command. In safe and fault
// the framework no longer calls on_step; it writes the declared safe outputs instead
// (docs/architecture.md, "Faults and safe states"). Telemetered (heartbeat, task timing).
enum class Lifecycle : uint8_t { unconfigured = 0, configured = 1, running = 2, safe = 3, fault = 4 };
const char* lifecycle_name(Lifecycle s);

// A configuration that cannot run, with the reason. Thrown before anything starts.
struct ConfigError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

// A numeric summary a component contributes to a run's report (no JSON in components).
class MetricSink {
 public:
  virtual ~MetricSink() = default;
  virtual void metric(const std::string& name, double value) = 0;
};

class Component {
 public:
  explicit Component(std::string name);
  Component(const Component&) = delete;
  Component& operator=(const Component&) = delete;
  virtual ~Component() = default;

  const std::string& name() const { return name_; }
  // Any thread (the DDS bridge reads it for the heartbeat); written by the stepping thread.
  Lifecycle state() const { return state_.load(std::memory_order_acquire); }
  // Safe or fault: the component's own work is not run, its safe outputs are written instead.
  bool held() const {
    const Lifecycle s = state();
    return s == Lifecycle::safe || s == Lifecycle::fault;
  }
  // The key of the event that put the component in fault ("e2_non_finite"); empty when running,
  // in safe, or in fault without an event. Any thread (keys never change after construction).
  std::string_view fault_key() const;

  // Framework side. configure() validates the whole parameter set (throws ConfigError);
  // start() enters `running`; step() refreshes inputs, then runs the component's work.
  void configure();
  void start();
  // Running: refreshes the inputs and calls on_step(); a fatal event raised or fault() reported
  // in it enters fault, and that step already ends on the safe samples. Safe or fault: refreshes
  // the inputs and writes the safe samples only.
  void step(const Tick& tick);
  // Between steps, from the ground (the "resume" pseudo-parameter, runtime/task.cpp): fault or
  // safe -> running, after on_resume(). Refused with a reason, changing nothing, in any other state.
  bool resume(Reason& reason);
  // Between steps, from the ground (the "safe" pseudo-parameter): running -> safe, its safe
  // outputs written from the next step on. Refused with a reason in any other state.
  bool command_safe(Reason& reason);
  // Whether the component has a safe state to hold (a safe sample on some output, or its own
  // write_safe_outputs): what a restarted process starts in until the ground resumes it.
  virtual bool has_safe_state() const;
  // Part of the simulation harness (the plant, the scorer), not flight software: it may read the
  // plant's truth outputs (OutputBase::truth) in any deployment.
  virtual bool simulation_side() const { return false; }

  // Between steps: one parameter change with the component's cross-check. Allocation-free.
  // The text form is what deployments and commands carry ("true", "alpha_req", "0.5"); the
  // number form is for code (a flag as 0/1, a choice as its enumerator's value).
  bool set_parameter(std::string_view name, double value, SetOrigin origin, Reason& reason);
  bool set_parameter_text(std::string_view name, std::string_view text, SetOrigin origin, Reason& reason);

  Parameters& parameters() { return parameters_; }
  const Parameters& parameters() const { return parameters_; }
  EventLog& events() { return events_; }
  const EventLog& events() const { return events_; }
  const std::vector<InputBase*>& inputs() const { return inputs_; }
  const std::vector<OutputBase*>& outputs() const { return outputs_; }
  PortBase* find_port(std::string_view port_name) const;
  std::vector<std::string> port_names() const;

  virtual void report(MetricSink&) const {}

  // Ports register themselves with their owner on construction.
  void register_port(InputBase& p) { inputs_.push_back(&p); }
  void register_port(OutputBase& p) { outputs_.push_back(&p); }
  const int64_t& now_ref() const { return now_ns_; }

 protected:
  virtual void on_configure() {}
  virtual void on_start() {}
  virtual void on_step(const Tick& tick) = 0;
  // Leaving fault or safe: state from before the fault must not carry over blindly (an integrator
  // wound up against a broken sensor, a power sequence the safe outputs cut). By default the same
  // reset as at start; a component overrides it to keep what is still true (run statistics, a
  // mode the ground chose).
  virtual void on_resume() { on_start(); }
  // Checks the parameter set as a whole (e.g. alpha_pk*A within limits); fills `reason` if not.
  virtual bool check_parameters(Reason& /*reason*/) const { return true; }
  // Called after any accepted parameter change, to refresh derived values.
  virtual void on_parameters_changed() {}

  // From on_step: the component found that its own work can no longer be trusted (a non-finite
  // value it computed, a broken invariant). Raises `why` (declare it with declare_fault) and enters
  // fault at the end of this step: from then on its declared safe outputs are written in place of
  // on_step until the ground resumes it. The component should return without writing outputs.
  __attribute__((format(printf, 3, 4))) void fault(EventLog::Id why, const char* fmt, ...);
  // Constructor: an event kind that means fault (Severity::fatal; raising it is the same as fault()).
  EventLog::Id declare_fault(std::string key) { return events_.declare(std::move(key), Severity::fatal); }
  // Constructor: the sample `port` carries, written every step, while the component is in fault
  // or safe (e.g. a DAC at 0, a drive disabled). An output with none declared is not written then.
  // May be declared again from on_step when what is safe depends on the component's state (the
  // pivot's drive mode): a copy, no allocation.
  template <Message T>
  void safe_output(Output<T>& port, const T& sample) {
    port.set_safe_sample(sample);
  }
  // In fault or safe, every step in place of on_step: writes each output's declared safe sample.
  // Override only when reaching the safe state takes a sequence the component's own state machine
  // keeps (the elevation drive engages its brakes before it cuts power); keep it to that, and
  // allocation-free like a step.
  virtual void write_safe_outputs(const Tick& tick);
  // From on_step: hold the component at its safe outputs from the end of this step until resumed,
  // without a fault (raise an event saying why).
  void enter_safe() { safe_requested_ = true; }
  int64_t now_ns() const { return now_ns_; }

  // Helpers for declaring parameters and events in the constructor.
  // The spec holds the default; the member is set to it here.
  void param(double& storage, const RealSpec& spec) { parameters_.declare(spec, storage); }
  void param(bool& storage, const FlagSpec& spec) { parameters_.declare(spec, storage); }
  template <std::integral I>
  requires(!std::same_as<I, bool>) void param(I& storage, const IntegerSpec& spec) {
    parameters_.declare(spec, storage);
  }
  template <class E>
  requires std::is_enum_v<E>
  void param(E& storage, const ChoiceSpec<E>& spec) { parameters_.declare(spec, storage); }

 private:
  void settle_after_step();
  void enter(Lifecycle s, EventLog::Id why);

  std::string name_;
  std::atomic<Lifecycle> state_{Lifecycle::unconfigured};
  std::atomic<EventLog::Id> fault_event_{EventLog::kNone};
  EventLog::Id fault_requested_ = EventLog::kNone;
  bool safe_requested_ = false;
  int64_t now_ns_ = 0;
  Parameters parameters_;
  EventLog events_;
  std::vector<InputBase*> inputs_;
  std::vector<OutputBase*> outputs_;
};

}  // namespace gondola

#include "runtime/process/runner.hpp"

#include <algorithm>
#include <chrono>
#include <mutex>
#include <csignal>
#include <cstdio>
#include <thread>

#include "runtime/process/deployment_check.hpp"
#include "runtime/process/report_json.hpp"
#include "runtime/assembly.hpp"
#include "runtime/clock.hpp"
#include "runtime/cpu_placement.hpp"
#include "runtime/dds/bridge.hpp"
#include "runtime/dds/lockstep.hpp"
#include "runtime/deployment.hpp"
#include "runtime/rt_executor.hpp"
#include "runtime/fixed_text.hpp"
#include "runtime/live_status.hpp"
#include "runtime/sim_executor.hpp"

namespace gondola::process {

std::atomic<bool>& stop_requested() {
  static std::atomic<bool> flag{false};
  return flag;
}

void install_stop_handlers() {
  struct sigaction sa {};
  sa.sa_handler = [](int) { stop_requested().store(true); };
  sigemptyset(&sa.sa_mask);
  sigaction(SIGINT, &sa, nullptr);
  sigaction(SIGTERM, &sa, nullptr);
}

namespace {

using Clock = std::chrono::steady_clock;

double seconds_since(Clock::time_point t0) { return std::chrono::duration<double>(Clock::now() - t0).count(); }

// Timed parameter commands (an observer's), in time order, applied between steps like any command.
struct TimedParameters {
  std::vector<TimedParameterSet> params;
  std::size_t next = 0;
  nlohmann::json acks = nlohmann::json::array();
};

void push_due_parameters(Assembly& assembly, TimedParameters& tp, int64_t now_ns) {
  while (tp.next < tp.params.size() && static_cast<int64_t>(tp.params[tp.next].at_s * 1e9) <= now_ns) {
    const auto& p = tp.params[tp.next++];
    msg::ParameterSet set;
    set.command_id(static_cast<uint32_t>(tp.next));
    copy_text(set.component_name(), p.component);
    copy_text(set.name(), p.name);
    copy_text(set.value(), p.value);
    assembly.task_of(p.component)->parameter_inbox().push(set);
  }
}

void collect_parameter_acks(Assembly& assembly, TimedParameters& tp, bool quiet) {
  msg::ParameterAck ack;
  for (const auto& task : assembly.tasks())
    while (task->parameter_outbox().pop(ack)) {
      const std::string who = std::string(text_of(ack.component_name())) + "." + std::string(text_of(ack.name()));
      tp.acks.push_back({{"command_id", ack.command_id()},
                         {"parameter", who},
                         {"accepted", ack.accepted()},
                         {"value", std::string(text_of(ack.value()))},
                         {"reason", std::string(text_of(ack.reason()))}});
      if (!quiet && !ack.accepted())
        std::fprintf(stderr, "gondola: timed parameter %s refused: %s\n", who.c_str(),
                     std::string(text_of(ack.reason())).c_str());
    }
}

// `link`: in lockstep with other processes, each stretch as far as they allow (runtime/dds/lockstep.hpp).
void run_simulated(Assembly& assembly, double duration_s, const RunOptions& options, nlohmann::json& events,
                   TimedParameters& timed, const std::vector<TaskStall>& stalls, dds::LockstepLink* link) {
  SimulatedExecutor executor;
  for (const auto& t : assembly.tasks()) executor.add(*t);
  for (const auto& st : stalls)
    for (const auto& t : assembly.tasks())
      if (t->name() == st.task) executor.stall(*t, st.plan);
  const int64_t end_ns = static_cast<int64_t>(duration_s * 1e9);
  const int64_t chunk_ns = 1'000'000'000;
  const auto t0 = Clock::now();
  auto last_progress = t0;
  for (int64_t t = 0; t < end_ns && !stop_requested().load();) {
    int64_t until = std::min(end_ns, t + chunk_ns);
    if (timed.next < timed.params.size())
      until = std::min(until, std::max(t + 1, static_cast<int64_t>(timed.params[timed.next].at_s * 1e9) + 1));
    if (link) until = std::min(until, link->wait_for_grant(executor.next_release_ns(), stop_requested()));
    push_due_parameters(assembly, timed, t);
    executor.run_until(until);
    t = std::max(t, until);
    if (link) link->publish(executor.next_release_ns());
    collect_parameter_acks(assembly, timed, options.quiet);
    drain_events(assembly.components(), events, options.quiet);
    if (!options.quiet && std::chrono::duration<double>(Clock::now() - last_progress).count() > 2.0) {
      last_progress = Clock::now();
      std::fprintf(stderr, "  simulated %.0f / %.0f s (%.1fx real time)\n", t * 1e-9, duration_s,
                   t * 1e-9 / seconds_since(t0));
    }
  }
  if (link && !stop_requested().load()) link->publish(end_ns, true);
}

nlohmann::json lockstep_json(const dds::LockstepStats& s) {
  return {{"frames_sent", s.frames_sent}, {"frames_received", s.frames_received}, {"samples_sent", s.samples_sent},
          {"samples_received", s.samples_received}, {"bytes_sent", s.bytes_sent}, {"waited_s", s.waited_s}};
}

// A lockstep run that did not reach its end has no result (the others' samples stopped coming):
// its report says why, with no section an observer would add, and it throws.
void run_lockstep(Assembly& assembly, double duration_s, const RunOptions& options, nlohmann::json& events,
                  TimedParameters& timed, const std::vector<TaskStall>& stalls, dds::LockstepLink& link,
                  nlohmann::json& report) {
  std::string failure;
  try {
    if (link.join(stop_requested())) {
      if (!options.quiet) std::fprintf(stderr, "gondola: lockstep: every process joined; running\n");
      run_simulated(assembly, duration_s, options, events, timed, stalls, &link);
    }
  } catch (const dds::LockstepError& e) {
    failure = e.what();
  }
  report["lockstep"] = lockstep_json(link.stats());
  if (failure.empty() && stop_requested().load()) failure = "stopped before the end (a signal)";
  if (failure.empty()) return;
  link.farewell(failure);
  report["lockstep"]["error"] = failure;
  report["result"] = "none: the lockstep run did not reach its end";
  report["events"] = events;
  if (!options.out_dir.empty()) write_json(options.out_dir, "report.json", report);
  throw dds::LockstepError(failure);
}

// A restarted process has lost what it was doing: its components with a safe state hold it and
// wait for the ground rather than pick up where a dead process left off.
nlohmann::json hold_in_safe_after_restart(Assembly& assembly, const RunOptions& options) {
  nlohmann::json held = nlohmann::json::array();
  std::string names;
  for (Component* c : assembly.components()) {
    Reason reason{};
    if (c->has_safe_state() && c->command_safe(reason)) {
      held.push_back(c->name());
      names += " " + c->name();
    }
  }
  if (!options.quiet)
    std::fprintf(stderr, "gondola: restart %d: starting in safe:%s; resume them (gondola resume%s) and command again\n",
                 options.restart, names.c_str(), names.c_str());
  return {{"number", options.restart}, {"started_in_safe", held}};
}

void run_realtime(Assembly& assembly, double duration_s, const RunOptions& options, nlohmann::json& events,
                  nlohmann::json& report) {
  // Before any thread exists (DDS's, the bridge's, the tasks'): they all inherit this CPU set.
  const std::set<int> reserved = reserved_cpus(assembly.spec(), options.process);
  const CpuPlacement placement = keep_off(reserved);
  report["cpus"] = {{"reserved_for_realtime", reserved}, {"other_threads_on", placement.allowed}};
  if (!placement.note.empty()) {
    report["cpus"]["note"] = placement.note;
    if (!options.quiet) std::fprintf(stderr, "gondola: warning: %s\n", placement.note.c_str());
  }
  RealtimeExecutor executor;
  for (const auto& t : assembly.tasks()) executor.add(*t);
  const auto cpu_before = read_cpu_times();

  // Components that show a console line (a monitor process): printed once a second, with the
  // health of every process as the bridge hears it.
  std::vector<LiveStatus*> live;
  for (Component* c : assembly.components())
    if (auto* l = dynamic_cast<LiveStatus*>(c)) live.push_back(l);

  // With a bridge, its thread is the one consumer of event records; it hands them back here.
  std::mutex events_mutex;
  std::unique_ptr<dds::Bridge> bridge;
  if (options.dds) {
    dds::BridgeOptions bo;
    bo.domain = options.domain >= 0 ? options.domain : assembly.spec().domain;
    bo.process = options.process.empty() ? assembly.spec().name : options.process;
    bo.now_ns = [&executor] { return executor.now_ns(); };
    bo.realtime = [&executor] { return executor.realtime(); };
    bo.watch_health = !live.empty();
    bo.security_dir = options.security_dir.empty() ? assembly.spec().security_dir : options.security_dir;
    bo.on_event = [&](const EventRecord& r) {
      std::lock_guard<std::mutex> lock(events_mutex);
      events.push_back(event_json(r));
      if (!options.quiet) print_event(r);
    };
    bridge = std::make_unique<dds::Bridge>(assembly, bo);
    report["dds_domain"] = bo.domain;
  }
  executor.start();
  if (bridge) bridge->start();
  const auto t0 = Clock::now();
  auto next_line = t0 + std::chrono::seconds(1);
  std::string line;
  while (seconds_since(t0) < duration_s && !stop_requested().load()) {
    std::this_thread::sleep_for(std::chrono::milliseconds(100));
    if (!bridge) drain_events(assembly.components(), events, options.quiet);
    if (!live.empty() && Clock::now() >= next_line) {
      next_line += std::chrono::seconds(1);
      for (auto* l : live) {
        if (!l->live_status(line)) continue;
        if (bridge) {
          const dds::HealthView h = bridge->health();
          char health[160];
          std::snprintf(health, sizeof health, "  | procs %d/%zu  slips %llu  lost %llu (reliable %llu)",
                        h.alive(static_cast<double>(monotonic_ns()) * 1e-9), h.processes.size(),
                        static_cast<unsigned long long>(h.slips), static_cast<unsigned long long>(h.lost),
                        static_cast<unsigned long long>(h.lost_reliable));
          line += health;
        }
        std::fprintf(stderr, "%s\n", line.c_str());
      }
    }
  }
  executor.stop();
  report["machine"] = machine_json(cpu_shares(cpu_before, read_cpu_times()));
  if (bridge) {
    bridge->stop();
    nlohmann::json topics = nlohmann::json::array();
    for (const auto& s : bridge->stats()) {
      nlohmann::json t = {{"topic", s.topic}, {"type", s.type}, {"direction", s.direction}, {"reliable", s.reliable},
                          {"samples", s.samples}, {"lost", s.lost}, {"dropped", s.dropped},
                          {"duplicates", s.duplicates}, {"writer_restarts", s.restarts}};
      if (s.direction == "in" && s.samples > 0)
        t["age_us"] = {{"p50", s.age_p50_ns * 1e-3}, {"p99", s.age_p99_ns * 1e-3}, {"max", s.age_max_ns * 1e-3},
                       {"max_at_s", s.age_max_at_ns * 1e-9}};
      topics.push_back(t);
    }
    report["dds"] = topics;
  } else {
    drain_events(assembly.components(), events, options.quiet);
  }
  report["realtime"] = executor.realtime();
  if (!executor.realtime()) report["realtime_warning"] = executor.realtime_warning();
}

}  // namespace

nlohmann::json run_deployment(const RunOptions& options, const Registry& registry) {
  const DeploymentSpec spec = load_checked_deployment(options.deployment_file, registry);
  if (options.lockstep && (options.realtime || options.process.empty()))
    throw std::invalid_argument("lockstep runs one process of a deployment on simulated time: give --process, "
                                "without --realtime");
  Assembly assembly(spec, registry, options.process,
                    options.realtime ? Threading::thread_per_task : Threading::single_thread);
  if (!assembly.remote_endpoints().empty() && !options.quiet && !(options.realtime && options.dds) &&
      !options.lockstep)
    std::fprintf(stderr, "gondola: warning: %zu connection(s) cross to other processes; they carry nothing in this run\n",
                 assembly.remote_endpoints().size());
  RunPlan plan;
  plan.duration_s = options.duration_s;
  plan.realtime = options.realtime;
  plan.restart = options.restart;
  for (RunObserver* o : options.observers) o->prepare(assembly, plan);
  const double duration_s = plan.duration_s.value_or(10.0);
  if (options.realtime && (!plan.timed.empty() || !plan.stalls.empty()))
    throw std::invalid_argument("timed parameter sets and task stalls run on simulated time only");
  TimedParameters timed;
  timed.params = plan.timed;
  std::stable_sort(timed.params.begin(), timed.params.end(),
                   [](const auto& a, const auto& b) { return a.at_s < b.at_s; });
  std::unique_ptr<dds::LockstepLink> link;
  if (options.lockstep) {
    dds::LockstepOptions lo;
    lo.domain = options.domain >= 0 ? options.domain : spec.domain;
    lo.process = options.process;
    lo.quiet = options.quiet;
    link = std::make_unique<dds::LockstepLink>(assembly, lo);
  }
  assembly.start();
  nlohmann::json report = plan.report.is_object() ? plan.report : nlohmann::json::object();
  if (options.restart > 0) report["restart"] = hold_in_safe_after_restart(assembly, options);
  report["deployment"] = spec.name;
  report["file"] = spec.file;
  if (!options.process.empty()) report["process"] = options.process;
  report["executor"] = options.realtime ? "realtime" : options.lockstep ? "simulated, in lockstep" : "simulated";
  nlohmann::json events = nlohmann::json::array();

  const auto t0 = Clock::now();
  if (options.realtime) {
    run_realtime(assembly, duration_s, options, events, report);
  } else if (link) {
    run_lockstep(assembly, duration_s, options, events, timed, plan.stalls, *link, report);
  } else {
    run_simulated(assembly, duration_s, options, events, timed, plan.stalls, nullptr);
  }
  const double wall_s = seconds_since(t0);

  double sim_s = 0.0;
  nlohmann::json tasks = nlohmann::json::object();
  for (const auto& t : assembly.tasks()) {
    tasks[t->name()] = task_json(*t, options.realtime);
    sim_s = std::max(sim_s, static_cast<double>(t->stats().ticks.load()) / t->rate().hz());
  }
  report["sim_time_s"] = options.realtime ? wall_s : std::min(sim_s, duration_s);
  report["wall_time_s"] = wall_s;
  report["realtime_factor"] = wall_s > 0 ? report["sim_time_s"].get<double>() / wall_s : 0.0;
  report["tasks"] = tasks;
  if (options.realtime) report["timing_note"] = timing_note(tasks, report["machine"]);
  nlohmann::json components = nlohmann::json::object();
  for (auto* c : assembly.components()) components[c->name()] = component_metrics(*c);
  report["components"] = components;
  nlohmann::json stale = nlohmann::json::object();
  for (auto* c : assembly.components())
    for (auto* in : c->inputs())
      if (in->kind() == InputKind::Sampled && in->connected()) stale[in->full_name()] = in->stale_steps();
  report["stale_input_steps"] = stale;
  report["events"] = events;
  report["stopped_early"] = stop_requested().load();
  if (!timed.acks.empty()) report["parameter_acks"] = timed.acks;
  for (RunObserver* o : options.observers) o->finish(assembly, report, options.out_dir);
  if (!options.out_dir.empty()) write_json(options.out_dir, "report.json", report);
  return report;
}

}  // namespace gondola::process

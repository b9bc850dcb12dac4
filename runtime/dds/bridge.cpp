#include "runtime/dds/bridge.hpp"

#include <unistd.h>

#include <cstdio>
#include <ctime>
#include <stdexcept>

#include <fastdds/dds/core/condition/GuardCondition.hpp>
#include <fastdds/dds/core/condition/StatusCondition.hpp>
#include <fastdds/dds/core/condition/WaitSet.hpp>
#include <fastdds/dds/publisher/DataWriter.hpp>
#include <fastdds/dds/subscriber/DataReader.hpp>
#include <fastdds/dds/subscriber/SampleInfo.hpp>

#include <gondola/msg/system.h>

#include "runtime/clock.hpp"
#include "runtime/dds/matched.hpp"
#include "runtime/fixed_text.hpp"
#include "runtime/bridge_plan.hpp"

namespace gondola::dds {

namespace {

const TypeGlue& glue_for(const std::string& type_name, const std::string& where) {
  const TypeGlue* g = find_glue(type_name);
  if (!g) throw std::runtime_error(where + ": no DDS type support for " + type_name + " (is it declared in idl/?)");
  return *g;
}

void fill_timing(msg::TaskTiming& t, const Task& task) {
  const TaskStats& s = task.stats();
  auto us = [](int64_t ns) { return static_cast<double>(ns) / 1000.0; };
  copy_text(t.task_name(), task.name());
  t.rate_hz(task.rate().hz());
  t.realtime(s.realtime.load());
  t.ticks(s.ticks.load());
  t.slips(s.slips.load());
  t.lateness_p50_us(us(s.lateness_ns.quantile(0.5)));
  t.lateness_p90_us(us(s.lateness_ns.quantile(0.9)));
  t.lateness_p99_us(us(s.lateness_ns.quantile(0.99)));
  t.lateness_p999_us(us(s.lateness_ns.quantile(0.999)));
  t.lateness_max_us(us(s.lateness_ns.max()));
  t.exec_p50_us(us(s.exec_ns.quantile(0.5)));
  t.exec_p90_us(us(s.exec_ns.quantile(0.9)));
  t.exec_p99_us(us(s.exec_ns.quantile(0.99)));
  t.exec_p999_us(us(s.exec_ns.quantile(0.999)));
  t.exec_max_us(us(s.exec_ns.max()));
  t.longest_slip(s.longest_slip.load());
  if (const auto c = s.thread_counters()) {
    t.page_faults(c->minor_faults + c->major_faults);
    t.involuntary_switches(c->involuntary_switches);
  }
}

// Counts the components in fault or safe and names the first in fault, into a Heartbeat or a
// TaskTiming (both carry the same four fields). Called once per task or process, adding up.
struct HeldCount {
  uint32_t fault = 0, safe = 0;
  std::string_view first_component, first_key;

  void add(const std::vector<Component*>& components) {
    for (const Component* c : components) {
      const Lifecycle s = c->state();
      if (s == Lifecycle::safe) ++safe;
      if (s != Lifecycle::fault) continue;
      if (fault++ == 0) {
        first_component = c->name();
        first_key = c->fault_key();
      }
    }
  }
  template <class M>
  void into(M& m) const {
    m.components_fault(fault);
    m.components_safe(safe);
    copy_text(m.first_fault_component(), first_component);
    copy_text(m.first_fault_key(), first_key);
  }
};

}  // namespace

Bridge::Bridge(Assembly& assembly, BridgeOptions options)
    : assembly_(assembly),
      options_(std::move(options)),
      security_watch_(options_.security_dir.empty() ? nullptr : std::make_unique<SecurityWatch>()),
      participant_(Domain{options_.domain, Security{options_.security_dir, options_.process}},
                   options_.process.empty() ? "gondola" : options_.process, assembly.spec().qos_file,
                   security_watch_.get()) {
  register_type_objects();
  if (!options_.now_ns) options_.now_ns = [] { return monotonic_ns(); };

  for (const PlannedEndpoint& e : bridge_plan(assembly)) {
    if (e.outgoing) {
      add_outbound(static_cast<OutputBase&>(*e.port), e.topic, e.min_interval_ns);
    } else {
      add_inbound(static_cast<InputBase&>(*e.port), e.topic, e.external);
    }
  }
  heartbeat_ = participant_.writer(kHeartbeatTopic, glue_for(type_name_of<msg::Heartbeat>(), "heartbeat"), false);
  timing_ = participant_.writer(kTimingTopic, glue_for(type_name_of<msg::TaskTiming>(), "timing"), false);
  events_ = participant_.writer(kEventsTopic, glue_for(type_name_of<msg::Event>(), "events"), true);
  parameter_ack_ =
      participant_.writer(kParameterAckTopic, glue_for(type_name_of<msg::ParameterAck>(), "parameter_ack"), true);
  parameter_set_ =
      participant_.reader(kParameterSetTopic, glue_for(type_name_of<msg::ParameterSet>(), "parameter_set"), true);
  links_ = participant_.writer(kLinksTopic, glue_for(type_name_of<msg::TopicCounts>(), "links"), false);
  if (options_.watch_health) {
    heartbeat_in_ = participant_.reader(kHeartbeatTopic, glue_for(type_name_of<msg::Heartbeat>(), "heartbeat"), false);
    timing_in_ = participant_.reader(kTimingTopic, glue_for(type_name_of<msg::TaskTiming>(), "timing"), false);
    links_in_ = participant_.reader(kLinksTopic, glue_for(type_name_of<msg::TopicCounts>(), "links"), false);
  }
}

int HealthView::alive(double now_s, double within_s) const {
  int n = 0;
  for (const auto& [name, p] : processes) n += now_s - p.last_heartbeat_s <= within_s ? 1 : 0;
  return n;
}

HealthView Bridge::health() const {
  std::lock_guard<std::mutex> lock(health_mutex_);
  return health_;
}

void Bridge::watch_health() {
  if (!heartbeat_in_) return;
  fdds::SampleInfo info;
  const double now_s = static_cast<double>(monotonic_ns()) * 1e-9;
  msg::Heartbeat hb;
  msg::TaskTiming timing;
  msg::TopicCounts counts;
  std::lock_guard<std::mutex> lock(health_mutex_);
  while (heartbeat_in_->take_next_sample(&hb, &info) == ReturnCode_t::RETCODE_OK) {
    if (!info.valid_data) continue;
    auto& p = health_.processes[std::string(text_of(hb.process_name()))];
    p.last_heartbeat_s = now_s;
    p.realtime = hb.realtime();
    p.uptime_s = hb.uptime_s();
  }
  while (timing_in_->take_next_sample(&timing, &info) == ReturnCode_t::RETCODE_OK) {
    if (!info.valid_data) continue;
    slips_by_task_[std::string(text_of(timing.process_name())) + "/" + std::string(text_of(timing.task_name()))] =
        timing.slips();
  }
  while (links_in_->take_next_sample(&counts, &info) == ReturnCode_t::RETCODE_OK) {
    if (!info.valid_data) continue;
    auto& l = links_by_endpoint_[std::string(text_of(counts.process_name())) + "/" +
                                 std::string(text_of(counts.topic())) + "/" + std::to_string(counts.direction())];
    l.reliable = counts.reliable();
    l.lost = counts.lost();
    l.dropped = counts.dropped();
  }
  health_.slips = 0;
  for (const auto& [k, v] : slips_by_task_) health_.slips += v;
  health_.lost = health_.lost_reliable = health_.dropped = 0;
  for (const auto& [k, l] : links_by_endpoint_) {
    health_.lost += l.lost;
    if (l.reliable) health_.lost_reliable += l.lost;
    health_.dropped += l.dropped;
  }
}

void Bridge::publish_links() {
  msg::TopicCounts c;
  copy_text(c.process_name(), options_.process);
  for (const auto& s : stats()) {
    c.header().seq(++links_seq_);
    c.header().stamp_ns(options_.now_ns());
    copy_text(c.topic(), s.topic);
    c.direction(s.direction == "in" ? 1 : 0);
    c.reliable(s.reliable);
    c.samples(s.samples);
    c.lost(s.lost);
    c.dropped(s.dropped);
    c.age_p50_us(static_cast<double>(s.age_p50_ns) * 1e-3);
    c.age_p99_us(static_cast<double>(s.age_p99_ns) * 1e-3);
    c.age_max_us(static_cast<double>(s.age_max_ns) * 1e-3);
    links_->write(&c);
  }
}

Bridge::~Bridge() { stop(); }

// One writer per topic: an output feeding several inputs of another process is sent once.
void Bridge::add_outbound(OutputBase& port, const std::string& topic, int64_t min_interval_ns) {
  for (const auto& o : out_)
    if (o.glue->topic() == topic) return;
  const TypeGlue& g = glue_for(port.type_name(), port.full_name());
  const bool reliable = port.delivery() == Delivery::every;
  fdds::DataWriter* writer = participant_.writer(topic, g, reliable);
  out_.push_back(OutEndpoint{g.outbound(port, writer, topic, min_interval_ns, bell_for(port)), &g, reliable, writer});
}

Doorbell* Bridge::bell_for(const OutputBase& port) {
  const Task* task = assembly_.task_of(port.owner().name());
  const bool pinned = task && task->options().cpu >= 0 && task->options().priority > 0;
  polled_taps_ = polled_taps_ || pinned;
  return pinned ? nullptr : &doorbell_;
}

// One reader per topic, feeding every input of this process that the topic's output connects to.
void Bridge::add_inbound(InputBase& port, const std::string& topic, bool external) {
  for (auto& i : in_)
    if (i.glue->topic() == topic) return i.glue->feed(port, external);
  const TypeGlue& g = glue_for(port.type_name(), port.full_name());
  // A command queue needs every sample (and its writer delivers each: checked with the
  // deployment); a sampled input takes what comes, from either kind of writer.
  const bool reliable = port.kind() == InputKind::Queued;
  in_.push_back(InEndpoint{g.inbound(participant_.reader(topic, g, reliable), topic), &g, reliable});
  in_.back().glue->feed(port, external);
}

void Bridge::observe_inbound(const std::string& topic, const std::string& type_name,
                             std::function<void(const void*)> observer) {
  for (auto& i : in_)
    if (i.glue->topic() == topic) {
      if (i.type->type_name != type_name)
        throw std::invalid_argument("bridge: topic " + topic + " carries " + i.type->type_name + ", not " + type_name);
      return i.glue->observe(std::move(observer));
    }
  throw std::invalid_argument("bridge: this process reads no topic " + topic);
}

int Bridge::matched(const std::string& topic) const {
  for (const auto& o : out_)
    if (o.glue->topic() == topic) return static_cast<int>(matched_readers(o.writer));
  for (const auto& i : in_)
    if (i.glue->topic() == topic) return static_cast<int>(matched_writers(i.glue->reader()));
  return 0;
}

void Bridge::start() {
  if (in_thread_.joinable()) return;
  stop_ = false;
  started_ns_ = monotonic_ns();
  next_health_ns_ = next_heartbeat_ns_ = started_ns_;
  stamp_to_wall_ns_ = wall_ns() - options_.now_ns();
  waitset_ = std::make_unique<fdds::WaitSet>();
  stop_condition_ = std::make_unique<fdds::GuardCondition>();
  waitset_->attach_condition(*stop_condition_);
  auto attach = [&](fdds::DataReader* r) {
    if (!r) return;
    r->get_statuscondition().set_enabled_statuses(fdds::StatusMask::data_available());
    waitset_->attach_condition(r->get_statuscondition());
  };
  for (auto& in : in_) {
    in.glue->count_ages_from(wall_ns());
    attach(in.glue->reader());
  }
  for (auto* r : {parameter_set_, heartbeat_in_, timing_in_, links_in_}) attach(r);
  in_thread_ = std::thread([this] { run_inbound(); });
  out_thread_ = std::thread([this] { run_outbound(); });
}

void Bridge::stop() {
  stop_ = true;
  if (stop_condition_) stop_condition_->set_trigger_value(true);
  doorbell_.ring();
  if (in_thread_.joinable()) in_thread_.join();
  if (out_thread_.joinable()) out_thread_.join();
}

void Bridge::run_inbound() {
  pthread_setname_np(pthread_self(), "dds-in");
  fdds::ConditionSeq triggered;
  while (!stop_.load(std::memory_order_relaxed)) {
    // The timeout only bounds how long a missed wake-up could go unnoticed; data wakes it at once.
    if (waitset_->wait(triggered, eprosima::fastrtps::Duration_t(1, 0)) != ReturnCode_t::RETCODE_OK) continue;
    for (fdds::Condition* c : triggered) take_inbound(c);
  }
  take_inbound(nullptr);
}

// Takes what `which` reader (or, with nullptr, every reader) has, and hands it on.
void Bridge::take_inbound(fdds::Condition* which) {
  auto is = [which](fdds::DataReader* r) { return r && (!which || which == &r->get_statuscondition()); };
  const int64_t now = options_.now_ns();
  const int64_t wall = wall_ns();
  for (auto& in : in_)
    if (is(in.glue->reader())) in.glue->pump(now, wall);
  if (is(parameter_set_)) route_parameter_sets();
  if (is(heartbeat_in_) || is(timing_in_) || is(links_in_)) watch_health();
}

void Bridge::run_outbound() {
  pthread_setname_np(pthread_self(), "dds-out");
  int64_t next_service = monotonic_ns();
  while (!stop_.load(std::memory_order_relaxed)) {
    int64_t timeout = std::max<int64_t>(0, next_service - monotonic_ns());
    if (polled_taps_) timeout = std::min(timeout, options_.pinned_poll_ns);
    doorbell_.wait(timeout);
    pump_outbound();
    const int64_t mono = monotonic_ns();
    if (mono >= next_service) {
      service(mono);
      next_service = mono + options_.service_ns;
    }
  }
  // A last pass, so nothing written before stop is left behind.
  pump_outbound();
  service(monotonic_ns());
  publish_heartbeat(monotonic_ns());
  publish_timing();
}

void Bridge::pump_outbound() {
  for (auto& out : out_) out.glue->pump(stamp_to_wall_ns_);
}

void Bridge::service(int64_t mono) {
  send_parameter_acks();
  publish_events();
  publish_security_denials();
  if (mono >= next_heartbeat_ns_) {
    publish_heartbeat(mono);
    next_heartbeat_ns_ += kHeartbeatPeriodNs;
    if (next_heartbeat_ns_ < mono) next_heartbeat_ns_ = mono + kHeartbeatPeriodNs;
  }
  if (mono >= next_health_ns_) {
    publish_timing();
    publish_links();
    next_health_ns_ += 1'000'000'000;
    if (next_health_ns_ < mono) next_health_ns_ = mono + 1'000'000'000;
  }
}

void Bridge::publish_heartbeat(int64_t mono_ns) {
  msg::Heartbeat hb;
  hb.header().seq(++heartbeat_seq_);
  hb.header().stamp_ns(options_.now_ns());
  copy_text(hb.process_name(), options_.process);
  hb.pid(static_cast<int32_t>(getpid()));
  hb.count(heartbeat_seq_);
  hb.uptime_s(static_cast<double>(mono_ns - started_ns_) * 1e-9);
  hb.realtime(options_.realtime ? options_.realtime() : false);
  HeldCount process_held;
  for (const auto& task : assembly_.tasks()) process_held.add(task->components());
  process_held.into(hb);
  heartbeat_->write(&hb);
}

void Bridge::publish_timing() {
  for (const auto& task : assembly_.tasks()) {
    msg::TaskTiming t;
    t.header().seq(++timing_seq_);
    t.header().stamp_ns(options_.now_ns());
    copy_text(t.process_name(), options_.process);
    fill_timing(t, *task);
    HeldCount task_held;
    task_held.add(task->components());
    task_held.into(t);
    timing_->write(&t);
  }
}

void Bridge::route_parameter_sets() {
  msg::ParameterSet set;
  fdds::SampleInfo info;
  while (parameter_set_->take_next_sample(&set, &info) == ReturnCode_t::RETCODE_OK) {
    if (!info.valid_data) continue;
    Task* task = assembly_.task_of(std::string(text_of(set.component_name())));
    if (!task) continue;  // another process owns that component
    parameter_commands_.fetch_add(1);
    if (!task->parameter_inbox().push(set)) {
      msg::ParameterAck ack;
      ack.command_id(set.command_id());
      ack.component_name(set.component_name());
      ack.name(set.name());
      ack.accepted(false);
      format_text(ack.reason(), "task %s: parameter command queue full; retry", task->name().c_str());
      ack.header().seq(++ack_seq_);
      parameter_ack_->write(&ack);
    }
  }
}

void Bridge::send_parameter_acks() {
  msg::ParameterAck ack;
  for (const auto& task : assembly_.tasks())
    while (task->parameter_outbox().pop(ack)) {
      ack.header().seq(++ack_seq_);
      ack.header().stamp_ns(options_.now_ns());
      parameter_ack_->write(&ack);
    }
}

void Bridge::write_event(const EventRecord& r) {
  msg::Event e;
  e.header().seq(++event_seq_);
  e.header().stamp_ns(r.time_ns);
  e.component_name(r.component);
  e.severity(static_cast<uint8_t>(r.severity));
  e.count(r.count);
  e.text(r.text);
  e.key(r.key);
  events_->write(&e);
  if (options_.on_event) options_.on_event(r);
}

// What DDS Security kept out, told to the ground once per participant as any other event.
void Bridge::publish_security_denials() {
  if (!security_watch_) return;
  for (const std::string& denial : security_watch_->take_denials()) {
    EventRecord r;
    r.time_ns = options_.now_ns();
    r.severity = Severity::warning;
    r.count = 1;
    copy_text(r.component, std::string_view("security"));
    copy_text(r.key, std::string_view("participant_denied"));
    copy_text(r.text, "denied " + denial);
    write_event(r);
  }
}

void Bridge::publish_events() {
  EventRecord r;
  for (Component* c : assembly_.components()) {
    while (c->events().records().pop(r)) {
      write_event(r);
    }
  }
}

std::vector<TopicStats> Bridge::stats() const {
  std::vector<TopicStats> out;
  for (const auto& o : out_) {
    TopicStats s;
    s.topic = o.glue->topic();
    s.type = o.type->type_name;
    s.direction = "out";
    s.reliable = o.reliable;
    s.samples = o.glue->sent();
    s.dropped = o.glue->dropped();
    out.push_back(s);
  }
  for (const auto& i : in_) {
    TopicStats s;
    s.topic = i.glue->topic();
    s.type = i.type->type_name;
    s.direction = "in";
    s.reliable = i.reliable;
    s.samples = i.glue->received();
    s.lost = i.glue->lost();
    s.duplicates = i.glue->duplicates();
    s.restarts = i.glue->writer_restarts();
    s.age_p50_ns = i.glue->age_ns().quantile(0.5);
    s.age_p99_ns = i.glue->age_ns().quantile(0.99);
    s.age_max_ns = i.glue->age_ns().max();
    s.age_max_at_ns = i.glue->oldest_arrival_ns();
    out.push_back(s);
  }
  return out;
}

}  // namespace gondola::dds

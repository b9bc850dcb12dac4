// Commander (tools.hpp): a ground command out, its acknowledgement back, matched by command_id.
#include <map>
#include <optional>
#include <random>
#include <set>
#include <sstream>

#include <fastdds/dds/publisher/DataWriter.hpp>
#include <fastdds/dds/subscriber/DataReader.hpp>
#include <fastdds/dds/subscriber/SampleInfo.hpp>

#include <gondola/msg/system.h>

#include "runtime/bridge_plan.hpp"
#include "runtime/clock.hpp"
#include "runtime/dds/discovery.hpp"
#include "runtime/dds/glue.hpp"
#include "runtime/dds/matched.hpp"
#include "runtime/dds/tools.hpp"
#include "runtime/fixed_text.hpp"
#include "runtime/topic_names.hpp"

namespace gondola::dds {

namespace {

int64_t seconds_ns(double s) { return static_cast<int64_t>(s * 1e9); }

// Unique enough that an acknowledgement meant for another commander, or for an earlier run, is
// never taken for ours: random, never 0 (0 reads as "no id").
uint32_t fresh_command_id() {
  static std::mt19937 rng{std::random_device{}()};
  uint32_t id = 0;
  while (id == 0) id = static_cast<uint32_t>(rng());
  return id;
}

const TypeGlue& glue_of(const std::string& type_name) {
  const TypeGlue* g = find_glue(type_name);
  if (!g) throw std::runtime_error("no DDS type support for " + type_name);
  return *g;
}

// The component has answered, but other reliable readers of the command (a `gondola topic echo`
// of it, which may have matched this writer only just now) get it by repair, which needs the
// writer alive: wait, briefly, until every reliable reader has acknowledged it.
void let_readers_catch_up(fdds::DataWriter* writer) {
  writer->wait_for_acknowledgments(eprosima::fastrtps::Duration_t(1, 0));
}

// Takes acknowledgements until one answers `id` (true), or CLOCK_MONOTONIC passes `deadline_ns`.
// Others' answers (another commander on the domain) are skipped.
template <class Ack>
bool await_ack(fdds::DataReader* acks, uint32_t id, int64_t deadline_ns, Ack& ack) {
  fdds::SampleInfo info;
  for (;;) {
    while (acks->take_next_sample(&ack, &info) == ReturnCode_t::RETCODE_OK)
      if (info.valid_data && ack.command_id() == id) return true;
    const int64_t left = deadline_ns - monotonic_ns();
    if (left <= 0) return false;
    acks->wait_for_unread_message(eprosima::fastrtps::Duration_t(static_cast<int32_t>(left / 1'000'000'000),
                                                                static_cast<uint32_t>(left % 1'000'000'000)));
  }
}

// The processes holding `component`: those writing its topics, or reading its command topics.
std::set<std::string> owners_of(const std::vector<TopicInfo>& topics, const std::string& component) {
  std::set<std::string> owners;
  for (const auto& t : topics) {
    if (component_of_topic(t.name) != component) continue;
    for (const auto& e : t.name.rfind("cmd/", 0) == 0 ? t.readers : t.writers) owners.insert(e.participant);
  }
  return owners;
}

bool any_of_in(const std::vector<EndpointInfo>& endpoints, const std::set<std::string>& participants) {
  for (const auto& e : endpoints)
    if (participants.count(e.participant)) return true;
  return false;
}

std::string components_seen(const std::vector<TopicInfo>& topics) {
  std::set<std::string> names;
  for (const auto& t : topics)
    if (auto n = component_of_topic(t.name); !n.empty()) names.insert(n);
  std::string out;
  for (const auto& n : names) {
    if (!out.empty()) out += ", ";
    out += n;
  }
  return out.empty() ? "none" : out;
}

}  // namespace

struct Commander::Impl {
  explicit Impl(const Domain& domain) : p(domain, "gondola cmd") {}

  std::string not_matched(const std::string& what, double timeout_s) const {
    std::ostringstream m;
    m << "no " << what << " within " << timeout_s << " s on domain " << p.participant.domain()
      << " (is the process running? components seen: " << components_seen(p.catalog.topics())
      << (p.participant.secure() ? "" : "; if the deployment runs with DDS Security, add --security DIR") << ")";
    return m.str();
  }

  // Whether `writer` reaches every reader discovered on its topic and `acks` hears every writer
  // discovered on its own (at least one each). Not just the first: another tool's reader (a
  // `gondola topic echo` of the command topic) must not pass for the component's, since a
  // volatile reader matched after the write would never see the command.
  bool writer_matched(fdds::DataWriter* writer, const std::string& topic) const {
    const auto info = p.catalog.topic(topic);
    return info && !info->readers.empty() && matched_readers(writer) >= info->readers.size();
  }
  bool reader_matched(fdds::DataReader* reader, const std::string& topic) const {
    const auto info = p.catalog.topic(topic);
    return info && !info->writers.empty() && matched_writers(reader) >= info->writers.size();
  }

  // One writer per topic for the commander's life (a test sends several commands).
  fdds::DataWriter* writer(const std::string& topic, const std::string& type_name) {
    auto& w = writers[topic];
    if (!w) w = p.participant.writer(topic, glue_of(type_name), true);  // commands: every one delivered
    return w;
  }

  // The acknowledgement reader, made once the answering writers are known and with their
  // durability: TRANSIENT_LOCAL where they keep their history (deploy/qos.xml), so that an answer
  // written before the component's side of the match was complete still arrives; VOLATILE
  // otherwise (a TRANSIENT_LOCAL reader would not match a VOLATILE writer at all). Null if no
  // writer shows up by `deadline_ns`.
  fdds::DataReader* ack_reader(const std::string& topic, const std::string& type_name, int64_t deadline_ns) {
    if (auto it = readers.find(topic); it != readers.end()) return it->second;
    std::optional<TopicInfo> info;
    auto found = [&] {
      info = p.catalog.topic(topic);
      return info && !info->writers.empty();
    };
    if (!poll_until(found, deadline_ns)) return nullptr;
    bool history = true;
    for (const auto& w : info->writers) history = history && w.transient_local;
    return readers[topic] = p.participant.reader(topic, glue_of(type_name), true, history);
  }

  // Writes `command` with the outcome's command_id, numbered as this writer's next sample (the
  // bridge counts gaps per writer), and waits for the acknowledgement carrying that id.
  template <class Ack>
  bool exchange(fdds::DataWriter* writer, const std::string& topic, void* command, Commander::Stamp stamp,
                fdds::DataReader* acks, int64_t deadline_ns, CommandOutcome& out, Ack& ack) {
    stamp(command, out.command_id, ++seqs[topic], monotonic_ns());
    writer->write(command);
    if (!await_ack(acks, out.command_id, deadline_ns, ack)) return false;
    out.status = ack.accepted() ? CommandOutcome::Status::accepted : CommandOutcome::Status::refused;
    out.reason = std::string(text_of(ack.reason()));
    let_readers_catch_up(writer);
    return true;
  }

  // One command to a component's command queue, one CommandAck back.
  CommandOutcome request(const std::string& component, const std::string& port, const std::string& type_name,
                         void* command, Commander::Stamp stamp, double timeout_s) {
    const int64_t deadline = monotonic_ns() + seconds_ns(timeout_s);
    const std::string cmd_topic = command_topic(component, port);
    const std::string ack_topic = port_topic(component, "ack");
    fdds::DataWriter* writer = this->writer(cmd_topic, type_name);
    CommandOutcome out;
    out.command_id = fresh_command_id();
    auto has = [&](const std::string& topic, bool want_writer) {
      const auto info = p.catalog.topic(topic);
      return info && !(want_writer ? info->writers : info->readers).empty();
    };
    if (!poll_until([&] { return has(cmd_topic, false) && has(ack_topic, true); }, deadline)) {
      std::string missing;
      if (!has(cmd_topic, false)) missing = "command reader on " + cmd_topic;
      if (!has(ack_topic, true)) {
        if (!missing.empty()) missing += " and no ";
        missing += "acknowledgement writer on " + ack_topic;
      }
      out.reason = not_matched(missing, timeout_s);
      return out;
    }
    fdds::DataReader* acks = ack_reader(ack_topic, type_name_of<msg::CommandAck>(), deadline);
    if (!acks || !poll_until([&] { return writer_matched(writer, cmd_topic) && reader_matched(acks, ack_topic); },
                             deadline)) {
      out.reason = not_matched("match with the readers of " + cmd_topic + " and the writers of " + ack_topic, timeout_s);
      return out;
    }
    msg::CommandAck ack;
    if (exchange(writer, cmd_topic, command, stamp, acks, deadline, out, ack)) return out;
    std::ostringstream m;
    m << "command " << out.command_id << " written to " << cmd_topic << " but no acknowledgement on " << ack_topic
      << " within " << timeout_s << " s";
    out.reason = m.str();
    return out;
  }

  // Whether the process holding `component` has been discovered with its reader of the
  // parameter topic and its writer of the acknowledgements. Every process reads the parameter
  // topic and only the owner answers; the bridge's readers are VOLATILE, so a set written before
  // the owner's reader matched is lost to it (about half the sets to sim-distributed.xml's acs
  // went unanswered when only the readers discovered so far were waited for).
  bool owner_listening(const std::string& component, const std::string& set_topic,
                       const std::string& ack_topic) const {
    const auto topics = p.catalog.topics();
    const auto owners = owners_of(topics, component);
    if (owners.empty()) return false;
    const auto set_info = p.catalog.topic(set_topic), ack_info = p.catalog.topic(ack_topic);
    return set_info && ack_info && any_of_in(set_info->readers, owners) && any_of_in(ack_info->writers, owners);
  }

  // Every process reads the parameter topic and only the owner of `component` answers: hence
  // the owner is waited for, and every reader discovered there is matched first.
  CommandOutcome set_parameter(const std::string& component, const std::string& name, const std::string& value,
                               double timeout_s) {
    msg::ParameterSet set;
    if (component.size() >= set.component_name().size() || name.size() >= set.name().size())
      throw std::invalid_argument("component and parameter names have at most " +
                                  std::to_string(set.name().size() - 1) + " characters");
    if (value.size() >= set.value().size())
      throw std::invalid_argument("a parameter value has at most " + std::to_string(set.value().size() - 1) +
                                  " characters");
    const int64_t deadline = monotonic_ns() + seconds_ns(timeout_s);
    const std::string &set_topic = kParameterSetTopic, &ack_topic = kParameterAckTopic;
    fdds::DataWriter* writer = this->writer(set_topic, type_name_of<msg::ParameterSet>());
    fdds::DataReader* acks = ack_reader(ack_topic, type_name_of<msg::ParameterAck>(), deadline);
    CommandOutcome out;
    out.command_id = fresh_command_id();
    if (!acks || !poll_until(
                     [&] {
                       return owner_listening(component, set_topic, ack_topic) && writer_matched(writer, set_topic) &&
                              reader_matched(acks, ack_topic);
                     },
                     deadline)) {
      out.reason = not_matched("process holding " + component + " listening on " + set_topic, timeout_s);
      return out;
    }
    copy_text(set.component_name(), component);
    copy_text(set.name(), name);
    copy_text(set.value(), value);
    msg::ParameterAck ack;
    if (exchange(writer, set_topic, &set, Commander::stamp_of<msg::ParameterSet>, acks, deadline, out, ack)) {
      out.value = std::string(text_of(ack.value()));
      return out;
    }
    std::ostringstream m;
    m << "no process acknowledged parameter " << component << "." << name << " within " << timeout_s
      << " s (is " << component << " a component of the running deployment? components seen: "
      << components_seen(p.catalog.topics()) << ")";
    out.reason = m.str();
    return out;
  }

  ListeningParticipant p;
  std::map<std::string, fdds::DataWriter*> writers;
  std::map<std::string, fdds::DataReader*> readers;
  std::map<std::string, uint64_t> seqs;
};

Commander::Commander(const Domain& domain) : impl_(std::make_unique<Impl>(domain)) {}
Commander::~Commander() = default;

CommandOutcome Commander::send_command(const std::string& component, const std::string& port,
                                       const std::string& type_name, void* command, Stamp stamp, double timeout_s) {
  return impl_->request(component, port, type_name, command, stamp, timeout_s);
}

CommandOutcome Commander::set_parameter(const std::string& component, const std::string& name, const std::string& value,
                                        double timeout_s) {
  return impl_->set_parameter(component, name, value, timeout_s);
}

}  // namespace gondola::dds

#pragma once
// The ground tools' view of a running deployment, as `gondola topic` and `gondola cmd|param` use
// it: discovery, reading any topic with its own type, and commands that wait for their
// acknowledgement. No Fast DDS type appears here, so app/ never talks to DDS itself.
#include <array>
#include <cstdint>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

#include "runtime/type_name.hpp"

#include "runtime/dds/domain.hpp"
#include "runtime/dds/topic_info.hpp"

namespace gondola::dds {

// Listens on `domain` for up to `max_seconds` and returns every topic seen (sorted by name),
// earlier once discovery has been quiet for `quiet_seconds` after something was found and every
// participant seen has announced writers and readers.
std::vector<TopicInfo> discover_topics(const Domain& domain, double max_seconds, double quiet_seconds = 1.0);

// The topic did not appear within the discovery time; `seen` lists the others, nearest name first.
class TopicNotFound : public std::runtime_error {
 public:
  TopicNotFound(const std::string& topic, int domain, double seconds, std::vector<std::string> seen);
  std::vector<std::string> seen;
};

struct TopicSample {
  std::string json;                      // the sample with its field names (dynamic_json.hpp)
  bool has_seq = false;                  // header.seq, which every gondola message has
  uint64_t seq = 0;
  std::array<unsigned char, 16> writer{};  // which writer sent it
  int64_t arrival_ns = 0;                // CLOCK_MONOTONIC when taken
};

// Reads one topic with its own type: discovers the type name, builds the DynamicType from the
// registered TypeObject and subscribes (reliably if every writer seen is reliable, or with no
// writer yet every reader, so a reliable topic is not read lossily; best effort otherwise, which
// matches either kind of writer).
class TopicSubscription {
 public:
  // Throws TopicNotFound if no writer or reader of `topic` shows up within `discovery_seconds`.
  TopicSubscription(const Domain& domain, const std::string& topic, double discovery_seconds);
  ~TopicSubscription();
  TopicSubscription(const TopicSubscription&) = delete;
  TopicSubscription& operator=(const TopicSubscription&) = delete;

  const std::string& type_name() const;
  bool reliable() const;
  // The next sample, waiting up to `timeout_s`; false if none came. `with_json` false skips the
  // JSON text (hz needs only the header).
  bool next(TopicSample& out, double timeout_s, bool with_json = true);

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

struct CommandOutcome {
  enum class Status { accepted, refused, timeout };
  Status status = Status::timeout;
  uint32_t command_id = 0;
  std::string reason;  // why it was refused, or what did not answer in time
  std::string value;   // parameter commands: the value now in force, as text (also after a refusal)
};

// Sends ground commands on one domain and waits for their acknowledgement. Each command gets a
// fresh command_id; nothing is written before the command topic has a reader and the
// acknowledgement topic a writer (matched status, not a guess).
class Commander {
 public:
  explicit Commander(const Domain& domain);
  ~Commander();
  Commander(const Commander&) = delete;
  Commander& operator=(const Commander&) = delete;

  // Any command a component takes on a command queue (a QueuedInput whose type has a header and a
  // command_id): to "cmd/<component>/<port>", acknowledged on "<component>/ack" with a CommandAck.
  template <class Cmd>
  CommandOutcome send(const std::string& component, const std::string& port, Cmd command, double timeout_s) {
    return send_command(component, port, type_name_of<Cmd>(), &command, stamp_of<Cmd>, timeout_s);
  }
  // To "gondola/parameter_set", acknowledged on "gondola/parameter_ack" by the owning process.
  // `value` is text, parsed and checked by the parameter's own type ("true", "alpha_req", "0.9").
  CommandOutcome set_parameter(const std::string& component, const std::string& name, const std::string& value,
                               double timeout_s);

  // Numbers a command just before it is written (type-erased, so the DDS side needs no command type).
  using Stamp = void (*)(void* command, uint32_t command_id, uint64_t seq, int64_t stamp_ns);
  template <class Cmd>
  static void stamp_of(void* command, uint32_t command_id, uint64_t seq, int64_t stamp_ns) {
    auto& c = *static_cast<Cmd*>(command);
    c.command_id(command_id);
    c.header().seq(seq);
    c.header().stamp_ns(stamp_ns);
  }

 private:
  CommandOutcome send_command(const std::string& component, const std::string& port, const std::string& type_name,
                              void* command, Stamp stamp, double timeout_s);
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace gondola::dds

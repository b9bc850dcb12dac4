#pragma once
// The typed glue between ports and DDS, one instance per message type (built by the message
// library, idl/type_support.cpp). The bridge's threads pump it; periodic tasks never see DDS.
//  - Outbound: drains an Output's tap queue (decimated at the port for telemetry, ringing the
//    bridge's doorbell) and writes each sample with the wall-clock time the port wrote it as its
//    DDS source timestamp, so the reader can tell how old it is on arrival.
//  - Inbound: takes every sample from a reader, counts sequence gaps (loss is a number, not a
//    guess), records the sample's age (arrival minus source timestamp), stamps the arrival on the
//    executor's time base and hands it to the Input's lock-free channel (latest value) or the
//    QueuedInput's queue (commands).
#include <algorithm>
#include <atomic>
#include <cstdint>
#include <functional>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include <fastdds/dds/topic/TypeSupport.hpp>

#include "runtime/dds/sequence_tracker.hpp"
#include "runtime/histogram.hpp"
#include "runtime/port.hpp"

namespace eprosima::fastdds::dds {
class DataWriter;
class DataReader;
}  // namespace eprosima::fastdds::dds

namespace gondola::dds {

namespace fdds = eprosima::fastdds::dds;

class Outbound {
 public:
  explicit Outbound(std::string topic) : topic_(std::move(topic)) {}
  virtual ~Outbound() = default;
  // Writes what the port produced since the last pump; a sample stamped s (executor time) went
  // out of the port at wall-clock time s + stamp_to_wall_ns.
  virtual std::size_t pump(int64_t stamp_to_wall_ns) = 0;
  virtual uint64_t dropped() const = 0;     // samples the tap refused (the bridge fell behind)
  const std::string& topic() const { return topic_; }
  uint64_t sent() const { return sent_.load(std::memory_order_relaxed); }

 protected:
  std::string topic_;
  std::atomic<uint64_t> sent_{0};
};

class Inbound {
 public:
  Inbound(std::string topic, fdds::DataReader* reader) : topic_(std::move(topic)), reader_(reader) {}
  virtual ~Inbound() = default;
  // Takes what arrived: `now_ns` on the executor's time base (the arrival stamp), `wall_ns` the
  // wall clock (for the age against the writer's source timestamp).
  virtual std::size_t pump(int64_t now_ns, int64_t wall_ns) = 0;
  // Adds a port this topic feeds (several inputs of this process may read one topic); `external`:
  // a QueuedInput's ground-command queue instead of its connected-writer queue. Before start.
  virtual void feed(InputBase& port, bool external) = 0;
  const std::string& topic() const { return topic_; }
  // Wall-clock time from the writer's port to this side's port (same-host clocks are one; across
  // hosts it needs their clocks synchronised). Written by the pumping thread only.
  const Histogram& age_ns() const { return age_ns_; }
  // When the oldest sample arrived (executor time base): a start-up transient, or a stall mid-run.
  int64_t oldest_arrival_ns() const { return oldest_arrival_ns_.load(std::memory_order_relaxed); }
  // Ages count samples written from then on (wall clock), not the backlog found at start. Before start.
  void count_ages_from(int64_t wall_ns) { ages_from_wall_ns_ = wall_ns; }
  fdds::DataReader* reader() const { return reader_; }
  uint64_t received() const { return received_.load(std::memory_order_relaxed); }
  uint64_t lost() const { return lost_.load(std::memory_order_relaxed); }        // gaps in the writers' seq
  uint64_t duplicates() const { return duplicates_.load(std::memory_order_relaxed); }  // seq not increasing
  uint64_t writer_restarts() const { return restarts_.load(std::memory_order_relaxed); }
  // A bench's view of each sample (the message, of this topic's type), called by the pumping
  // thread right after the sample was handed to every port it feeds: the moment it is readable
  // there. Before start; one observer at most.
  void observe(std::function<void(const void* msg)> observer) { observer_ = std::move(observer); }

 protected:
  void count_sequence(const void* writer_handle, std::size_t handle_size, uint64_t seq);

  std::string topic_;
  fdds::DataReader* reader_ = nullptr;
  std::function<void(const void*)> observer_;
  std::atomic<uint64_t> received_{0}, lost_{0}, duplicates_{0}, restarts_{0};
  Histogram age_ns_;
  std::atomic<int64_t> oldest_arrival_ns_{0};
  int64_t ages_from_wall_ns_ = 0;
  void record_age(int64_t source_wall_ns, int64_t wall_ns, int64_t arrival_ns) {
    if (source_wall_ns < ages_from_wall_ns_) return;  // waited in the reader before this process ran
    const int64_t age_ns = std::max<int64_t>(0, wall_ns - source_wall_ns);
    if (age_ns > age_ns_.max()) oldest_arrival_ns_.store(arrival_ns, std::memory_order_relaxed);
    age_ns_.record(age_ns);
  }

 private:
  SequenceTracker sequence_;
};

// Simulated time across processes (runtime/dds/lockstep.hpp). A source takes every sample an
// output writes (through a tap) and holds the latest one, so the link can send it only if a reader
// in another process will still read it; samples travel as CDR bytes.
class LockstepSource {
 public:
  virtual ~LockstepSource() = default;
  // The next sample the output wrote since the last call, and its stamp; false when none is left.
  virtual bool next(int64_t& stamp_ns) = 0;
  // Keeps the sample `next` took as the held one (replacing the previous).
  virtual void hold() = 0;
  // Appends the held sample's CDR bytes to `out`; returns how many.
  virtual std::size_t serialize_held(std::vector<uint8_t>& out) = 0;
  virtual uint64_t dropped() const = 0;  // samples the tap refused: a window longer than it holds
};

// The other end: a remote writer's samples, decoded and handed, in order, to the delay line of
// each input of this process that the writer feeds.
class LockstepSink {
 public:
  virtual ~LockstepSink() = default;
  virtual void feed(InputBase& port) = 0;  // a sampled input, delayed (Input::delay) before this
  virtual bool deliver(const uint8_t* bytes, std::size_t size) = 0;  // false: not a sample of this type
};

struct TypeGlue {
  std::string type_name;   // "gondola::msg::GyroSample", as on the wire
  std::function<fdds::TypeSupport()> type_support;
  // `min_interval_ns` > 0 decimates (telemetry taps): at most one sample per interval of stamp time,
  // renumbered 1, 2, 3... in header.seq so that gaps on the tap mean loss. `bell` is rung by the
  // port (in its task's thread) when it hands a sample over.
  std::function<std::unique_ptr<Outbound>(OutputBase&, fdds::DataWriter*, const std::string& topic,
                                          int64_t min_interval_ns, Doorbell* bell)>
      outbound;
  // A reader's glue, feeding no port yet (Inbound::feed adds them).
  std::function<std::unique_ptr<Inbound>(fdds::DataReader*, const std::string& topic)> inbound;
  std::function<std::unique_ptr<LockstepSource>(OutputBase&)> lockstep_source;
  std::function<std::unique_ptr<LockstepSink>()> lockstep_sink;
};

// Every message type's glue and TypeObject registration: defined by the message library
// (idl/type_support.cpp, library gondola_dds_types), which knows the types; the runtime does not.
const std::map<std::string, TypeGlue>& message_glue();
void register_message_type_objects();

const TypeGlue* find_glue(const std::string& type_name);
std::vector<std::string> glue_type_names();
// Registers every generated TypeObject once, so dynamic DDS tools can discover the types.
void register_type_objects();

}  // namespace gondola::dds

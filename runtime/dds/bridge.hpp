#pragma once
// The DDS bridge of one process: two non-real-time threads that move samples between DDS topics
// and the lock-free port buffers, so no periodic task ever calls into DDS. Neither polls:
//  - "dds-in" sleeps in a DDS WaitSet on every reader and hands each sample to its port the
//    moment it arrives;
//  - "dds-out" sleeps on a doorbell that a port rings when it hands a sample over (at most once
//    per wake-up: runtime/doorbell.hpp) and writes it at once; every 10 ms it also sends events
//    and parameter acknowledgements, and once a second the health topics.
//    A task pinned to a CPU of its own never rings: waking a thread on another CPU sends an
//    interrupt, which on a VM is an exit to the host, and measured here it cost the 13 kHz task
//    its CPU (steal) and 3-5x the slips. What such a task hands over is polled every millisecond.
//  - each connection to another process: a topic named after its output port ("plant.gyro");
//  - each <telemetry> tap: "tlm/<component>/<port>", decimated to its rate;
//  - each command queue (QueuedInput): "cmd/<component>/<port>", for the ground;
//  - each output that delivers every sample (Delivery::every: acknowledgements, commands):
//    "<component>.<port>" (reliable), so a commander sees the answer;
//  - health: "gondola/heartbeat" at 4 Hz and "gondola/timing" at 1 Hz, "gondola/events";
//  - parameters: "gondola/parameter_set" in, routed to the owning task between its steps,
//    and "gondola/parameter_ack" out.
#include <atomic>
#include <cstdint>
#include <functional>
#include <map>
#include <memory>
#include <mutex>
#include <string>
#include <thread>
#include <vector>

#include "runtime/assembly.hpp"
#include "runtime/doorbell.hpp"
#include "runtime/dds/glue.hpp"
#include "runtime/dds/participant.hpp"
#include "runtime/dds/security.hpp"
#include "runtime/events.hpp"
#include "runtime/type_name.hpp"

namespace eprosima::fastdds::dds {
class Condition;
class GuardCondition;
class WaitSet;
}  // namespace eprosima::fastdds::dds

namespace gondola::dds {

struct BridgeOptions {
  int domain = 0;
  std::string process;                  // this process's name (heartbeats, timing)
  int64_t service_ns = 10'000'000;      // how often events and parameter acks are looked for
  int64_t pinned_poll_ns = 1'000'000;   // how often the outputs of tasks pinned to a CPU are looked at
  std::function<int64_t()> now_ns;      // the executor's time base, for arrival stamps
  std::function<bool()> realtime;       // whether the executor got real-time scheduling
  // Every event record of every component goes here (after being published).
  std::function<void(const EventRecord&)> on_event;
  // DDS Security: the directory of `gondola security init`; the identity is the process's name.
  std::string security_dir;
  // Also listen to every process's heartbeats, task timing and link counts (a monitor's view).
  bool watch_health = false;
};

// What a monitor knows of the whole deployment from the health topics.
struct HealthView {
  struct Process {
    double last_heartbeat_s = 0;  // on this process's monotonic clock
    bool realtime = false;
    double uptime_s = 0;
  };
  std::map<std::string, Process> processes;
  uint64_t slips = 0;            // latest total over every task of every process
  uint64_t lost = 0;             // latest total over every inbound endpoint of every process
  uint64_t lost_reliable = 0;    // of which on reliable topics
  uint64_t dropped = 0;          // samples the bridges' taps refused
  // Processes heard from within within_s: heartbeats come 4 times a second, so a second without
  // one means lost.
  int alive(double now_s, double within_s = 1.0) const;
};

struct TopicStats {
  std::string topic, type, direction;  // direction: "out" or "in"
  bool reliable = false;
  // in: wall-clock time from the writer's port to this process's port, since the start (ns)
  int64_t age_p50_ns = 0, age_p99_ns = 0, age_max_ns = 0;
  int64_t age_max_at_ns = 0;  // when the oldest arrived, on the executor's time base
  uint64_t samples = 0;     // written (out) or received (in)
  uint64_t lost = 0;        // in: gaps in the writer's sequence numbers
  uint64_t dropped = 0;     // out: refused by a full tap queue (the bridge fell behind)
  uint64_t duplicates = 0;  // in: sequence went backwards (not a restart)
  uint64_t restarts = 0;    // in: the writer started again from seq 1
};

class Bridge {
 public:
  Bridge(Assembly& assembly, BridgeOptions options);
  ~Bridge();
  Bridge(const Bridge&) = delete;
  Bridge& operator=(const Bridge&) = delete;

  void start();
  void stop();  // idempotent; a last pump first, so nothing written before stop is left behind
  std::vector<TopicStats> stats() const;
  uint64_t parameter_commands() const { return parameter_commands_.load(); }
  // With watch_health: the latest view of every process (thread-safe copy).
  HealthView health() const;
  // How many remote endpoints match this bridge's endpoint of `topic` (the readers of a topic it
  // writes, the writers of one it reads); 0 for a topic it does not carry. Any thread.
  int matched(const std::string& topic) const;
  // A bench timing ports across processes (`gondola bench latency`): `observer` gets each sample of
  // `topic` on the dds-in thread right after the bridge handed it to its ports. Before start();
  // throws std::invalid_argument unless this bridge reads `topic` as type T.
  template <class T>
  void observe_inbound(const std::string& topic, std::function<void(const T&)> observer) {
    observe_inbound(topic, type_name_of<T>(),
                    [o = std::move(observer)](const void* msg) { o(*static_cast<const T*>(msg)); });
  }

 private:
  struct OutEndpoint {
    std::unique_ptr<Outbound> glue;
    const TypeGlue* type;
    bool reliable;
    fdds::DataWriter* writer;
  };
  struct InEndpoint {
    std::unique_ptr<Inbound> glue;
    const TypeGlue* type;
    bool reliable;
  };
  void add_outbound(OutputBase& port, const std::string& topic, int64_t min_interval_ns);
  Doorbell* bell_for(const OutputBase& port);
  void add_inbound(InputBase& port, const std::string& topic, bool external);
  void observe_inbound(const std::string& topic, const std::string& type_name,
                       std::function<void(const void*)> observer);
  void run_inbound();
  void run_outbound();
  void take_inbound(fdds::Condition* which);
  void pump_outbound();
  void service(int64_t mono_ns);
  void publish_heartbeat(int64_t now_ns);  // 4 Hz: a lost process shows within a second
  void publish_timing();                   // task timing, 1 Hz
  void route_parameter_sets();
  void send_parameter_acks();
  void publish_events();
  void publish_security_denials();
  void write_event(const EventRecord& record);
  void publish_links();
  void watch_health();

  Assembly& assembly_;
  BridgeOptions options_;
  std::unique_ptr<SecurityWatch> security_watch_;  // with security on; declared first: outlives the participant
  Participant participant_;
  std::vector<OutEndpoint> out_;
  std::vector<InEndpoint> in_;
  fdds::DataWriter* heartbeat_ = nullptr;
  fdds::DataWriter* timing_ = nullptr;
  fdds::DataWriter* events_ = nullptr;
  fdds::DataWriter* parameter_ack_ = nullptr;
  fdds::DataReader* parameter_set_ = nullptr;
  fdds::DataWriter* links_ = nullptr;
  fdds::DataReader* heartbeat_in_ = nullptr;
  fdds::DataReader* timing_in_ = nullptr;
  fdds::DataReader* links_in_ = nullptr;
  // Latest per (process, task) and (process, topic, direction), for health().
  std::map<std::string, uint64_t> slips_by_task_;
  struct LinkLatest {
    bool reliable = false;
    uint64_t lost = 0, dropped = 0;
  };
  std::map<std::string, LinkLatest> links_by_endpoint_;
  mutable std::mutex health_mutex_;
  HealthView health_;
  uint64_t links_seq_ = 0;
  std::atomic<uint64_t> parameter_commands_{0};
  uint64_t heartbeat_seq_ = 0, timing_seq_ = 0, event_seq_ = 0;
  std::atomic<uint64_t> ack_seq_{0};  // both threads acknowledge
  int64_t stamp_to_wall_ns_ = 0;      // executor time base -> wall clock, fixed at start
  int64_t next_health_ns_ = 0, next_heartbeat_ns_ = 0;
  static constexpr int64_t kHeartbeatPeriodNs = 250'000'000;
  int64_t started_ns_ = 0;
  std::atomic<bool> stop_{false};
  Doorbell doorbell_;
  bool polled_taps_ = false;  // some tap does not ring (its task is pinned): poll every pinned_poll_ns
  std::unique_ptr<fdds::GuardCondition> stop_condition_;  // declared first: outlives the WaitSet it is in
  std::unique_ptr<fdds::WaitSet> waitset_;
  std::thread in_thread_, out_thread_;
};

}  // namespace gondola::dds

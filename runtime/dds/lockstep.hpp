#pragma once
// Simulated time across processes (gondola launch --sim-time): each process steps its own tasks
// on simulated time, and the processes advance together over DDS, as a conservative parallel
// discrete-event simulation does. A connection between processes delivers each sample its
// latency after it was written (latency_ticks of the connection), so a process may run every
// release before
//     min over the processes writing to it of (how far that process has run + the link's latency)
// without waiting for anything it could still receive. After each stretch a process sends one
// frame on gondola/lockstep: how far it ran, with the samples it wrote for the others. Frames of
// one process arrive in order (reliable, KEEP_ALL), and the samples go into the receiving inputs'
// delay lines in that order: the run is the single-process run of the same graph, bit for bit
// (runtime/port.hpp, Input::delay). A process that dies or stops (its participant's DDS lease
// lapses, `lease_s`), or stops short of the end with a farewell frame, stops every other with an
// error naming it.
// Non-real-time code: called by the runner between stretches of steps, never inside one.
#include <atomic>
#include <cstdint>
#include <map>
#include <memory>
#include <mutex>
#include <stdexcept>
#include <string>
#include <vector>

#include "runtime/assembly.hpp"
#include "runtime/dds/domain.hpp"
#include "runtime/dds/glue.hpp"
#include "runtime/dds/participant.hpp"
#include "runtime/lockstep_plan.hpp"

namespace gondola::msg {
class LockstepFrame;
}

namespace gondola::dds {

inline const std::string kLockstepTopic = "gondola/lockstep";

struct LockstepOptions {
  Domain domain;
  std::string process;
  std::string qos_file;
  double join_timeout_s = 60;  // every process of the deployment joins within this
  double lease_s = 1.0;        // a process whose participant DDS has not heard of for this long is lost
  bool quiet = false;
};

// A process lost, missing at the start, or a frame that cannot be read: the run has no result.
struct LockstepError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

struct LockstepStats {
  uint64_t frames_sent = 0, frames_received = 0;
  uint64_t samples_sent = 0, samples_received = 0;
  uint64_t bytes_sent = 0;
  double waited_s = 0;  // wall time spent waiting for the other processes
};

class LockstepLink {
 public:
  // Before the assembly starts (it taps the outputs read elsewhere and delays the inputs fed from
  // elsewhere). Throws LockstepError for an input a scenario already delays, or a command queue
  // fed from another process.
  LockstepLink(Assembly& assembly, LockstepOptions options);
  ~LockstepLink();
  LockstepLink(const LockstepLink&) = delete;
  LockstepLink& operator=(const LockstepLink&) = delete;

  // Waits until every other process of the deployment has joined; throws LockstepError naming those
  // still missing after join_timeout_s. Returns early (false) if `stop` is set.
  bool join(const std::atomic<bool>& stop);
  // Waits until the others let this process run its release at next_release_ns, and returns the
  // time before which it may run everything. Throws LockstepError when a process is lost; returns
  // next_release_ns (no progress) if `stop` is set.
  int64_t wait_for_grant(int64_t next_release_ns, const std::atomic<bool>& stop);
  // Sends what the outputs wrote since the previous call and that every release before
  // done_until_ns has run; `finished`: this process ran to the end.
  void publish(int64_t done_until_ns, bool finished = false);
  // This process stops short of the end for `reason`: the others stop with it, naming it (best
  // effort: if the frame cannot go, they notice the process gone within the lease).
  void farewell(const std::string& reason) noexcept;
  LockstepStats stats() const { return stats_; }

 private:
  struct Source {
    const LockstepLinkPlan* plan;
    std::unique_ptr<LockstepSource> glue;
    bool holding = false, held_sent = false;
    int64_t held_stamp_ns = 0;
  };
  struct Peer {
    int64_t done_until_ns = 0;
    bool joined = false, finished = false;
  };
  class Listener;
  class WriterListener;

  std::size_t remote_readers() const;
  void take_frames();
  void check_lost();
  void append_held(Source& s);
  void send_frame(int64_t done_until_ns, bool finished);
  int64_t grant() const;

  LockstepOptions options_;
  LockstepPlan plan_;
  Participant participant_;
  std::unique_ptr<Listener> listener_;
  std::unique_ptr<WriterListener> writer_listener_;
  fdds::DataWriter* writer_ = nullptr;
  fdds::DataReader* reader_ = nullptr;
  std::vector<Source> sources_;
  std::vector<std::unique_ptr<LockstepSink>> sinks_;  // by link index (null: not read here)
  std::map<std::string, Peer> peers_;
  std::map<std::string, std::string> writer_of_;      // DDS writer handle (bytes) -> process
  std::map<std::string, std::string> process_writer_;  // and back: one writer per process name
  std::string own_writer_;
  std::unique_ptr<msg::LockstepFrame> out_, in_;
  std::vector<uint8_t> scratch_;
  uint64_t frame_seq_ = 0;
  int64_t last_done_until_ns_ = -1;
  LockstepStats stats_;
};

}  // namespace gondola::dds

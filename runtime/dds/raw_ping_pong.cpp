#include "runtime/dds/raw_ping_pong.hpp"

#include <sys/prctl.h>
#include <time.h>

#include <algorithm>
#include <cerrno>
#include <stdexcept>
#include <string>

#include <fastdds/dds/core/condition/StatusCondition.hpp>
#include <fastdds/dds/core/condition/WaitSet.hpp>
#include <fastdds/dds/subscriber/SampleInfo.hpp>

#include <gondola/msg/bench.h>

#include "runtime/clock.hpp"
#include "runtime/dds/matched.hpp"
#include "runtime/dds/participant.hpp"
#include "runtime/dds/sequence_tracker.hpp"

namespace gondola::dds {

namespace {

const char* const kPingTopic = "bench/ping";
const char* const kPongTopic = "bench/pong";

const TypeGlue& probe_glue() {
  const TypeGlue* g = find_glue(type_name_of<msg::LatencyProbe>());
  if (!g) throw std::runtime_error("no DDS type support for gondola::msg::LatencyProbe (idl/bench.idl)");
  return *g;
}

eprosima::fastrtps::Duration_t duration_of(int64_t ns) {
  return eprosima::fastrtps::Duration_t(static_cast<int32_t>(ns / 1'000'000'000), static_cast<uint32_t>(ns % 1'000'000'000));
}

void sleep_until(int64_t mono_ns) {
  const timespec ts{static_cast<time_t>(mono_ns / 1'000'000'000), static_cast<long>(mono_ns % 1'000'000'000)};
  while (clock_nanosleep(CLOCK_MONOTONIC, TIMER_ABSTIME, &ts, nullptr) == EINTR) {
  }
}

// One side's endpoints, its reader waking a WaitSet as the bridge's dds-in thread does.
struct Side {
  Participant participant;
  fdds::DataWriter* writer;
  fdds::DataReader* reader;
  fdds::WaitSet waitset;  // declared after the participant: detached and gone before its reader
  fdds::ConditionSeq triggered;

  Side(const PingPongOptions& o, const char* name, const char* out_topic, const char* in_topic)
      : participant(o.domain, name, o.qos_file),
        writer(participant.writer(out_topic, probe_glue(), false)),
        reader(participant.reader(in_topic, probe_glue(), false)) {
    reader->get_statuscondition().set_enabled_statuses(fdds::StatusMask::data_available());
    waitset.attach_condition(reader->get_statuscondition());
  }
  ~Side() { waitset.detach_condition(reader->get_statuscondition()); }

  void wait(int64_t timeout_ns) { waitset.wait(triggered, duration_of(std::max<int64_t>(timeout_ns, 0))); }
};

// Takes answers until the one to ping `seq` (its take time on CLOCK_MONOTONIC) or the deadline (-1).
int64_t await_answer(Side& side, uint64_t seq, int64_t deadline_ns, PingResult* result) {
  msg::LatencyProbe answer;
  fdds::SampleInfo info;
  for (;;) {
    while (side.reader->take_next_sample(&answer, &info) == ReturnCode_t::RETCODE_OK) {
      if (!info.valid_data) continue;
      if (answer.header().seq() == seq) return monotonic_ns();
      if (result) ++result->late_replies;  // the answer to a ping already counted lost
    }
    const int64_t left = deadline_ns - monotonic_ns();
    if (left <= 0) return -1;
    side.wait(left);
  }
}

}  // namespace

void run_ping(const PingPongOptions& o, PingResult& result) {
  prctl(PR_SET_TIMERSLACK, 1);  // the default 50 µs slack would shift every release
  Side side(o, "gondola bench ping", kPingTopic, kPongTopic);
  const int64_t give_up = monotonic_ns() + static_cast<int64_t>(o.match_timeout_s * 1e9);
  msg::LatencyProbe ping;
  uint64_t seq = 0;
  // Both directions work once a ping is answered: matching is seen at different moments on the
  // two sides, and best effort drops what a side sends before it matched.
  for (;;) {
    if (monotonic_ns() > give_up)
      throw std::runtime_error("no answer on " + std::string(kPongTopic) + " within " + std::to_string(o.match_timeout_s) +
                               " s on DDS domain " + std::to_string(o.domain) + " (is the pong running?)");
    if (matched_readers(side.writer) == 0 || matched_writers(side.reader) == 0) {
      sleep_until(monotonic_ns() + 10'000'000);
      continue;
    }
    ping.header().seq(++seq);
    ping.written_ns(monotonic_ns());
    side.writer->write(&ping);
    if (await_answer(side, seq, monotonic_ns() + 100'000'000, nullptr) >= 0) break;
  }
  const int64_t period_ns = static_cast<int64_t>(1e9 / o.rate_hz);
  const int64_t end = monotonic_ns() + static_cast<int64_t>(o.seconds * 1e9);
  for (int64_t release = monotonic_ns(); release < end; release += period_ns) {
    // A late answer delays the next ping; the ones after it are not sent in a burst to catch up.
    const int64_t now = monotonic_ns();
    if (release < now) release = now;
    sleep_until(release);
    ping.header().seq(++seq);
    const int64_t sent = monotonic_ns();
    ping.written_ns(sent);
    side.writer->write(&ping);
    ++result.pings;
    const int64_t answered = await_answer(side, seq, sent + o.reply_timeout_ns, &result);
    if (answered < 0) {
      ++result.lost;
      continue;
    }
    ++result.replies;
    result.round_trip_ns.record(answered - sent);
    result.half_round_trip_ns.record((answered - sent) / 2);
  }
}

void run_pong(const PingPongOptions& o, const std::atomic<bool>& stop, PongResult& result) {
  Side side(o, "gondola bench pong", kPongTopic, kPingTopic);
  SequenceTracker sequence;
  msg::LatencyProbe ping;
  fdds::SampleInfo info;
  while (!stop.load(std::memory_order_relaxed)) {
    side.wait(50'000'000);
    while (side.reader->take_next_sample(&ping, &info) == ReturnCode_t::RETCODE_OK) {
      if (!info.valid_data) continue;
      result.one_way_ns.record(monotonic_ns() - ping.written_ns());
      result.lost +=
          sequence.observe(info.publication_handle.value, sizeof(info.publication_handle.value), ping.header().seq()).lost;
      side.writer->write(&ping);
      ++result.echoed;
    }
  }
}

}  // namespace gondola::dds

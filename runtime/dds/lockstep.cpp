#include "runtime/dds/lockstep.hpp"

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <set>
#include <thread>

#include <fastdds/dds/domain/DomainParticipant.hpp>
#include <fastdds/dds/publisher/DataWriter.hpp>
#include <fastdds/dds/publisher/DataWriterListener.hpp>
#include <fastdds/dds/subscriber/DataReader.hpp>
#include <fastdds/dds/subscriber/DataReaderListener.hpp>
#include <fastdds/dds/subscriber/SampleInfo.hpp>
#include <gondola/msg/system.h>

#include "runtime/fixed_text.hpp"

namespace gondola::dds {

namespace {

using Clock = std::chrono::steady_clock;
constexpr std::size_t kMaxSamplesPerFrame = 256;    // the bounds of LockstepFrame (idl/system.idl)
constexpr std::size_t kMaxPayloadBytes = 32000;
// A process whose outputs are read elsewhere runs at most this far in one stretch, so that its
// taps (runtime/dds/port_glue.hpp: 4096 samples, 315 ms of a 13 kHz output) never overflow.
constexpr int64_t kMaxStretchNs = 50'000'000;

std::string handle_key(const fdds::InstanceHandle_t& h) {
  const eprosima::fastrtps::rtps::octet* bytes = h.value;
  return std::string(reinterpret_cast<const char*>(bytes), 16);
}

// The first release of `rate` at or after t_ns.
int64_t first_release_at_or_after(const Rate& rate, int64_t t_ns) {
  if (t_ns <= 0) return 0;
  const uint64_t k = rate.last_release_at_or_before(t_ns);
  return rate.release_ns(k) == t_ns ? t_ns : rate.release_ns(k + 1);
}

// The held sample (stamped held_ns) is read by some reader, now that the next one is stamped
// next_ns: a release of the reader falls where the held sample is the newest one due.
bool read_before_next(const LockstepLinkPlan& link, int64_t held_ns, int64_t next_ns) {
  for (const auto& r : link.readers)
    if (first_release_at_or_after(r.rate, held_ns + r.latency_ns) < next_ns + r.latency_ns) return true;
  return false;
}

int64_t saturating_add(int64_t a, int64_t b) { return a > INT64_MAX - b ? INT64_MAX : a + b; }

double seconds(int64_t ns) { return static_cast<double>(ns) * 1e-9; }

}  // namespace

// Hears, on DDS's own threads, a writer of the lockstep topic going away: its process ended, or
// the others stopped hearing its participant for the lease (killed, stopped, cut off).
class LockstepLink::Listener : public fdds::DataReaderListener {
 public:
  void on_subscription_matched(fdds::DataReader*, const fdds::SubscriptionMatchedStatus& s) override {
    if (s.current_count_change >= 0) return;
    std::lock_guard<std::mutex> lock(mutex_);
    lost_.push_back(handle_key(s.last_publication_handle));
  }
  std::vector<std::string> lost() {
    std::lock_guard<std::mutex> lock(mutex_);
    return lost_;
  }

 private:
  std::mutex mutex_;
  std::vector<std::string> lost_;
};

// The readers a writer is matched with, by handle (Fast DDS 2.9 cannot list them: get_matched_subscriptions
// answers "unsupported").
class LockstepLink::WriterListener : public fdds::DataWriterListener {
 public:
  void on_publication_matched(fdds::DataWriter*, const fdds::PublicationMatchedStatus& s) override {
    std::lock_guard<std::mutex> lock(mutex_);
    if (s.current_count_change > 0) matched_.insert(handle_key(s.last_subscription_handle));
    if (s.current_count_change < 0) matched_.erase(handle_key(s.last_subscription_handle));
  }
  std::set<std::string> matched() {
    std::lock_guard<std::mutex> lock(mutex_);
    return matched_;
  }

 private:
  std::mutex mutex_;
  std::set<std::string> matched_;
};

LockstepLink::LockstepLink(Assembly& assembly, LockstepOptions options)
    : options_(std::move(options)),
      plan_(lockstep_plan(assembly.spec(), options_.process)),
      participant_(options_.domain, options_.process, assembly.spec().qos_file, nullptr, false, options_.lease_s),
      listener_(std::make_unique<Listener>()),
      writer_listener_(std::make_unique<WriterListener>()),
      out_(std::make_unique<msg::LockstepFrame>()),
      in_(std::make_unique<msg::LockstepFrame>()) {
  check_lockstep(assembly.spec());
  const TypeGlue* frame_glue = find_glue(type_name_of<msg::LockstepFrame>());
  if (!frame_glue) throw std::logic_error("no DDS type support for LockstepFrame");
  for (const auto& link : plan_.out) {
    Component* c = assembly.component(link.output.component);
    auto* port = static_cast<OutputBase*>(c->find_port(link.output.port));
    sources_.push_back({&link, find_glue(port->type_name())->lockstep_source(*port)});
  }
  sinks_.resize(plan_.link_count);
  for (const auto& link : plan_.in) {
    for (const auto& [to, latency_ns] : link.local_inputs) {
      auto* in = static_cast<InputBase*>(assembly.component(to.component)->find_port(to.port));
      if (in->kind() != InputKind::Sampled)
        throw LockstepError(to.str() + " is a command queue fed from process " + link.from_process +
                            "; on simulated time across processes only sampled links are carried (run the "
                            "deployment in one process: gondola run, without --process)");
      if (in->delayed())
        throw LockstepError(to.str() + " is fed from process " + link.from_process +
                            " and a scenario delays it (<delay>); across processes on simulated time a link's "
                            "latency is its connection's latency_ticks: leave the <delay> out, or run the "
                            "deployment in one process");
      if (!sinks_[link.index]) sinks_[link.index] = find_glue(in->type_name())->lockstep_sink();
      in->delay(latency_ns, 0, 0);
      sinks_[link.index]->feed(*in);
    }
  }
  for (const auto& p : plan_.peers) peers_[p];
  writer_ = participant_.ordered_writer(kLockstepTopic, *frame_glue, writer_listener_.get());
  own_writer_ = handle_key(writer_->get_instance_handle());
  reader_ = participant_.ordered_reader(kLockstepTopic, *frame_glue, listener_.get());
}

LockstepLink::~LockstepLink() {
  if (reader_) reader_->set_listener(nullptr);
  if (writer_) writer_->set_listener(nullptr);
}

std::size_t LockstepLink::remote_readers() const {
  // The participant's own reader matches its writer too: count the others' alone, by the GUID
  // prefix (the participant's) at the head of each handle.
  const auto& own = participant_.raw()->guid().guidPrefix;
  const std::string own_prefix(reinterpret_cast<const char*>(own.value), own.size);
  std::size_t n = 0;
  for (const std::string& h : writer_listener_->matched())
    if (h.compare(0, own_prefix.size(), own_prefix) != 0) ++n;
  return n;
}

bool LockstepLink::join(const std::atomic<bool>& stop) {
  const auto deadline = Clock::now() + std::chrono::duration<double>(options_.join_timeout_s);
  auto missing = [&] {
    std::string names;
    for (const auto& [name, peer] : peers_)
      if (!peer.joined) names += (names.empty() ? "" : ", ") + name;
    return names;
  };
  // Every other process's reader first: a frame written before a reader matched would not reach it.
  while (remote_readers() < peers_.size()) {
    if (stop.load()) return false;
    if (Clock::now() > deadline)
      throw LockstepError("lockstep: after " + std::to_string(static_cast<int>(options_.join_timeout_s)) +
                          " s only " + std::to_string(remote_readers()) + " of the " +
                          std::to_string(peers_.size()) + " other processes (" + missing() +
                          ") listen on DDS domain " + std::to_string(participant_.domain()) +
                          "; start every process of the deployment with --sim-time on that domain");
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
  send_frame(0, false);  // hello: how the others learn this process's writer
  while (!missing().empty()) {
    if (stop.load()) return false;
    if (Clock::now() > deadline)
      throw LockstepError("lockstep: no word from process(es) " + missing() + " within " +
                          std::to_string(static_cast<int>(options_.join_timeout_s)) + " s on DDS domain " +
                          std::to_string(participant_.domain()));
    reader_->wait_for_unread_message(eprosima::fastrtps::Duration_t(0, 20'000'000));
    take_frames();
  }
  return true;
}

void LockstepLink::take_frames() {
  fdds::SampleInfo info;
  while (reader_->take_next_sample(in_.get(), &info) == ReturnCode_t::RETCODE_OK) {
    if (!info.valid_data) continue;
    const std::string from(text_of(in_->process_name()));
    const std::string writer = handle_key(info.publication_handle);
    if (writer == own_writer_) continue;  // its own, through its own participant
    auto peer = peers_.find(from);
    const auto [bound, fresh] = process_writer_.emplace(from, writer);
    const bool unknown = peer == peers_.end() && from != options_.process;
    if (unknown || from == options_.process || (!fresh && bound->second != writer))
      throw LockstepError("lockstep: a frame from " +
                          (unknown ? "process '" + from + "', which is not in this deployment"
                                   : "a second process named '" + from + "'") +
                          ": another run on DDS domain " + std::to_string(participant_.domain()) +
                          "? Give each run its own --domain");
    writer_of_[writer] = from;
    if (in_->failed())
      throw LockstepError("lockstep: process '" + from + "' stopped short of the end (" +
                          std::string(text_of(in_->reason())) + "); the run cannot go on and has no result");
    const auto& links = in_->links();
    const auto& sizes = in_->sizes();
    const auto& payload = in_->payload();
    if (links.size() != sizes.size())
      throw LockstepError("lockstep: a malformed frame from " + from + " (links and sizes differ)");
    std::size_t at = 0;
    for (std::size_t i = 0; i < links.size(); ++i) {
      if (links[i] >= sinks_.size() || at + sizes[i] > payload.size())
        throw LockstepError("lockstep: a malformed frame from " + from + " (link " + std::to_string(links[i]) +
                            " of " + std::to_string(sinks_.size()) + "; a different deployment file there?)");
      if (sinks_[links[i]] && !sinks_[links[i]]->deliver(payload.data() + at, sizes[i]))
        throw LockstepError("lockstep: a sample from " + from + " that does not decode (link " +
                            std::to_string(links[i]) + "; a different deployment or build there?)");
      at += sizes[i];
      ++stats_.samples_received;
    }
    peer->second.joined = true;
    peer->second.done_until_ns = std::max(peer->second.done_until_ns, in_->done_until_ns());
    peer->second.finished = peer->second.finished || in_->finished();
    ++stats_.frames_received;
  }
}

void LockstepLink::check_lost() {
  for (const std::string& handle : listener_->lost()) {
    auto w = writer_of_.find(handle);
    if (w == writer_of_.end()) continue;  // not a writer of this run (or our own)
    const Peer& peer = peers_.at(w->second);
    if (peer.finished) continue;
    char at[64];
    std::snprintf(at, sizeof at, "%.3f", seconds(peer.done_until_ns));
    throw LockstepError("lockstep: process '" + w->second + "' was lost after it had run to simulated t = " + at +
                        " s (DDS stopped hearing it: killed, stopped or cut off, or it ended); the run cannot go "
                        "on and has no result");
  }
}

int64_t LockstepLink::grant() const {
  int64_t bound = INT64_MAX;
  for (const auto& [from, lookahead] : plan_.lookahead_ns) {
    const Peer& p = peers_.at(from);
    if (!p.finished) bound = std::min(bound, saturating_add(p.done_until_ns, lookahead));
  }
  return bound;
}

int64_t LockstepLink::wait_for_grant(int64_t next_release_ns, const std::atomic<bool>& stop) {
  const auto t0 = Clock::now();
  auto warn_at = t0 + std::chrono::seconds(10);
  for (;;) {
    take_frames();
    check_lost();
    if (grant() > next_release_ns) break;
    if (stop.load()) return next_release_ns;
    if (!options_.quiet && Clock::now() > warn_at) {
      warn_at += std::chrono::seconds(10);
      std::string slow;
      for (const auto& [from, lookahead] : plan_.lookahead_ns)
        if (!peers_.at(from).finished && saturating_add(peers_.at(from).done_until_ns, lookahead) <= next_release_ns)
          slow += (slow.empty() ? "" : ", ") + from;
      std::fprintf(stderr, "gondola: lockstep: waiting %.0f s for %s at simulated t = %.3f s\n",
                   std::chrono::duration<double>(Clock::now() - t0).count(), slow.c_str(), seconds(next_release_ns));
    }
    reader_->wait_for_unread_message(eprosima::fastrtps::Duration_t(0, 100'000'000));
  }
  stats_.waited_s += std::chrono::duration<double>(Clock::now() - t0).count();
  const int64_t bound = grant();
  return sources_.empty() ? bound : std::min(bound, saturating_add(next_release_ns, kMaxStretchNs));
}

void LockstepLink::append_held(Source& s) {
  scratch_.clear();
  const std::size_t size = s.glue->serialize_held(scratch_);
  if (out_->links().size() == kMaxSamplesPerFrame || out_->payload().size() + size > kMaxPayloadBytes)
    send_frame(last_done_until_ns_, false);  // full: these samples now, no progress claimed
  out_->links().push_back(s.plan->index);
  out_->sizes().push_back(static_cast<uint32_t>(size));
  out_->payload().insert(out_->payload().end(), scratch_.begin(), scratch_.end());
  s.held_sent = true;
}

void LockstepLink::publish(int64_t done_until_ns, bool finished) {
  int64_t stamp = 0;
  for (auto& s : sources_) {
    while (s.glue->next(stamp)) {
      if (s.holding && !s.held_sent && read_before_next(*s.plan, s.held_stamp_ns, stamp)) append_held(s);
      s.glue->hold();
      s.holding = true;
      s.held_sent = false;
      s.held_stamp_ns = stamp;
    }
    // The newest may be read before anything newer is written: it goes now.
    if (s.holding && !s.held_sent) append_held(s);
    if (s.glue->dropped() > 0)
      throw std::logic_error("lockstep: the tap of " + s.plan->output.str() + " overflowed in one stretch");
  }
  // Nobody waits on a process whose outputs no other reads (a monitor): it tells its end alone.
  if (!finished && (sources_.empty() || (out_->links().empty() && done_until_ns == last_done_until_ns_))) return;
  send_frame(done_until_ns, finished);
  // The last frame must reach the others before this participant goes: without it they would
  // take the end of this process for its loss.
  if (finished && writer_->wait_for_acknowledgments(eprosima::fastrtps::Duration_t(10, 0)) != ReturnCode_t::RETCODE_OK)
    throw LockstepError("lockstep: the others did not acknowledge this process's last frame within 10 s");
}

void LockstepLink::farewell(const std::string& reason) noexcept {
  try {
    out_->links().clear();
    out_->sizes().clear();
    out_->payload().clear();
    out_->failed(true);
    copy_text(out_->reason(), reason);
    send_frame(last_done_until_ns_, false);
    // Reliable: give the others' acknowledgements a moment before the participant goes.
    writer_->wait_for_acknowledgments(eprosima::fastrtps::Duration_t(0, 500'000'000));
  } catch (const std::exception&) {
    // The others notice this process gone by the participant's lease instead.
  }
}

void LockstepLink::send_frame(int64_t done_until_ns, bool finished) {
  out_->header().seq(++frame_seq_);
  copy_text(out_->process_name(), options_.process);
  out_->done_until_ns(done_until_ns);
  out_->finished(finished);
  // KEEP_ALL: a full history waits for readers' acknowledgements (max_blocking_time) rather than
  // drop a frame; a reader that went away is noticed by check_lost.
  for (;;) {
    const ReturnCode_t rc = writer_->write(out_.get(), fdds::HANDLE_NIL);
    if (rc == ReturnCode_t::RETCODE_OK) break;
    if (rc != ReturnCode_t::RETCODE_TIMEOUT)
      throw LockstepError("lockstep: cannot write a frame on " + kLockstepTopic + " (DDS return code " +
                          std::to_string(rc()) + "; frame " + std::to_string(frame_seq_) + " of " +
                          std::to_string(out_->links().size()) + " samples, " +
                          std::to_string(out_->payload().size()) + " bytes)");
    if (out_->failed()) throw LockstepError("lockstep: the others do not take this process's last frame");
    take_frames();
    check_lost();
  }
  stats_.frames_sent++;
  stats_.samples_sent += out_->links().size();
  stats_.bytes_sent += out_->payload().size();
  last_done_until_ns_ = done_until_ns;
  out_->links().clear();
  out_->sizes().clear();
  out_->payload().clear();
}

}  // namespace gondola::dds

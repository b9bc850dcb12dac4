#pragma once
// Typed ports. A component declares them as members; the deployment connects them.
//  - Output<T>: writes a sample; the runtime stamps its header (seq, time) and fans it out.
//  - Input<T>: the latest sample with its age (sampled state: gyro rates, requests, encoders).
//  - QueuedInput<T>: a bounded queue, every sample kept in order (commands).
// Inside one thread an Input reads the Output's storage directly; across threads each Input owns
// a lock-free channel (triple buffer, or SPSC queue for QueuedInput) that one writer fills.
// An Input fed by a component of its own task ages in that task's steps, not in time: when the
// task is late (a slip, the host pausing the machine), its components' samples to each other are
// exactly as fresh as they were, and only links between tasks or processes can go stale.
#include <algorithm>
#include <cstdint>
#include <limits>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

#include "runtime/delay_line.hpp"
#include "runtime/doorbell.hpp"
#include "runtime/spsc_queue.hpp"
#include "runtime/triple_buffer.hpp"
#include "runtime/type_name.hpp"

namespace gondola {

class Component;

// Generated IDL types that travel on ports all begin with a SampleHeader.
template <class T>
concept Message = requires(T t) {
  t.header().seq(uint64_t{});
  t.header().stamp_ns(int64_t{});
};

inline constexpr int64_t kNever = std::numeric_limits<int64_t>::min();

template <class T>
struct Stamped {
  T msg{};
  int64_t arrival_ns = kNever;  // when it reached this side, on the receiving executor's time base
};

class PortBase {
 public:
  PortBase(Component& owner, std::string name, const std::string& type_name);
  PortBase(const PortBase&) = delete;
  PortBase& operator=(const PortBase&) = delete;
  virtual ~PortBase() = default;

  const std::string& name() const { return name_; }
  const std::string& type_name() const { return type_name_; }
  Component& owner() const { return owner_; }
  std::string full_name() const;  // "component.port"

 protected:
  int64_t now_ns() const { return *now_ns_; }

 private:
  Component& owner_;
  std::string name_;
  std::string type_name_;
  const int64_t* now_ns_;
};

enum class InputKind { Sampled, Queued };

// How the two ends of a connection run, which decides how the input reads and ages its samples.
enum class Link {
  same_thread,   // read in place, aged in time (simulated time: every task on one thread)
  same_task,     // read in place, aged in the task's own steps (a late step is not a lost link)
  cross_thread,  // a lock-free channel, aged in time since arrival
};

class InputBase : public PortBase {
 public:
  InputBase(Component& owner, std::string name, const std::string& type_name, InputKind kind);
  InputKind kind() const { return kind_; }
  bool connected() const { return connected_; }
  // Claims the input for one writer; a second connection is a deployment error.
  void mark_connected(const std::string& by);
  const std::string& connected_from() const { return connected_from_; }
  // Called by the runtime before each step of the owner, with the owner's task period.
  virtual void refresh(int64_t period_ns) = 0;

  // Sampled inputs: a sample older than this is stale. Set by the component, overridable per connection.
  int64_t stale_after_ns() const { return stale_after_ns_; }
  void set_stale_after_ns(int64_t ns) { stale_after_ns_ = ns; }
  // Steps at which this connected input was stale (no sample yet, or too old): for run reports.
  uint64_t stale_steps() const { return stale_steps_; }
  // Simulated time: models a late link (as DDS between processes is): each sample reaches this
  // input latency_ns plus a pseudo-random 0..jitter_ns after it was written, never before the one
  // written ahead of it (so late samples bunch). Only on an input read in place from another
  // task (Link::same_thread), or fed from another process on simulated time (the lockstep link);
  // false otherwise. Allocates; before start.
  virtual bool delay(int64_t latency_ns, int64_t jitter_ns, uint64_t seed) = 0;
  virtual bool delayed() const { return false; }

 protected:
  int64_t stale_after_ns_ = std::numeric_limits<int64_t>::max();
  uint64_t stale_steps_ = 0;

 private:
  InputKind kind_;
  bool connected_ = false;
  std::string connected_from_;
};

// How an output's samples must travel between processes: `sampled` state, where the newest
// sample is what counts (best effort over DDS), or `every` sample in order, for commands and
// their acknowledgements (reliable over DDS; a command queue may only be fed by such an output).
enum class Delivery : uint8_t { sampled, every };

class OutputBase : public PortBase {
 public:
  OutputBase(Component& owner, std::string name, const std::string& type_name, Delivery delivery);
  Delivery delivery() const { return delivery_; }
  // The simulation's truth (the plant's true state, which no sensor measures): flight components
  // may not read it, except in a deployment declared an ideal-knowledge test (runtime/assembly.cpp).
  bool truth() const { return truth_; }
  void mark_truth() { truth_ = true; }
  // Connects to an input of the same message type (checked by the caller by type name).
  virtual void connect(InputBase& input, Link link) = 0;
  uint64_t writes() const { return seq_; }
  // The component is in fault or safe: writes the sample declared for that (Output<T>::set_safe_sample)
  // and returns true, or writes nothing and returns false when none was declared. Allocation-free.
  virtual bool write_safe() = 0;
  virtual bool has_safe_sample() const = 0;

 protected:
  uint64_t seq_ = 0;

 private:
  Delivery delivery_;
  bool truth_ = false;
};

template <Message T>
class Output;

template <Message T>
class Input final : public InputBase {
 public:
  Input(Component& owner, std::string name, int64_t stale_after_ns)
      : InputBase(owner, std::move(name), type_name_of<T>(), InputKind::Sampled) {
    stale_after_ns_ = stale_after_ns;
  }

  bool has_value() const { return current_->arrival_ns != kNever; }
  const T& value() const { return current_->msg; }
  const T* operator->() const { return &current_->msg; }
  int64_t age_ns() const {
    if (!has_value()) return std::numeric_limits<int64_t>::max();
    return same_task_ ? task_age_ns_ : now_ns() - current_->arrival_ns;
  }
  // No sample yet, or the newest is older than the limit (set by the component, overridable per connection).
  bool stale() const { return age_ns() > stale_after_ns_; }
  bool updated() const { return updated_; }  // a new sample arrived since the previous step

  void refresh(int64_t period_ns) override {
    if (channel_) {
      // The channel says what is new: a writer in another process restarts its seq from 1.
      updated_ = channel_->read(local_);
    } else if (delay_) {
      updated_ = delay_->pass(now_ns(), local_);
    } else {
      const uint64_t seq = current_->msg.header().seq();
      updated_ = has_value() && seq != last_seq_;
      last_seq_ = seq;
    }
    if (same_task_ && has_value()) {
      // Written earlier in this step (stamped now), or at the task's previous step; one period
      // more for each step that brought nothing new, however late those steps were.
      if (updated_) {
        task_age_ns_ = current_->msg.header().stamp_ns() == now_ns() ? 0 : period_ns;
      } else {
        task_age_ns_ += period_ns;
      }
    }
    if (connected() && stale()) ++stale_steps_;
  }

  // Wiring, done before start: read an output of the same thread in place ...
  void bind_direct(Output<T>& writer, bool same_task) {
    writer_ = &writer;
    current_ = &writer.latest();
    same_task_ = same_task;
  }

  // A second call replaces the first (a scenario's late link over a connection's latency_ticks).
  // An input fed from another process (remote: no writer here) is then fed with offer_delayed.
  bool delay(int64_t latency_ns, int64_t jitter_ns, uint64_t seed) override {
    if (same_task_ || channel_ || (!writer_ && !connected())) return false;
    auto line = std::make_unique<DelayLine<Stamped<T>>>(latency_ns, jitter_ns, seed);
    if (writer_) writer_->replace_delay_line(delay_.get(), line.get());
    delay_ = std::move(line);
    current_ = &local_;
    return true;
  }
  bool delayed() const override { return delay_ != nullptr; }
  // Every sample its writer in another process wrote, in order (the lockstep link's).
  void offer_delayed(const Stamped<T>& sample) { delay_->offer(sample); }
  // ... or own a channel that one writer in another thread (an Output, or the DDS bridge) fills.
  TripleBuffer<Stamped<T>>& channel() {
    if (!channel_) channel_ = std::make_unique<TripleBuffer<Stamped<T>>>();
    return *channel_;
  }

 private:
  Stamped<T> local_;
  const Stamped<T>* current_ = &local_;
  Output<T>* writer_ = nullptr;  // in this thread, read in place (or through delay_)
  std::unique_ptr<DelayLine<Stamped<T>>> delay_;
  std::unique_ptr<TripleBuffer<Stamped<T>>> channel_;
  uint64_t last_seq_ = 0;
  bool updated_ = false;
  bool same_task_ = false;
  int64_t task_age_ns_ = 0;
};

template <Message T>
class QueuedInput final : public InputBase {
 public:
  QueuedInput(Component& owner, std::string name, std::size_t capacity)
      : InputBase(owner, std::move(name), type_name_of<T>(), InputKind::Queued), queue_(capacity) {}

  // The next command: from the connected writer first, then from the ground (DDS), each in order.
  bool pop(T& out) {
    if (!queue_.pop(scratch_) && !(external_ && external_->pop(scratch_))) return false;
    out = scratch_.msg;
    return true;
  }
  uint64_t dropped() const { return queue_.dropped() + (external_ ? external_->dropped() : 0); }
  uint64_t high_water() const { return std::max(queue_.high_water(), external_ ? external_->high_water() : 0); }
  // The queue of the one connected writer.
  SpscQueue<Stamped<T>>& queue() { return queue_; }
  // A second queue, for commands arriving from outside the deployment (the ground, over DDS).
  // Created before start, by the one thread that will fill it.
  SpscQueue<Stamped<T>>& external_queue() {
    if (!external_) external_ = std::make_unique<SpscQueue<Stamped<T>>>(queue_.capacity());
    return *external_;
  }
  void refresh(int64_t) override {}
  bool delay(int64_t, int64_t, uint64_t) override { return false; }  // commands are not delayed

 private:
  SpscQueue<Stamped<T>> queue_;
  std::unique_ptr<SpscQueue<Stamped<T>>> external_;
  Stamped<T> scratch_;
};

template <Message T>
class Output final : public OutputBase {
 public:
  Output(Component& owner, std::string name, Delivery delivery = Delivery::sampled)
      : OutputBase(owner, std::move(name), type_name_of<T>(), delivery) {}

  // Stamps the header and hands the sample to every connected reader. Allocation-free.
  void write(const T& msg) {
    latest_.msg = msg;
    latest_.msg.header().seq(++seq_);
    latest_.msg.header().stamp_ns(now_ns());
    latest_.arrival_ns = now_ns();
    for (auto* channel : channels_) channel->write(latest_);
    for (auto* queue : queues_) queue->push(latest_);
    for (auto* line : delay_lines_) line->offer(latest_);
    for (auto& tap : taps_) tap.offer(latest_);
  }

  const Stamped<T>& latest() const { return latest_; }
  bool written() const { return seq_ > 0; }

  // What this output carries while its component is in fault or safe (declared once, before
  // start: Component::safe_output). Stamped and fanned out like any sample.
  void set_safe_sample(const T& msg) {
    safe_sample_ = msg;
    has_safe_ = true;
  }
  bool has_safe_sample() const override { return has_safe_; }
  bool write_safe() override {
    if (!has_safe_) return false;
    write(safe_sample_);
    return true;
  }

  void connect(InputBase& input, Link link) override {
    if (auto* sampled = dynamic_cast<Input<T>*>(&input)) {
      sampled->mark_connected(full_name());
      if (link == Link::cross_thread) {
        channels_.push_back(&sampled->channel());
      } else {
        sampled->bind_direct(*this, link == Link::same_task);
      }
    } else if (auto* queued = dynamic_cast<QueuedInput<T>*>(&input)) {
      queued->mark_connected(full_name());
      queues_.push_back(&queued->queue());
    } else {
      throw std::logic_error(full_name() + " (" + type_name() + ") cannot feed " + input.full_name() + " (" +
                             input.type_name() + ")");
    }
  }

  // A queue for a consumer outside the component graph (the DDS bridge, a recorder), popped from
  // its own thread. It receives every sample, or with `min_interval_ns` > 0 at most one per
  // interval of stamp time (a telemetry tap decimated here, so a 13 kHz port hands over 10 a
  // second, not 13 000); `bell`, if given, is rung after each sample handed over.
  // Created before start.
  SpscQueue<Stamped<T>>& add_tap(std::size_t capacity, int64_t min_interval_ns = 0, Doorbell* bell = nullptr) {
    taps_.push_back(Tap{std::make_unique<SpscQueue<Stamped<T>>>(capacity), min_interval_ns, kNever, bell});
    return *taps_.back().queue;
  }

  // A delayed reader of this thread's (Input::delay) takes every sample, as a link between
  // processes carries each one; `old` (if any) is the line it had before.
  void replace_delay_line(DelayLine<Stamped<T>>* old, DelayLine<Stamped<T>>* line) {
    std::erase(delay_lines_, old);
    delay_lines_.push_back(line);
  }

 private:
  struct Tap {
    std::unique_ptr<SpscQueue<Stamped<T>>> queue;
    int64_t min_interval_ns;
    int64_t last_ns;
    Doorbell* bell;

    void offer(const Stamped<T>& s) {
      const int64_t stamp = s.msg.header().stamp_ns();
      if (min_interval_ns > 0 && last_ns != kNever && stamp - last_ns < min_interval_ns) return;
      last_ns = stamp;
      queue->push(s);
      if (bell) bell->ring();
    }
  };

  Stamped<T> latest_;
  T safe_sample_{};
  bool has_safe_ = false;
  std::vector<TripleBuffer<Stamped<T>>*> channels_;
  std::vector<SpscQueue<Stamped<T>>*> queues_;
  std::vector<DelayLine<Stamped<T>>*> delay_lines_;
  std::vector<Tap> taps_;
};

}  // namespace gondola

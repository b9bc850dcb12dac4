#pragma once
// The glue between one message type and DDS: an Outbound that drains a port's tap into a writer,
// an Inbound that feeds a reader's samples into ports, and the type support. Templates, so that
// the message library instantiates them for its types (idl/type_support.cpp) and the runtime
// names none of them.
#include <fastdds/dds/publisher/DataWriter.hpp>
#include <fastdds/dds/subscriber/DataReader.hpp>
#include <fastdds/dds/subscriber/SampleInfo.hpp>
#include <fastdds/dds/topic/TypeSupport.hpp>

#include <algorithm>
#include <stdexcept>
#include <vector>

#include "runtime/dds/glue.hpp"
#include "runtime/port.hpp"
#include "runtime/type_name.hpp"

namespace gondola::dds {

template <class T>
class PortOutbound final : public Outbound {
 public:
  PortOutbound(Output<T>& port, fdds::DataWriter* writer, const std::string& topic, int64_t min_interval_ns,
               Doorbell* bell)
      : Outbound(topic), tap_(port.add_tap(1024, min_interval_ns, bell)), writer_(writer),
        renumber_(min_interval_ns > 0) {}

  std::size_t pump(int64_t stamp_to_wall_ns) override {
    std::size_t n = 0;
    while (tap_.pop(sample_)) {
      // A decimated tap is a stream of its own, numbered 1, 2, 3...: a receiver's gap count
      // (`gondola topic hz`) then means loss, not decimation. stamp_ns still dates the sample.
      if (renumber_) sample_.msg.header().seq(++tap_seq_);
      const int64_t written_ns = sample_.msg.header().stamp_ns() + stamp_to_wall_ns;
      const eprosima::fastrtps::Time_t written(static_cast<int32_t>(written_ns / 1'000'000'000),
                                               static_cast<uint32_t>(written_ns % 1'000'000'000));
      writer_->write_w_timestamp(&sample_.msg, fdds::HANDLE_NIL, written);
      ++n;
    }
    sent_.fetch_add(n, std::memory_order_relaxed);
    return n;
  }
  uint64_t dropped() const override { return tap_.dropped(); }

 private:
  SpscQueue<Stamped<T>>& tap_;
  fdds::DataWriter* writer_;
  bool renumber_;
  uint64_t tap_seq_ = 0;
  Stamped<T> sample_;
};

template <class T>
class PortInbound final : public Inbound {
 public:
  PortInbound(fdds::DataReader* reader, const std::string& topic) : Inbound(topic, reader) {}

  void feed(InputBase& port, bool external) override {
    if (auto* sampled = dynamic_cast<Input<T>*>(&port)) {
      channels_.push_back(&sampled->channel());
    } else {
      auto& queued = dynamic_cast<QueuedInput<T>&>(port);
      queues_.push_back(external ? &queued.external_queue() : &queued.queue());
    }
  }

  std::size_t pump(int64_t now_ns, int64_t wall_ns) override {
    std::size_t n = 0;
    fdds::SampleInfo info;
    while (reader_->take_next_sample(&sample_.msg, &info) == ReturnCode_t::RETCODE_OK) {
      if (!info.valid_data) continue;
      ++n;
      count_sequence(info.publication_handle.value, sizeof(info.publication_handle.value), sample_.msg.header().seq());
      record_age(info.source_timestamp.to_ns(), wall_ns, now_ns);
      sample_.arrival_ns = now_ns;
      for (auto* channel : channels_) channel->write(sample_);
      for (auto* queue : queues_) queue->push(sample_);
      if (observer_) observer_(&sample_.msg);
    }
    received_.fetch_add(n, std::memory_order_relaxed);
    return n;
  }

 private:
  std::vector<TripleBuffer<Stamped<T>>*> channels_;
  std::vector<SpscQueue<Stamped<T>>*> queues_;
  Stamped<T> sample_;
};

// CDR bytes of one sample and back, with the type's own serializer (buffers sized once).
template <class T, class PubSub>
class CdrCodec {
 public:
  CdrCodec() : payload_(type_.m_typeSize) {}
  std::size_t append(T& msg, std::vector<uint8_t>& out) {
    payload_.length = 0;
    payload_.pos = 0;
    if (!type_.serialize(&msg, &payload_)) throw std::runtime_error("cannot serialize a " + type_name_of<T>());
    out.insert(out.end(), payload_.data, payload_.data + payload_.length);
    return payload_.length;
  }
  bool decode(const uint8_t* bytes, std::size_t size, T& msg) {
    if (size > payload_.max_size) return false;
    std::copy(bytes, bytes + size, payload_.data);
    payload_.length = static_cast<uint32_t>(size);
    payload_.pos = 0;
    return type_.deserialize(&payload_, &msg);
  }

 private:
  PubSub type_;
  eprosima::fastrtps::rtps::SerializedPayload_t payload_;
};

template <class T, class PubSub>
class PortLockstepSource final : public LockstepSource {
 public:
  // 4096 samples: 315 ms of a 13 kHz output, more than the longest window the link runs.
  explicit PortLockstepSource(Output<T>& port) : tap_(port.add_tap(4096)) {}
  bool next(int64_t& stamp_ns) override {
    if (!tap_.pop(next_)) return false;
    stamp_ns = next_.msg.header().stamp_ns();
    return true;
  }
  void hold() override { held_ = next_; }
  std::size_t serialize_held(std::vector<uint8_t>& out) override { return codec_.append(held_.msg, out); }
  uint64_t dropped() const override { return tap_.dropped(); }

 private:
  SpscQueue<Stamped<T>>& tap_;
  Stamped<T> next_, held_;
  CdrCodec<T, PubSub> codec_;
};

template <class T, class PubSub>
class PortLockstepSink final : public LockstepSink {
 public:
  void feed(InputBase& port) override { inputs_.push_back(&dynamic_cast<Input<T>&>(port)); }
  bool deliver(const uint8_t* bytes, std::size_t size) override {
    if (!codec_.decode(bytes, size, sample_.msg)) return false;
    for (auto* in : inputs_) in->offer_delayed(sample_);
    return true;
  }

 private:
  std::vector<Input<T>*> inputs_;
  Stamped<T> sample_;
  CdrCodec<T, PubSub> codec_;
};

template <class T, class PubSub>
TypeGlue make_glue() {
  TypeGlue g;
  g.type_name = type_name_of<T>();
  g.type_support = [] {
    fdds::TypeSupport ts(new PubSub());
    // Legacy TypeObjects go out for dynamic tools; XTypes TypeInformation would make Cyclone
    // 0.10 refuse the match (docs/platform-notes.md), so it stays off.
    ts->auto_fill_type_information(false);
    ts->auto_fill_type_object(true);
    return ts;
  };
  g.outbound = [](OutputBase& port, fdds::DataWriter* w, const std::string& topic, int64_t min_interval_ns,
                  Doorbell* bell) {
    return std::unique_ptr<Outbound>(
        new PortOutbound<T>(static_cast<Output<T>&>(port), w, topic, min_interval_ns, bell));
  };
  g.inbound = [](fdds::DataReader* r, const std::string& topic) {
    return std::unique_ptr<Inbound>(new PortInbound<T>(r, topic));
  };
  g.lockstep_source = [](OutputBase& port) {
    return std::unique_ptr<LockstepSource>(new PortLockstepSource<T, PubSub>(static_cast<Output<T>&>(port)));
  };
  g.lockstep_sink = [] { return std::unique_ptr<LockstepSink>(new PortLockstepSink<T, PubSub>()); };
  return g;
}

}  // namespace gondola::dds

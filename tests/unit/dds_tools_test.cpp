// The ground tools' DDS side (runtime/dds/tools.hpp, dynamic_json.hpp, rate_meter.hpp): every
// message type read through its TypeObject agrees byte for byte with the generated code; discovery
// lists a topic and its writer; echo prints a GyroSample's fields; hz measures a 100 Hz writer and
// counts a deliberate sequence gap. Real Fast DDS in this process, one private domain per test.
#include <atomic>
#include <chrono>
#include <cmath>
#include <cstring>
#include <thread>

#include <fastdds/dds/publisher/DataWriter.hpp>
#include <fastdds/dds/topic/TopicDataType.hpp>
#include <fastrtps/types/DynamicDataFactory.h>
#include <fastrtps/types/DynamicPubSubType.h>
#include <fastrtps/types/DynamicType.h>
#include <fastrtps/types/DynamicTypeMember.h>
#include <fastrtps/types/MemberDescriptor.h>
#include <fastrtps/types/TypeDescriptor.h>
#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <gondola/msg/azimuth.h>
#include <gondola/msg/system.h>

#include "runtime/clock.hpp"
#include "runtime/dds/discovery.hpp"
#include "runtime/dds/dynamic_json.hpp"
#include "runtime/dds/glue.hpp"
#include "runtime/dds/participant.hpp"
#include "runtime/dds/rate_meter.hpp"
#include "runtime/dds/tools.hpp"
#include "runtime/fixed_text.hpp"

namespace gondola::dds {
namespace {

using ::testing::HasSubstr;
using eprosima::fastrtps::rtps::SerializedPayload_t;

constexpr double kDiscoveryS = 10.0;  // generous: matching is occasionally an announcement late

// ---- Dynamic types against the generated code -------------------------------------------------

// Gives every primitive member of `data` a distinct value (counter-derived), recursing into
// nested structs and arrays; char arrays get short text.
void fill(ftypes::DynamicData& data, const ftypes::DynamicType_ptr& type, int& counter);

void fill_value(ftypes::DynamicData& data, ftypes::MemberId id, const ftypes::DynamicType_ptr& type, int& counter) {
  const int n = ++counter;
  switch (type->get_kind()) {
    case ftypes::TK_BOOLEAN: data.set_bool_value(n % 2 == 1, id); break;
    case ftypes::TK_BYTE: data.set_byte_value(static_cast<ftypes::octet>(n), id); break;
    case ftypes::TK_CHAR8: data.set_char8_value(static_cast<char>('a' + n % 26), id); break;
    case ftypes::TK_INT16: data.set_int16_value(static_cast<int16_t>(-n), id); break;
    case ftypes::TK_UINT16: data.set_uint16_value(static_cast<uint16_t>(n), id); break;
    case ftypes::TK_INT32: data.set_int32_value(-n * 1000, id); break;
    case ftypes::TK_UINT32: data.set_uint32_value(static_cast<uint32_t>(n) * 1000u, id); break;
    case ftypes::TK_INT64: data.set_int64_value(-static_cast<int64_t>(n) * 1'000'000'007, id); break;
    case ftypes::TK_UINT64: data.set_uint64_value(static_cast<uint64_t>(n) * 1'000'000'007u, id); break;
    case ftypes::TK_FLOAT32: data.set_float32_value(static_cast<float>(n) + 0.25f, id); break;
    case ftypes::TK_FLOAT64: data.set_float64_value(n + 0.125, id); break;
    case ftypes::TK_STRUCTURE: {
      ftypes::DynamicData* inner = data.loan_value(id);
      ASSERT_NE(inner, nullptr);
      fill(*inner, type, counter);
      data.return_loaned_value(inner);
      break;
    }
    case ftypes::TK_ARRAY: {
      ftypes::DynamicData* inner = data.loan_value(id);
      ASSERT_NE(inner, nullptr);
      const ftypes::DynamicType_ptr element = type->get_descriptor()->get_element_type();
      // Text in a char array stops short of the end, as copy_text leaves it.
      const uint32_t items = element->get_kind() == ftypes::TK_CHAR8 ? 3 : inner->get_item_count();
      for (uint32_t i = 0; i < items; ++i) fill_value(*inner, i, element, counter);
      data.return_loaned_value(inner);
      break;
    }
    case ftypes::TK_SEQUENCE: {  // two items
      ftypes::DynamicData* inner = data.loan_value(id);
      ASSERT_NE(inner, nullptr);
      const ftypes::DynamicType_ptr element = type->get_descriptor()->get_element_type();
      for (int i = 0; i < 2; ++i) {
        ftypes::MemberId item = 0;
        ASSERT_EQ(inner->insert_sequence_data(item), ReturnCode_t::RETCODE_OK);
        fill_value(*inner, item, element, counter);
      }
      data.return_loaned_value(inner);
      break;
    }
    default: FAIL() << "member kind " << int(type->get_kind()) << " not covered by this test";
  }
}

void fill(ftypes::DynamicData& data, const ftypes::DynamicType_ptr& type, int& counter) {
  std::map<ftypes::MemberId, ftypes::DynamicTypeMember*> members;
  type->get_all_members(members);
  for (const auto& [id, m] : members) fill_value(data, id, m->get_descriptor()->get_type(), counter);
}

struct DynamicSample {
  ftypes::DynamicType_ptr type;
  ftypes::DynamicData* data;
  explicit DynamicSample(const std::string& type_name) : type(dynamic_type_of(type_name)) {
    data = type ? ftypes::DynamicDataFactory::get_instance()->create_data(type) : nullptr;
  }
  ~DynamicSample() {
    if (data) ftypes::DynamicDataFactory::get_instance()->delete_data(data);
  }
};

TEST(DynamicJson, EveryMessageTypeReadsAsTheGeneratedCodeWritesIt) {
  register_type_objects();
  const auto names = glue_type_names();
  ASSERT_GE(names.size(), 20u);
  for (const std::string& name : names) {
    SCOPED_TRACE(name);
    DynamicSample dyn(name);
    ASSERT_TRUE(dyn.type) << "no TypeObject registered for " << name;
    int counter = 0;
    fill(*dyn.data, dyn.type, counter);
    ASSERT_GT(counter, 2);

    // Dynamic -> bytes -> generated type -> bytes: the same bytes, so both read the wire alike.
    ftypes::DynamicPubSubType dyn_pubsub(dyn.type);
    SerializedPayload_t from_dynamic(dyn_pubsub.getSerializedSizeProvider(dyn.data)());
    ASSERT_TRUE(dyn_pubsub.serialize(dyn.data, &from_dynamic));
    fdds::TypeSupport generated = find_glue(name)->type_support();
    void* typed = generated->createData();
    ASSERT_TRUE(generated->deserialize(&from_dynamic, typed));
    SerializedPayload_t from_generated(generated->m_typeSize);
    ASSERT_TRUE(generated->serialize(typed, &from_generated));
    generated->deleteData(typed);
    ASSERT_EQ(from_generated.length, from_dynamic.length);
    EXPECT_EQ(std::memcmp(from_generated.data, from_dynamic.data, from_dynamic.length), 0);

    // And the JSON of any type is valid JSON with a header.seq.
    const auto j = nlohmann::json::parse(to_json(*dyn.data, dyn.type));
    EXPECT_TRUE(j.at("header").at("seq").is_number_unsigned());
    uint64_t seq = 0;
    EXPECT_TRUE(header_seq(*dyn.data, seq));
    EXPECT_EQ(j["header"]["seq"].get<uint64_t>(), seq);
  }
}

// A generated sample as its bytes, read back as a DynamicData, printed.
template <class T>
std::string json_of(const T& sample) {
  register_type_objects();
  fdds::TypeSupport generated = find_glue(type_name_of<T>())->type_support();
  SerializedPayload_t payload(generated->m_typeSize);
  EXPECT_TRUE(generated->serialize(const_cast<T*>(&sample), &payload));
  DynamicSample dyn(type_name_of<T>());
  ftypes::DynamicPubSubType dyn_pubsub(dyn.type);
  EXPECT_TRUE(dyn_pubsub.deserialize(&payload, dyn.data));
  return to_json(*dyn.data, dyn.type);
}

msg::GyroSample gyro(uint64_t seq) {
  msg::GyroSample g;
  g.header().seq(seq);
  g.header().stamp_ns(-5);
  g.yaw_rate_dps(1.5);
  g.pitch_rate_dps(0.0);
  g.roll_rate_dps(-2.25);
  g.valid(true);
  return g;
}

TEST(DynamicJson, GyroSampleHasNamedFieldsNestedHeaderAndBoolean) {
  EXPECT_EQ(json_of(gyro(42)),
            R"({"header":{"seq":42,"stamp_ns":-5},"yaw_rate_dps":1.5,"pitch_rate_dps":0,"roll_rate_dps":-2.25,)"
            R"("valid":true})");
}

TEST(DynamicJson, CharArraysAreStringsAndNonFiniteNumbersAreQuoted) {
  msg::Heartbeat hb;
  hb.header().seq(7);
  copy_text(hb.process_name(), "pcm \"a\"");
  hb.pid(-3);
  hb.count(18446744073709551615ull);
  hb.uptime_s(std::nan(""));
  hb.components_fault(1);
  copy_text(hb.first_fault_component(), "az");
  copy_text(hb.first_fault_key(), "e2_non_finite");
  EXPECT_EQ(json_of(hb), R"({"header":{"seq":7,"stamp_ns":0},"process_name":"pcm \"a\"","pid":-3,)"
                         R"("count":18446744073709551615,"uptime_s":"nan","realtime":false,)"
                         R"("components_fault":1,"components_safe":0,"first_fault_component":"az",)"
                         R"("first_fault_key":"e2_non_finite"})");
  msg::Scalar s;
  s.value(-std::numeric_limits<double>::infinity());
  EXPECT_EQ(json_of(s), R"({"header":{"seq":0,"stamp_ns":0},"value":"-inf"})");
  s.value(0.1);
  EXPECT_EQ(json_of(s), R"({"header":{"seq":0,"stamp_ns":0},"value":0.1})");  // shortest exact form
}

// ---- Rate arithmetic ---------------------------------------------------------------------------

TEST(RateMeter, IntervalsRateSpreadAndSequenceGaps) {
  const unsigned char writer[16] = {1};
  RateMeter m(0);
  // Arrivals at 0, 10, 20, 40 ms: intervals 10, 10, 20 ms -> mean 13.333 ms, rate 75 Hz,
  // sample std sqrt(((10-13.33)^2 * 2 + (20-13.33)^2) / 2) = 5.7735 ms. seq 1, 2, 3, 7: 3 lost.
  m.add(0, writer, 16, true, 1);
  m.add(10'000'000, writer, 16, true, 2);
  m.add(20'000'000, writer, 16, true, 3);
  m.add(40'000'000, writer, 16, true, 7);
  const RateSummary w = m.take_window(1'000'000'000);
  EXPECT_EQ(w.received, 4u);
  EXPECT_EQ(w.intervals, 3u);
  EXPECT_NEAR(w.rate_hz, 75.0, 1e-9);
  EXPECT_NEAR(w.interval_min_s, 0.010, 1e-12);
  EXPECT_NEAR(w.interval_max_s, 0.020, 1e-12);
  EXPECT_NEAR(w.interval_std_s, 0.0057735027, 1e-9);
  EXPECT_EQ(w.lost, 3u);
  EXPECT_DOUBLE_EQ(w.seconds, 1.0);

  // Next window: its first interval reaches back to the last sample (40 -> 1040 ms); a writer
  // restarting from seq 1 is a restart, not loss; a repeated seq is a duplicate.
  m.add(1'040'000'000, writer, 16, true, 1);
  m.add(1'050'000'000, writer, 16, true, 2);
  m.add(1'060'000'000, writer, 16, true, 2);
  const RateSummary w2 = m.take_window(2'000'000'000);
  EXPECT_EQ(w2.received, 3u);
  EXPECT_EQ(w2.intervals, 3u);
  EXPECT_NEAR(w2.interval_max_s, 1.0, 1e-12);
  EXPECT_EQ(w2.lost, 0u);
  EXPECT_EQ(w2.restarts, 1u);
  EXPECT_EQ(w2.duplicates, 1u);

  const RateSummary all = m.total(2'000'000'000);
  EXPECT_EQ(all.received, 7u);
  EXPECT_EQ(all.intervals, 6u);
  EXPECT_EQ(all.lost, 3u);
  EXPECT_DOUBLE_EQ(all.seconds, 2.0);
}

TEST(RateMeter, EachWriterHasItsOwnSequence) {
  const unsigned char a[16] = {1}, b[16] = {2};
  RateMeter m(0);
  m.add(0, a, 16, true, 10);
  m.add(1, b, 16, true, 500);
  m.add(2, a, 16, true, 11);
  m.add(3, b, 16, true, 502);
  EXPECT_EQ(m.total(4).lost, 1u);
}

TEST(SequenceTracker, AStaleDuplicateDoesNotMakeTheNextSampleLookLost) {
  // seq 1..10 in order, then an old copy of 5 (a duplicate), then 11: nothing was lost. Had the
  // duplicate moved the writer's position back to 5, 11 would count 6..10 as five lost samples.
  const unsigned char writer[16] = {1};
  SequenceTracker t;
  uint64_t lost = 0, duplicates = 0;
  for (uint64_t seq : {1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 5, 11}) {
    const SequenceTracker::Step s = t.observe(writer, sizeof writer, seq);
    lost += s.lost;
    duplicates += s.duplicate ? 1 : 0;
  }
  EXPECT_EQ(lost, 0u);
  EXPECT_EQ(duplicates, 1u);
  // A real gap after the duplicate is still counted from the newest sample: 11 -> 14 lost 2.
  EXPECT_EQ(t.observe(writer, sizeof writer, 14).lost, 2u);
}

// ---- Against real DDS ----------------------------------------------------------------------------

// A test writer of GyroSample on its own participant, writing from a thread until destroyed.
class GyroWriter {
 public:
  GyroWriter(int domain, const std::string& topic, bool reliable)
      : participant_(domain, "test-writer", "") {
    writer_ = participant_.writer(topic, *find_glue(type_name_of<msg::GyroSample>()), reliable);
  }
  ~GyroWriter() {
    stop_ = true;
    if (thread_.joinable()) thread_.join();
  }
  bool wait_matched(double seconds) {
    return poll_until(
        [&] {
          fdds::PublicationMatchedStatus s;
          writer_->get_publication_matched_status(s);
          return s.current_count > 0;
        },
        monotonic_ns() + static_cast<int64_t>(seconds * 1e9));
  }
  // Writes at `rate_hz` on absolute deadlines; seq counts up from 1 except that the numbers in
  // (skip_after, skip_after + skip] are never written; stops after `count` samples.
  void start(double rate_hz, uint64_t count, uint64_t skip_after = 0, uint64_t skip = 0) {
    thread_ = std::thread([=, this] {
      const auto period = std::chrono::nanoseconds(static_cast<int64_t>(1e9 / rate_hz));
      auto next = std::chrono::steady_clock::now();
      uint64_t seq = 0;
      for (uint64_t i = 0; i < count && !stop_; ++i) {
        ++seq;
        if (skip && seq == skip_after + 1) seq += skip;
        msg::GyroSample g = gyro(seq);
        writer_->write(&g);
        next += period;
        std::this_thread::sleep_until(next);
      }
    });
  }

 private:
  Participant participant_;
  fdds::DataWriter* writer_ = nullptr;
  std::atomic<bool> stop_{false};
  std::thread thread_;
};

TEST(TopicTools, DiscoveryListsATopicWithItsTypeAndWriter) {
  GyroWriter w(180, "test/gyro", false);
  std::optional<TopicInfo> seen;
  // The writer's participant has no reader, so discovery runs its full 3 s (a gondola process
  // would let it stop early); on a loaded machine a second look is allowed before failing.
  for (int attempt = 0; attempt < 3 && !seen; ++attempt) {
    for (const auto& t : discover_topics(180, 3.0))
      if (t.name == "test/gyro") seen = t;
  }
  ASSERT_TRUE(seen) << "test.gyro was not discovered";
  EXPECT_EQ(seen->type, "gondola::msg::GyroSample");
  ASSERT_EQ(seen->writers.size(), 1u);
  EXPECT_EQ(seen->writers[0].participant, "test-writer");
  EXPECT_FALSE(seen->writers[0].reliable);
  EXPECT_TRUE(seen->readers.empty());
}

TEST(TopicTools, EchoPrintsTheFieldsOfAGyroSample) {
  GyroWriter w(181, "test/gyro", false);
  TopicSubscription sub(181, "test/gyro", kDiscoveryS);
  EXPECT_EQ(sub.type_name(), "gondola::msg::GyroSample");
  EXPECT_FALSE(sub.reliable());
  ASSERT_TRUE(w.wait_matched(kDiscoveryS));
  w.start(50.0, 1000);
  TopicSample s;
  ASSERT_TRUE(sub.next(s, kDiscoveryS));
  const auto j = nlohmann::json::parse(s.json);
  EXPECT_EQ(j["header"]["stamp_ns"], -5);
  EXPECT_EQ(j["yaw_rate_dps"], 1.5);
  EXPECT_EQ(j["pitch_rate_dps"], 0.0);
  EXPECT_EQ(j["roll_rate_dps"], -2.25);
  EXPECT_EQ(j["valid"], true);
  EXPECT_TRUE(s.has_seq);
  EXPECT_EQ(j["header"]["seq"].get<uint64_t>(), s.seq);
}

TEST(TopicTools, HzMeasuresA100HzWriterAndCountsADeliberateGap) {
  // Reliable, so the only gap is the one the writer makes: seq 51..60 are never written.
  GyroWriter w(182, "test/gyro", true);
  TopicSubscription sub(182, "test/gyro", kDiscoveryS);
  EXPECT_TRUE(sub.reliable());
  ASSERT_TRUE(w.wait_matched(kDiscoveryS));
  const uint64_t samples = 150;
  w.start(100.0, samples, 50, 10);
  RateMeter meter(monotonic_ns());
  TopicSample s;
  uint64_t last_seq = 0;
  while (last_seq < samples + 10 && sub.next(s, 5.0, false)) {
    meter.add(s.arrival_ns, s.writer.data(), s.writer.size(), s.has_seq, s.seq);
    last_seq = s.seq;
  }
  const RateSummary r = meter.total(monotonic_ns());
  EXPECT_EQ(last_seq, samples + 10);
  EXPECT_EQ(r.received, samples);
  EXPECT_EQ(r.lost, 10u);
  EXPECT_EQ(r.duplicates, 0u);
  // Timing on this shared machine is noisy: only "about 100 Hz".
  EXPECT_GT(r.rate_hz, 50.0);
  EXPECT_LT(r.rate_hz, 200.0);
}

TEST(TopicTools, AMissingTopicNamesTheTopicsSeenNearestFirst) {
  GyroWriter a(183, "plant/gyro", false), b(183, "modes/status", false);
  // Wait until both are visible, so the error has something to list.
  ListeningParticipant probe(183, "probe");
  ASSERT_TRUE(poll_until([&] { return probe.catalog.topics().size() >= 2; }, monotonic_ns() + 10'000'000'000));
  try {
    TopicSubscription sub(183, "plant/gryo", 1.0);
    FAIL() << "expected TopicNotFound";
  } catch (const TopicNotFound& e) {
    ASSERT_GE(e.seen.size(), 2u);
    EXPECT_EQ(e.seen[0], "plant/gyro");
    EXPECT_THAT(e.what(), HasSubstr("no topic plant/gryo on domain 183"));
    EXPECT_THAT(e.what(), HasSubstr("modes/status"));
  }
}

}  // namespace
}  // namespace gondola::dds

// TelemetryPublisher (runtime/dds/telemetry_feed.hpp): flat samples written back with their own
// types, read by `gondola topic echo`'s subscription as JSON: every member where its dotted path
// says, integers, octets, booleans and char arrays included. Real Fast DDS on DDS domain 63.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <chrono>
#include <thread>

#include <nlohmann/json.hpp>

#include "runtime/dds/dynamic_flat.hpp"
#include "runtime/dds/dynamic_json.hpp"
#include "runtime/dds/glue.hpp"
#include "runtime/dds/telemetry_feed.hpp"
#include "runtime/dds/tools.hpp"

namespace gondola::dds {
namespace {

using ::testing::HasSubstr;
constexpr int kDomain = 63;

// Publishes until the subscription has one sample (a best-effort sample written before both
// sides matched is lost), then returns it as JSON.
nlohmann::json round_trip(const TopicLayout& layout, const std::vector<double>& numbers,
                          const std::vector<std::string>& texts) {
  TelemetryPublisher publisher(kDomain, "test-replay");
  publisher.declare(layout);
  TopicSubscription sub(kDomain, layout.topic, 10.0);
  TopicSample s;
  for (int tries = 0; tries < 200; ++tries) {
    publisher.publish(layout.topic, numbers, texts);
    if (sub.next(s, 0.05)) return nlohmann::json::parse(s.json);
  }
  ADD_FAILURE() << "no sample of " << layout.topic << " came back";
  return {};
}

TEST(TelemetryPublisher, SetsEveryMemberByItsPath) {
  const TopicLayout links{"gondola/links",
                          "gondola::msg::TopicCounts",
                          true,
                          {"header.seq", "header.stamp_ns", "direction", "reliable", "samples", "lost"},
                          {"process_name", "topic"}};
  const auto j = round_trip(links, {42, -5e9, 1, 1, 123456789012, 3}, {"pcm", "tlm/az/telemetry"});
  EXPECT_EQ(j["header"]["seq"], 42);
  EXPECT_EQ(j["header"]["stamp_ns"], -5'000'000'000);
  EXPECT_EQ(j["direction"], 1);
  EXPECT_EQ(j["reliable"], true);
  EXPECT_EQ(j["samples"], 123456789012);
  EXPECT_EQ(j["lost"], 3);
  EXPECT_EQ(j["process_name"], "pcm");
  EXPECT_EQ(j["topic"], "tlm/az/telemetry");
}

TEST(TelemetryPublisher, LeavesMembersTheLayoutLacksAtTheirDefaults) {
  const TopicLayout heartbeat{"gondola/heartbeat", "gondola::msg::Heartbeat", false, {"header.seq", "uptime_s"},
                              {"process_name"}};
  const auto j = round_trip(heartbeat, {7, 12.5}, {"a text longer than the 32 chars the array holds"});
  EXPECT_EQ(j["header"]["seq"], 7);
  EXPECT_EQ(j["uptime_s"], 12.5);
  EXPECT_EQ(j["pid"], 0);
  EXPECT_EQ(j["process_name"], "a text longer than the 32 chars ");  // cut at the array's length
}

TEST(TelemetryPublisher, NamesWhatItCannotPublish) {
  TelemetryPublisher publisher(kDomain, "test-replay");
  const auto error = [&](const TopicLayout& layout) {
    try {
      publisher.declare(layout);
    } catch (const std::runtime_error& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  EXPECT_THAT(error({"tlm/x", "gondola::msg::NoSuchType", false, {}, {}}),
              HasSubstr("gondola::msg::NoSuchType, which this build of gondola has no TypeObject for"));
  EXPECT_THAT(error({"gondola/heartbeat", "gondola::msg::Heartbeat", false, {"header.sequence"}, {}}),
              HasSubstr("member header.sequence of the layout is not in gondola::msg::Heartbeat"));
  EXPECT_THAT(error({"gondola/heartbeat", "gondola::msg::Heartbeat", false, {"process_name"}, {}}),
              HasSubstr("a number of the layout but not a number there"));
  EXPECT_THAT(error({"gondola/heartbeat", "gondola::msg::Heartbeat", false, {}, {"pid"}}),
              HasSubstr("not a char array"));
  EXPECT_THAT(error({"gondola/heartbeat", "gondola::msg::Heartbeat", false, {"process_name[40]"}, {}}),
              HasSubstr("beyond the array's 32 elements"));
}

// What a replay publishes is what the feed flattened: every member path of every message type.
TEST(TelemetryPublisher, DeclaresTheFeedsLayoutOfEveryMessageType) {
  register_type_objects();
  TelemetryPublisher publisher(kDomain, "test-replay");
  int declared = 0;
  for (const auto& type_name : glue_type_names()) {
    TopicLayout layout{"test/type" + std::to_string(declared), type_name, false, {}, {}};
    const auto type = dynamic_type_of(type_name);
    ASSERT_TRUE(type) << type_name;
    flat_layout(type, layout.numbers, layout.texts);
    EXPECT_NO_THROW(publisher.declare(layout)) << type_name;
    EXPECT_NO_THROW(publisher.publish(layout.topic, std::vector<double>(layout.numbers.size(), 1.0),
                                      std::vector<std::string>(layout.texts.size(), "x")))
        << type_name;
    ++declared;
  }
  EXPECT_GT(declared, 20);
}

// The replay's writer against the ground's reader: the feed hands back the numbers and texts.
TEST(TelemetryPublisher, TheFeedReadsBackWhatItPublished) {
  TelemetryFeed feed(kDomain, "test-ground", [](const std::string& t) { return t == "gondola/heartbeat"; });
  const TopicLayout heartbeat{"gondola/heartbeat",
                              "gondola::msg::Heartbeat",
                              true,
                              {"header.seq", "header.stamp_ns", "pid", "count", "uptime_s", "realtime",
                               "components_fault", "components_safe"},
                              {"process_name", "first_fault_component", "first_fault_key"}};
  const std::vector<double> numbers = {11, -22, 33, 44, 5.5, 1, 7, 8};
  const std::vector<std::string> texts = {"pcm", "az", "rate_limit"};
  TelemetryPublisher publisher(kDomain, "test-replay");
  publisher.declare(heartbeat);
  bool seen = false;
  for (int tries = 0; tries < 200 && !seen; ++tries) {
    publisher.publish(heartbeat.topic, numbers, texts);
    feed.poll(
        [&](const FlatSample& s) {
          if (seen) return;
          seen = true;
          EXPECT_EQ(s.layout->numbers, heartbeat.numbers);
          EXPECT_EQ(s.layout->texts, heartbeat.texts);
          EXPECT_EQ(s.numbers, numbers);
          EXPECT_EQ(s.texts, texts);
          EXPECT_EQ(s.writer_process, "test-replay");
        },
        0.05);
  }
  EXPECT_TRUE(seen) << "the feed never handed a heartbeat";
}

}  // namespace
}  // namespace gondola::dds

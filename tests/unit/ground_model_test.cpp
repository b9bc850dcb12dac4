// What the ground knows (ground/ground_model.hpp): staleness from a topic's own rhythm, lost
// processes, limit levels with hysteresis, alarms that latch until acknowledged.
#include "ground/ground_model.hpp"

#include <gtest/gtest.h>

namespace gondola::ground {
namespace {

constexpr int64_t kMs = 1'000'000;

struct Feed {
  dds::TopicLayout az{"tlm/az/telemetry", "gondola::msg::AzLoopTelemetry", false, {"header.seq", "rate_error_dps"}, {}};
  dds::TopicLayout heartbeat{"gondola/heartbeat", "gondola::msg::Heartbeat", false, {"pid", "uptime_s"}, {"process_name"}};
  dds::TopicLayout events{"gondola/events", "gondola::msg::Event", true, {"severity", "count"}, {"component_name", "text", "key"}};

  dds::FlatSample az_sample(int64_t t_ns, double error_dps) const {
    return {&az, {0, error_dps}, {}, "acs", t_ns, t_ns};
  }
  dds::FlatSample beat(int64_t t_ns, const std::string& process, long pid) const {
    return {&heartbeat, {static_cast<double>(pid), 1.0}, {process}, process, t_ns, t_ns};
  }
};

std::map<std::string, Limit> rate_limit() {
  Limit l;
  l.channel = "tlm/az/telemetry:rate_error_dps";
  l.yellow_low = -0.1;
  l.yellow_high = 0.1;
  l.red_low = -0.5;
  l.red_high = 0.5;
  l.hysteresis = 0.02;
  return {{l.channel, l}};
}

TEST(GroundModel, ATopicIsStaleAfterThreeOfItsOwnPeriodsAndNeverSoonerThanTheFloor) {
  Feed f;
  GroundModel m;
  for (int i = 0; i < 20; ++i) m.add(f.az_sample(i * 100 * kMs, 0));  // 10 Hz
  const TopicState& t = m.topics().at("tlm/az/telemetry");
  EXPECT_NEAR(t.period_s, 0.1, 1e-9);
  const int64_t last = 19 * 100 * kMs;
  EXPECT_FALSE(m.stale(t, last + 490 * kMs));  // 3 periods is 0.3 s, but the floor is 0.5 s
  EXPECT_TRUE(m.stale(t, last + 510 * kMs));
}

TEST(GroundModel, ASlowTopicIsGivenThreeOfItsPeriods) {
  Feed f;
  GroundModel m;
  for (int i = 0; i < 10; ++i) m.add(f.az_sample(i * 1000 * kMs, 0));  // 1 Hz
  const TopicState& t = m.topics().at("tlm/az/telemetry");
  EXPECT_FALSE(m.stale(t, 9000 * kMs + 2900 * kMs));
  EXPECT_TRUE(m.stale(t, 9000 * kMs + 3100 * kMs));
}

TEST(GroundModel, BurstsOfAHealthTopicSetItsRhythmNotTheSamplesInsideABurst) {
  Feed f;
  GroundModel m;
  for (int burst = 0; burst < 10; ++burst)
    for (int i = 0; i < 5; ++i) m.add(f.az_sample(burst * 1000 * kMs + i * kMs, 0));
  EXPECT_NEAR(m.topics().at("tlm/az/telemetry").period_s, 1.0, 0.01);
}

TEST(GroundModel, EventLikeTopicsNeverGoStale) {
  Feed f;
  GroundModel m;
  m.add({&f.events, {2, 1}, {"modes", "refused", "command_refused"}, "pcm", 0, 0});
  EXPECT_FALSE(m.stale(m.topics().at("gondola/events"), 3600'000 * kMs));
  const auto events = m.take_events();
  ASSERT_EQ(events.size(), 1u);
  EXPECT_EQ(events[0].key, "command_refused");
  EXPECT_EQ(events[0].process, "pcm");
  EXPECT_TRUE(m.take_events().empty());  // each event is handed once
  ASSERT_EQ(m.event_history().size(), 1u);  // and kept for a page opened later
  for (int i = 0; i < 600; ++i) m.add({&f.events, {1, 1}, {"modes", "x", "k"}, "pcm", i, i});
  m.take_events();
  EXPECT_EQ(m.event_history().size(), GroundModel::kEventHistory);
}

TEST(GroundModel, AProcessIsLostWhenItsHeartbeatsStopAndRaisesAnAlarm) {
  Feed f;
  GroundModel m;
  for (int i = 0; i < 8; ++i) m.add(f.beat(i * 250 * kMs, "pcm", 100));
  const int64_t last = 7 * 250 * kMs;
  m.refresh(last + 900 * kMs, 0, {"pcm"});
  EXPECT_FALSE(m.processes().at("pcm").lost);
  m.refresh(last + 1100 * kMs, 0, {"pcm"});
  EXPECT_TRUE(m.processes().at("pcm").lost);
  ASSERT_EQ(m.alarms().size(), 1u);
  EXPECT_EQ(m.alarms()[0].channel, "process:pcm");
  EXPECT_EQ(m.alarms()[0].level, Level::red);
}

TEST(GroundModel, AProcessDiscoveryDroppedIsLostAtOnce) {
  Feed f;
  GroundModel m;
  m.add(f.beat(0, "acs", 7));
  m.refresh(10 * kMs, 0, {});
  EXPECT_TRUE(m.processes().at("acs").lost);
}

TEST(GroundModel, AReplayedProcessIsLiveWhileTheReplayIs) {
  Feed f;
  GroundModel m;
  dds::FlatSample beat = f.beat(0, "pcm", 100);
  beat.writer_process = "gondola replay";
  m.add(beat);
  m.refresh(10 * kMs, 0, {"gondola replay"});
  EXPECT_FALSE(m.processes().at("pcm").lost);
  m.refresh(20 * kMs, 0, {});
  EXPECT_TRUE(m.processes().at("pcm").lost);
}

TEST(GroundModel, ANewPidUnderTheSameNameIsARestart) {
  Feed f;
  GroundModel m;
  m.add(f.beat(0, "pcm", 100));
  m.add(f.beat(250 * kMs, "pcm", 100));
  m.add(f.beat(5000 * kMs, "pcm", 200));
  EXPECT_EQ(m.processes().at("pcm").restarts, 1);
  m.refresh(5010 * kMs, 0, {"pcm"});
  EXPECT_FALSE(m.processes().at("pcm").lost);
}

TEST(GroundModel, AProcessRestartedFasterThanItsHeartbeatsAreMissedStillShowsItsLostIncarnation) {
  Feed f;
  GroundModel m;
  m.add(f.beat(0, "pcm", 100));
  m.refresh(500 * kMs, 0, {"pcm"});
  const uint64_t before = m.changes();
  m.add(f.beat(800 * kMs, "pcm", 200));  // killed and back within 1 s: never missed long enough
  EXPECT_GT(m.changes(), before);
  ASSERT_EQ(m.ended_processes().size(), 1u);
  EXPECT_EQ(m.ended_processes()[0].pid, 100);
  ASSERT_EQ(m.alarms().size(), 1u);
  EXPECT_EQ(m.alarms()[0].channel, "process:pcm");
  const auto status = m.status_json(900 * kMs, 0);
  ASSERT_EQ(status["processes"].size(), 2u);
  EXPECT_EQ(status["processes"][1]["pid"], 100);
  EXPECT_EQ(status["processes"][1]["lost"], true);
  EXPECT_EQ(status["processes"][1]["ended"], true);
  m.add(f.beat(850 * kMs, "pcm", 100));  // the old one's last heartbeat, delivered late
  EXPECT_EQ(m.processes().at("pcm").restarts, 1);
  EXPECT_EQ(m.processes().at("pcm").pid, 200);
  m.refresh(61'000 * kMs, 0, {"pcm"});
  EXPECT_TRUE(m.ended_processes().empty()) << "shown for a minute";
}

TEST(GroundModel, AnAlarmLatchesUntilAcknowledgedEvenAfterTheValueCameBack) {
  Feed f;
  GroundModel m(rate_limit());
  m.add(f.az_sample(0, 0.01));
  EXPECT_TRUE(m.alarms().empty());
  m.add(f.az_sample(100 * kMs, 0.2));
  ASSERT_EQ(m.alarms().size(), 1u);
  EXPECT_EQ(m.alarms()[0].level, Level::yellow);
  m.add(f.az_sample(200 * kMs, 0.0));
  ASSERT_EQ(m.alarms().size(), 1u) << "the value is back, the alarm stays until acknowledged";
  EXPECT_FALSE(m.alarms()[0].active);
  EXPECT_TRUE(m.acknowledge(m.alarms()[0].id));
  EXPECT_TRUE(m.alarms().empty());
  EXPECT_FALSE(m.acknowledge(12345));
}

TEST(GroundModel, AnAcknowledgedAlarmStillActiveStaysUntilItClears) {
  Feed f;
  GroundModel m(rate_limit());
  m.add(f.az_sample(0, 0.2));
  m.acknowledge_all();
  ASSERT_EQ(m.alarms().size(), 1u);
  EXPECT_TRUE(m.alarms()[0].acknowledged);
  m.add(f.az_sample(100 * kMs, 0.7));  // worse: red, to be acknowledged again
  ASSERT_EQ(m.alarms().size(), 1u);
  EXPECT_EQ(m.alarms()[0].level, Level::red);
  EXPECT_FALSE(m.alarms()[0].acknowledged);
  m.acknowledge_all();
  m.add(f.az_sample(200 * kMs, 0.0));
  EXPECT_TRUE(m.alarms().empty());
}

TEST(GroundModel, ALimitedChannelOfAStaleTopicShowsStaleNotItsLastLevel) {
  Feed f;
  GroundModel m(rate_limit());
  m.add(f.az_sample(0, 0.0));
  const auto status = m.status_json(10'000 * kMs, 0);
  ASSERT_EQ(status["channels"].size(), 1u);
  EXPECT_EQ(status["channels"][0]["level"], "stale");
  EXPECT_EQ(status["topics"][0]["stale"], true);
}

TEST(GroundModel, LatestValueByChannelName) {
  Feed f;
  GroundModel m;
  m.add(f.az_sample(0, 0.25));
  double v = 0;
  EXPECT_TRUE(m.latest("tlm/az/telemetry:rate_error_dps", v));
  EXPECT_EQ(v, 0.25);
  EXPECT_FALSE(m.latest("tlm/az/telemetry:no_such_member", v));
  EXPECT_FALSE(m.latest("tlm/none:rate_error_dps", v));
}

}  // namespace
}  // namespace gondola::ground

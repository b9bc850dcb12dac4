// Ports: latest value with its age, "updated" once per new sample, bounded command queues
// that count what they drop, and a cross-thread hand-off that never tears a sample.
#include "runtime/port.hpp"

#include <gtest/gtest.h>

#include <thread>

#include <gondola/msg/header.h>
#include <gondola/msg/modes.h>

#include "runtime/component.hpp"
#include "runtime/harness.hpp"

namespace gondola {
namespace {

class Sink final : public Component {
 public:
  explicit Sink(std::string name) : Component(std::move(name)) {}
  Input<msg::Scalar> level{*this, "level", 10'000'000};  // stale after 10 ms
  QueuedInput<msg::ModeCommand> commands{*this, "commands", 4};

 protected:
  void on_step(const Tick&) override {}
};

Tick at_ms(int64_t ms) {
  Tick t;
  t.time_ns = ms * 1'000'000;
  t.period_ns = 1'000'000;
  return t;
}

msg::Scalar scalar(double v) {
  msg::Scalar s;
  s.value(v);
  return s;
}

TEST(SampledInput, HasNoValueAndIsStaleBeforeTheFirstSample) {
  Sink sink("sink");
  hand::Harness h;
  h.drive(sink.level);
  sink.step(at_ms(0));
  EXPECT_FALSE(sink.level.has_value());
  EXPECT_TRUE(sink.level.stale());
  EXPECT_FALSE(sink.level.updated());
}

TEST(SampledInput, ReadsTheLatestValueWithItsAge) {
  Sink sink("sink");
  hand::Harness h;
  auto& out = h.drive(sink.level);
  h.at(at_ms(3));
  out.write(scalar(1.5));
  h.at(at_ms(4));
  out.write(scalar(2.5));
  sink.step(at_ms(9));
  EXPECT_DOUBLE_EQ(sink.level->value(), 2.5);
  EXPECT_EQ(sink.level.age_ns(), 5'000'000);
  EXPECT_EQ(sink.level->header().seq(), 2u);
  EXPECT_EQ(sink.level->header().stamp_ns(), 4'000'000);
  EXPECT_FALSE(sink.level.stale());
  sink.step(at_ms(15));  // 11 ms old: beyond the 10 ms limit
  EXPECT_TRUE(sink.level.stale());
}

TEST(SampledInput, UpdatedOnlyOnTheStepAfterANewSample) {
  Sink sink("sink");
  hand::Harness h;
  auto& out = h.drive(sink.level);
  h.at(at_ms(1));
  out.write(scalar(1));
  sink.step(at_ms(1));
  EXPECT_TRUE(sink.level.updated());
  sink.step(at_ms(2));
  EXPECT_FALSE(sink.level.updated());
  out.write(scalar(2));
  sink.step(at_ms(3));
  EXPECT_TRUE(sink.level.updated());
}

// A component of the same task: the writer steps every time the reader does, so a late step
// (a slip, the host pausing the machine) ages nothing; only steps without a new sample do.
class Source final : public Component {
 public:
  explicit Source(std::string name) : Component(std::move(name)) {}
  Output<msg::Scalar> out{*this, "out"};
  bool writing = true;

 protected:
  void on_step(const Tick&) override {
    if (writing) out.write(scalar(1.0));
  }
};

TEST(SampledInput, FromTheSameTaskAgesInStepsNotInTime) {
  Source before("before"), after("after");
  Sink fed_forward("fed_forward"), fed_back("fed_back");
  before.out.connect(fed_forward.level, Link::same_task);  // written earlier in the step
  after.out.connect(fed_back.level, Link::same_task);      // written later in the step
  for (int64_t ms : {0, 1, 2, 50}) {                        // 2 -> 50: a 48 ms stall
    before.step(at_ms(ms));
    fed_forward.step(at_ms(ms));
    fed_back.step(at_ms(ms));
    after.step(at_ms(ms));
  }
  EXPECT_EQ(fed_forward.level.age_ns(), 0);
  EXPECT_EQ(fed_back.level.age_ns(), 1'000'000);  // one period, not 48 ms
  EXPECT_FALSE(fed_back.level.stale());
  // A writer that stops writing ages its reader by one period a step, as a late link would.
  after.writing = false;
  for (int64_t ms = 51; ms <= 61; ++ms) {  // last written at 50
    fed_back.step(at_ms(ms));
    after.step(at_ms(ms));
  }
  EXPECT_EQ(fed_back.level.age_ns(), 11'000'000);
  EXPECT_TRUE(fed_back.level.stale());
}

TEST(SampledInput, FromAnotherTaskAgesInTime) {
  Source source("source");
  Sink sink("sink");
  source.out.connect(sink.level, Link::same_thread);
  source.step(at_ms(2));
  sink.step(at_ms(2));
  sink.step(at_ms(14));  // the writer's task did not run since: 12 ms
  EXPECT_EQ(sink.level.age_ns(), 12'000'000);
  EXPECT_TRUE(sink.level.stale());
}

TEST(SampledInput, ADelayedLinkHandsEachSampleOverLateInOrderAndBunched) {
  Source source("source");
  Sink sink("sink");
  source.out.connect(sink.level, Link::same_thread);
  ASSERT_TRUE(sink.level.delay(3'000'000, 0, 1));  // 3 ms late, no jitter
  source.step(at_ms(0));
  sink.step(at_ms(0));
  EXPECT_FALSE(sink.level.has_value());
  sink.step(at_ms(2));
  EXPECT_FALSE(sink.level.has_value());
  sink.step(at_ms(3));
  ASSERT_TRUE(sink.level.updated());
  EXPECT_EQ(sink.level->header().stamp_ns(), 0);
  EXPECT_EQ(sink.level.age_ns(), 0);  // arrived now
  // With jitter, a sample never overtakes the one before it: some arrive together.
  Source jittery_source("jittery_source");
  Sink jittery("jittery");
  jittery_source.out.connect(jittery.level, Link::same_thread);
  ASSERT_TRUE(jittery.level.delay(0, 8'000'000, 42));
  int64_t last_stamp = -1;
  int bunched = 0;
  for (int64_t ms = 0; ms < 200; ++ms) {
    jittery_source.step(at_ms(ms));
    jittery.step(at_ms(ms));
    if (!jittery.level.updated()) continue;
    const int64_t stamp = jittery.level->header().stamp_ns();
    EXPECT_GT(stamp, last_stamp);
    EXPECT_LE(ms * 1'000'000 - stamp, 8'000'000);
    if (last_stamp >= 0 && stamp - last_stamp > 1'000'000) ++bunched;  // samples in between came in the same step
    last_stamp = stamp;
  }
  EXPECT_GT(bunched, 10);
}

// As a link between processes carries each sample its writer wrote, a delayed link hands over the
// newest sample due, even one written between two steps of a slower reader: what a lockstep of
// processes (runtime/dds/lockstep.hpp) reproduces from the samples it receives.
TEST(SampledInput, ADelayedLinkCarriesEverySampleWrittenNotOnlyThoseTheReaderSaw) {
  Source source("source");
  Sink sink("sink");
  source.out.connect(sink.level, Link::same_thread);
  ASSERT_TRUE(sink.level.delay(1'000'000, 0, 1));
  for (int64_t ms = 0; ms <= 5; ++ms) source.step(at_ms(ms));  // written at 0..5 ms
  sink.step(at_ms(5));  // its first step: 4 ms was due at 5, 5 ms is not yet
  ASSERT_TRUE(sink.level.updated());
  EXPECT_EQ(sink.level->header().stamp_ns(), 4'000'000);
  EXPECT_EQ(sink.level.age_ns(), 0);
}

TEST(SampledInput, ASecondDelayReplacesTheFirst) {
  Source source("source");
  Sink sink("sink");
  source.out.connect(sink.level, Link::same_thread);
  ASSERT_TRUE(sink.level.delay(1'000'000, 0, 1));
  ASSERT_TRUE(sink.level.delay(5'000'000, 0, 1));  // a scenario's <delay> over latency_ticks
  source.step(at_ms(0));
  sink.step(at_ms(4));
  EXPECT_FALSE(sink.level.has_value());
  sink.step(at_ms(5));
  EXPECT_TRUE(sink.level.updated());
}

TEST(SampledInput, AnInputFedFromAnotherProcessOnSimulatedTimeTakesOfferedSamplesLate) {
  Sink sink("sink");
  sink.level.mark_connected("DDS topic source.out");
  ASSERT_TRUE(sink.level.delay(2'000'000, 0, 0));
  Stamped<msg::Scalar> sample;
  sample.msg = scalar(7.0);
  sample.msg.header().seq(1);
  sample.msg.header().stamp_ns(1'000'000);
  sink.level.offer_delayed(sample);
  sink.step(at_ms(2));
  EXPECT_FALSE(sink.level.has_value());
  sink.step(at_ms(3));
  ASSERT_TRUE(sink.level.updated());
  EXPECT_DOUBLE_EQ(sink.level->value(), 7.0);
}

TEST(SampledInput, OnlyALinkBetweenTasksCanBeDelayed) {
  Source source("source");
  Sink same_task("same_task"), cross("cross");
  source.out.connect(same_task.level, Link::same_task);
  source.out.connect(cross.level, Link::cross_thread);
  EXPECT_FALSE(same_task.level.delay(1'000'000, 0, 1));
  EXPECT_FALSE(cross.level.delay(1'000'000, 0, 1));  // real time: the link's own latency
  Sink unconnected("unconnected");
  EXPECT_FALSE(unconnected.level.delay(1'000'000, 0, 1));
}

TEST(SampledInput, AcceptsExactlyOneWriter) {
  Sink sink("sink");
  hand::Harness h;
  h.drive(sink.level);
  EXPECT_THROW(h.drive(sink.level), std::logic_error);
}

TEST(QueuedInput, KeepsOrderAndCountsWhatOverflows) {
  Sink sink("sink");
  hand::Harness h;
  auto& out = h.drive(sink.commands);
  msg::ModeCommand c;
  for (uint32_t id = 1; id <= 6; ++id) {
    c.command_id(id);
    out.write(c);
  }
  EXPECT_EQ(sink.commands.dropped(), 2u);  // capacity 4: commands 5 and 6 refused
  EXPECT_EQ(sink.commands.high_water(), 4u);
  msg::ModeCommand got;
  for (uint32_t id = 1; id <= 4; ++id) {
    ASSERT_TRUE(sink.commands.pop(got));
    EXPECT_EQ(got.command_id(), id);
  }
  EXPECT_FALSE(sink.commands.pop(got));
}

TEST(Output, RefusesAnInputOfAnotherType) {
  Sink sink("sink");
  hand::Harness h;
  Output<msg::Scalar> wrong(h, "wrong");
  EXPECT_THROW(wrong.connect(sink.commands, Link::same_thread), std::logic_error);
}

// Two fields written equal; a torn read would see them differ.
TEST(CrossThreadInput, NeverTearsAndNeverGoesBack) {
  Sink sink("sink");
  hand::Harness h;
  Output<msg::Scalar> out(h, "out");
  out.connect(sink.level, Link::cross_thread);
  constexpr int kWrites = 200000;
  std::thread writer([&] {
    for (int i = 1; i <= kWrites; ++i) out.write(scalar(i));
  });
  uint64_t last_seq = 0;
  int reads = 0;
  while (last_seq < kWrites) {
    sink.step(at_ms(0));
    if (!sink.level.has_value()) continue;
    const uint64_t seq = sink.level->header().seq();
    ASSERT_GE(seq, last_seq);
    ASSERT_EQ(static_cast<double>(seq), sink.level->value());  // seq and value written together
    last_seq = seq;
    ++reads;
  }
  writer.join();
  EXPECT_EQ(last_seq, static_cast<uint64_t>(kWrites));
  EXPECT_GT(reads, 0);
}

// The DDS bridge fills an input's channel with the remote writer's own numbering. After that
// process restarts, its first sample carries seq 1 again, possibly the very seq this input saw
// last: it is still a new sample, and a component waiting on updated() must see it.
TEST(CrossProcessInput, ASampleOfARestartedWriterIsAnUpdateEvenWithARepeatedSeq) {
  Sink sink("sink");
  Stamped<msg::Scalar> sample;
  sample.msg.header().seq(1);
  sample.msg.value(1.0);
  sample.arrival_ns = 1'000'000;
  sink.level.channel().write(sample);
  sink.step(at_ms(1));
  EXPECT_TRUE(sink.level.updated());
  sink.step(at_ms(2));
  EXPECT_FALSE(sink.level.updated());
  sample.msg.value(2.0);  // the writer's process restarted: its first write is seq 1 again
  sample.arrival_ns = 3'000'000;
  sink.level.channel().write(sample);
  sink.step(at_ms(3));
  EXPECT_TRUE(sink.level.updated());
  EXPECT_DOUBLE_EQ(sink.level->value(), 2.0);
  sink.step(at_ms(4));
  EXPECT_FALSE(sink.level.updated());
}

}  // namespace
}  // namespace gondola

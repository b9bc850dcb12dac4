// Simulated executor: virtual integer-ns time, the k-th release at round(k·1e9/rate), 13 kHz and
// 120 Hz interleaved exactly, ties in deployment order, and bit-for-bit repeatable.
#include "runtime/sim_executor.hpp"

#include <gtest/gtest.h>

#include <cstring>
#include <vector>

#include "components/signal/signal.hpp"

namespace gondola {
namespace {

struct Step {
  int task;
  int64_t time_ns;
  uint64_t index;
  double dt_s;
};

class Recorder final : public Component {
 public:
  Recorder(std::string name, int id, std::vector<Step>& log) : Component(std::move(name)), id_(id), log_(log) {}

 protected:
  void on_step(const Tick& t) override { log_.push_back({id_, t.time_ns, t.index, t.dt_s}); }

 private:
  int id_;
  std::vector<Step>& log_;
};

TEST(SimulatedExecutor, OneSecondHoldsExactly13000And120StepsInTimeOrder) {
  std::vector<Step> log;
  log.reserve(14000);
  Recorder fast_c("fast", 0, log), frame_c("frame", 1, log);
  Task fast("fast", Rate::parse("13000")), frame("frame", Rate::parse("120"));
  fast.add(fast_c);
  frame.add(frame_c);
  SimulatedExecutor ex;
  ex.add(fast);
  ex.add(frame);
  ex.run_until(1'000'000'000);

  int n_fast = 0, n_frame = 0;
  for (std::size_t i = 0; i < log.size(); ++i) {
    (log[i].task == 0 ? n_fast : n_frame)++;
    if (i > 0) {
      ASSERT_LE(log[i - 1].time_ns, log[i].time_ns) << "step " << i;
    }
    const Rate& r = log[i].task == 0 ? fast.rate() : frame.rate();
    ASSERT_EQ(log[i].time_ns, r.release_ns(log[i].index));
  }
  EXPECT_EQ(n_fast, 13000);
  EXPECT_EQ(n_frame, 120);
  EXPECT_EQ(fast.stats().ticks.load(), 13000u);
  EXPECT_EQ(frame.stats().ticks.load(), 120u);
}

TEST(SimulatedExecutor, TiesRunInDeploymentOrder) {
  // 13000 and 120 Hz releases coincide every 25 ms (gcd 40 Hz): the first-added task goes first.
  std::vector<Step> log;
  Recorder fast_c("fast", 0, log), frame_c("frame", 1, log);
  Task fast("fast", Rate::parse("13000")), frame("frame", Rate::parse("120"));
  fast.add(fast_c);
  frame.add(frame_c);
  SimulatedExecutor ex;
  ex.add(frame);  // frame first this time
  ex.add(fast);
  ex.run_until(100'000'000);
  int ties = 0;
  for (std::size_t i = 1; i < log.size(); ++i) {
    if (log[i].time_ns == log[i - 1].time_ns) {
      ++ties;
      EXPECT_EQ(log[i - 1].task, 1) << "at " << log[i].time_ns;
      EXPECT_EQ(log[i].task, 0);
      EXPECT_EQ(log[i].time_ns % 25'000'000, 0);
    }
  }
  EXPECT_EQ(ties, 4);  // t = 0, 25, 50, 75 ms
}

TEST(SimulatedExecutor, DtIsTheExactTimeSinceTheTasksPreviousStep) {
  std::vector<Step> log;
  Recorder c("c", 0, log);
  Task t("t", Rate::parse("13000"));
  t.add(c);
  SimulatedExecutor ex;
  ex.add(t);
  ex.run_until(1'000'000);
  for (std::size_t i = 1; i < log.size(); ++i)
    EXPECT_DOUBLE_EQ(log[i].dt_s, (log[i].time_ns - log[i - 1].time_ns) * 1e-9);
}

TEST(SimulatedExecutor, AStalledTaskSkipsItsReleasesAndRunsTheLastOneAsTheRealTimeExecutorWouldWhileTheOthersGoOn) {
  // 1 kHz and 100 Hz; the 1 kHz task is held back 5.5 ms at the start of every 20 ms.
  std::vector<Step> log;
  Recorder fast_c("fast", 0, log), slow_c("slow", 1, log);
  Task fast("fast", Rate::parse("1000")), slow("slow", Rate::parse("100"));
  fast.add(fast_c);
  slow.add(slow_c);
  SimulatedExecutor ex;
  ex.add(fast);
  ex.add(slow);
  StallPlan plan;
  plan.every_ns = 20'000'000;
  plan.for_ns = 5'500'000;
  plan.random = false;
  ex.stall(fast, plan);
  ex.run_until(100'000'000);
  std::vector<uint64_t> fast_k;
  int n_slow = 0;
  for (const Step& s : log) {
    if (s.task == 1) ++n_slow;
    if (s.task == 0) fast_k.push_back(s.index);
  }
  EXPECT_EQ(n_slow, 10);  // the other task is not held back
  // In each 20 ms: releases 0..5 fall in the stall, 5 (the last before it ends) runs; 6..19 as usual.
  ASSERT_GE(fast_k.size(), 16u);
  EXPECT_EQ(fast_k[0], 5u);
  EXPECT_EQ(fast_k[1], 6u);
  EXPECT_EQ(fast_k[15], 25u);
  EXPECT_EQ(fast.stats().slips.load(), 5u * 5u);
  EXPECT_EQ(fast.stats().ticks.load(), 100u - 25u);
  EXPECT_EQ(fast.stats().longest_slip.load(), 5u);
  // dt after a stall is the time since the step before it.
  for (std::size_t i = 1; i < log.size(); ++i) {
    if (log[i].task == 0 && log[i].index == 25) {
      EXPECT_NEAR(log[i].dt_s, 0.006, 1e-12);
    }
  }
}

TEST(SimulatedExecutor, RandomStallsAreTheSameOnEveryRun) {
  auto run = [] {
    std::vector<Step> log;
    Recorder c("c", 0, log);
    Task t("t", Rate::parse("13000"));
    t.add(c);
    SimulatedExecutor ex;
    ex.add(t);
    StallPlan plan;
    plan.every_ns = 40'000'000;
    plan.for_ns = 5'000'000;
    plan.seed = 7;
    ex.stall(t, plan);
    ex.run_until(1'000'000'000);
    std::vector<uint64_t> k;
    for (const Step& s : log) k.push_back(s.index);
    return std::make_pair(k, t.stats().slips.load());
  };
  const auto a = run(), b = run();
  EXPECT_EQ(a, b);
  // 25 stalls of 5 ms at 13 kHz: 65 releases each, one of which runs late.
  EXPECT_EQ(a.second, 25u * 64u);
}

TEST(SimulatedExecutor, ContinuesWhereItStopped) {
  std::vector<Step> a_log, b_log;
  Recorder a("a", 0, a_log), b("b", 0, b_log);
  Task ta("a", Rate::parse("120")), tb("b", Rate::parse("120"));
  ta.add(a);
  tb.add(b);
  SimulatedExecutor one, chunked;
  one.add(ta);
  chunked.add(tb);
  one.run_until(2'000'000'000);
  for (int64_t t = 333'333'333; t < 2'000'000'000; t += 333'333'333) chunked.run_until(t);
  chunked.run_until(2'000'000'000);
  ASSERT_EQ(a_log.size(), b_log.size());
  for (std::size_t i = 0; i < a_log.size(); ++i) EXPECT_EQ(a_log[i].time_ns, b_log[i].time_ns);
}

// The filter's output sequence, bit for bit, from a noisy source at 13 kHz into a 120 Hz filter.
std::vector<double> run_chain(uint64_t seed) {
  signal::SineSource src("src");
  signal::LowPassFilter filter("filter");
  Reason r{};
  src.set_parameter("noise", 0.3, SetOrigin::deployment, r);
  src.set_parameter("seed", static_cast<double>(seed), SetOrigin::deployment, r);
  src.out.connect(filter.in, Link::same_thread);
  std::vector<double> out;
  class Tap final : public Component {
   public:
    Tap(signal::LowPassFilter& f, std::vector<double>& out) : Component("tap"), out_(out) { f.out.connect(in, Link::same_thread); }
    Input<msg::Scalar> in{*this, "in", INT64_MAX};

   protected:
    void on_step(const Tick&) override {
      if (in.updated()) out_.push_back(in->value());
    }

   private:
    std::vector<double>& out_;
  } tap(filter, out);
  src.start();
  filter.start();
  tap.start();
  Task fast("fast", Rate::parse("13000")), frame("frame", Rate::parse("120"));
  fast.add(src);
  frame.add(filter);
  frame.add(tap);
  SimulatedExecutor ex;
  ex.add(fast);
  ex.add(frame);
  ex.run_until(3'000'000'000);
  return out;
}

TEST(SimulatedExecutor, TwoRunsAreIdenticalBitForBit) {
  const auto a = run_chain(7), b = run_chain(7), c = run_chain(8);
  ASSERT_EQ(a.size(), 360u);
  ASSERT_EQ(a.size(), b.size());
  EXPECT_EQ(std::memcmp(a.data(), b.data(), a.size() * sizeof(double)), 0);
  EXPECT_NE(std::memcmp(a.data(), c.data(), a.size() * sizeof(double)), 0);  // the seed matters
}

}  // namespace
}  // namespace gondola

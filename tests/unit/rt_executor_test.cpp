// Real-time executor: a 13 kHz task runs for a short while against the wall clock. Timing on this
// shared VM is not asserted (bench/ measures it); what must hold is that the statistics are
// self-consistent and every step saw a release time and index that agree.
#include "runtime/rt_executor.hpp"

#include <gtest/gtest.h>

#include <atomic>
#include <chrono>
#include <thread>
#include <vector>

namespace gondola {
namespace {

class TickChecker final : public Component {
 public:
  explicit TickChecker(const Rate& rate) : Component("checker"), rate_(rate) {}
  std::atomic<uint64_t> steps{0}, bad_time{0}, non_increasing{0}, last_index{0};
  std::atomic<uint64_t> skipped{0};

 protected:
  void on_step(const Tick& t) override {
    if (t.time_ns != rate_.release_ns(t.index)) ++bad_time;
    if (steps > 0 && t.index <= last_index) ++non_increasing;
    // Releases before the first step count too: a thread that starts late (a loaded machine, the
    // VM paused) skips release 0 and counts it as a slip.
    skipped += t.index - (steps > 0 ? last_index + 1 : 0);
    last_index = t.index;
    ++steps;
  }

 private:
  Rate rate_;
};

TEST(RealtimeExecutor, StatisticsAreSelfConsistent) {
  Task task("fast", Rate::parse("13000"), TaskOptions{80, -1});
  TickChecker checker(task.rate());
  checker.start();
  task.add(checker);
  RealtimeExecutor ex;
  ex.add(task);
  ex.start();
  std::this_thread::sleep_for(std::chrono::milliseconds(300));
  ex.stop();

  const TaskStats& s = task.stats();
  EXPECT_GT(s.ticks.load(), 0u);
  EXPECT_EQ(s.ticks.load(), checker.steps.load());
  EXPECT_EQ(checker.bad_time.load(), 0u);
  EXPECT_EQ(checker.non_increasing.load(), 0u);
  // Every release up to the last one either ran or was counted as a slip.
  EXPECT_EQ(s.ticks.load() + s.slips.load(), checker.last_index.load() + 1);
  EXPECT_EQ(checker.skipped.load(), s.slips.load());
  EXPECT_EQ(s.lateness_ns.count(), s.ticks.load());
  EXPECT_EQ(s.exec_ns.count(), s.ticks.load());
  EXPECT_LE(s.lateness_ns.quantile(0.5), s.lateness_ns.quantile(0.99));
  EXPECT_LE(s.lateness_ns.quantile(0.99), s.lateness_ns.max());
  EXPECT_LE(s.exec_ns.quantile(0.999), s.exec_ns.max());
  // realtime() is true only when the task got SCHED_FIFO (root here; elsewhere it warns instead).
  EXPECT_EQ(ex.realtime(), s.realtime.load() && ex.realtime_warning().empty());
}

TEST(RealtimeExecutor, NormalSchedulingReportsNotRealtime) {
  Task task("plain", Rate::parse("1000"), TaskOptions{0, -1});
  TickChecker checker(task.rate());
  checker.start();
  task.add(checker);
  RealtimeExecutor ex;
  ex.add(task);
  ex.start();
  std::this_thread::sleep_for(std::chrono::milliseconds(50));
  ex.stop();
  EXPECT_FALSE(ex.realtime());
  EXPECT_FALSE(ex.realtime_warning().empty());
  EXPECT_GT(checker.steps.load(), 0u);
}

TEST(RealtimeExecutor, TwoTasksRunOnTheirOwnThreadsAndStopCleanly) {
  Task a("a", Rate::parse("13000"), TaskOptions{70, -1}), b("b", Rate::parse("120"), TaskOptions{60, -1});
  TickChecker ca(a.rate()), cb(b.rate());
  ca.start();
  cb.start();
  a.add(ca);
  b.add(cb);
  RealtimeExecutor ex;
  ex.add(a);
  ex.add(b);
  ex.start();
  std::this_thread::sleep_for(std::chrono::milliseconds(200));
  ex.stop();
  ex.stop();  // idempotent
  EXPECT_GT(ca.steps.load(), cb.steps.load());
  EXPECT_GT(cb.steps.load(), 0u);
  EXPECT_EQ(ca.bad_time.load() + cb.bad_time.load(), 0u);
}

}  // namespace
}  // namespace gondola

// Events: a repeating event is recorded at most once per throttle interval, each record carrying
// the number of occurrences since the previous one, so the counts of the records add up to the
// total even when the records' queue was full for a while (its drainer stalled).
#include "runtime/events.hpp"

#include <gtest/gtest.h>

#include <string>

namespace gondola {
namespace {

TEST(EventLog, RecordsOncePerThrottleIntervalWithTheCountSinceThePreviousRecord) {
  const std::string owner = "wheel";  // the log keeps a reference to its owner's name
  int64_t now_ns = 0;
  EventLog log(owner, now_ns);
  const EventLog::Id id = log.declare("saturated", Severity::warning, 1'000'000'000);
  for (int i = 0; i < 5; ++i, now_ns += 100'000'000) log.raise(id, "n %d", i);  // 0.0 .. 0.4 s
  EventRecord r;
  ASSERT_TRUE(log.records().pop(r));
  EXPECT_EQ(r.count, 1u);
  EXPECT_FALSE(log.records().pop(r));  // the next four fell inside the 1 s throttle
  now_ns = 1'000'000'000;
  log.raise(id, "n %d", 5);
  ASSERT_TRUE(log.records().pop(r));
  EXPECT_EQ(r.count, 5u);  // the four throttled ones and this one
  EXPECT_STREQ(r.text.data(), "n 5");
  EXPECT_EQ(log.total(id), 6u);
}

TEST(EventLog, AFullRecordQueueCarriesTheCountToTheNextRecord) {
  const std::string owner = "wheel";  // the log keeps a reference to its owner's name
  int64_t now_ns = 0;
  EventLog log(owner, now_ns);
  const EventLog::Id id = log.declare("saturated", Severity::warning, 0);  // unthrottled
  const std::size_t capacity = log.records().capacity();
  for (std::size_t i = 0; i < capacity + 10; ++i, ++now_ns) log.raise(id, "x");
  EventRecord r;
  uint64_t recorded = 0;
  while (log.records().pop(r)) recorded += r.count;
  EXPECT_EQ(recorded, capacity);
  log.raise(id, "x");
  ASSERT_TRUE(log.records().pop(r));
  EXPECT_EQ(r.count, 11u);  // the 10 the full queue refused, and this one
  EXPECT_EQ(recorded + r.count, log.total(id));
}

}  // namespace
}  // namespace gondola

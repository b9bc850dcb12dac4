// Rate: the k-th release at round(k * 1e9 / rate), exactly, for integer and decimal rates.
#include "runtime/rate.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace gondola {
namespace {

TEST(Rate, ReleaseTimesAreRoundedExactFractions) {
  const Rate r = Rate::parse("13000");
  EXPECT_EQ(r.release_ns(0), 0);
  EXPECT_EQ(r.release_ns(1), 76923);   // 76923.07...
  EXPECT_EQ(r.release_ns(2), 153846);  // 153846.15...
  EXPECT_EQ(r.release_ns(6), 461538);  // 461538.46...
  EXPECT_EQ(r.release_ns(7), 538462);  // 538461.53... rounds up
  EXPECT_EQ(r.release_ns(13000), 1'000'000'000);
  // A day of releases: still exact, no drift.
  EXPECT_EQ(r.release_ns(13000ULL * 86400), 86400LL * 1'000'000'000);
}

TEST(Rate, DecimalRateIsExact) {
  const Rate r = Rate::parse("119.1");
  EXPECT_DOUBLE_EQ(r.hz(), 119.1);
  EXPECT_EQ(r.release_ns(1191), 10'000'000'000);  // 1191 releases in exactly 10 s
  EXPECT_EQ(r.release_ns(1), static_cast<int64_t>(std::llround(1e9 / 119.1)));
}

TEST(Rate, LastReleaseAtOrBeforeInvertsReleaseTimes) {
  const Rate r = Rate::parse("13000");
  for (uint64_t k : {0ULL, 1ULL, 2ULL, 7ULL, 12999ULL, 13000ULL, 99999ULL}) {
    EXPECT_EQ(r.last_release_at_or_before(r.release_ns(k)), k);
    if (k > 0) {
      EXPECT_EQ(r.last_release_at_or_before(r.release_ns(k) - 1), k - 1);
    }
  }
}

// A link latency of n writer periods (latency_ticks) must never be longer than the time to the
// writer's n-th next release, which rounding to the ns makes one ns shorter or longer.
TEST(Rate, TheShortestSpanOfNPeriodsIsNeverLongerThanAnyActualOne) {
  for (const char* hz : {"120", "13000", "119.1", "7"}) {
    const Rate r = Rate::parse(hz);
    for (uint64_t n : {1u, 2u, 108u}) {
      const int64_t span = r.shortest_span_ns(n);
      bool reached = false;
      for (uint64_t k = 0; k < 5000; ++k) {
        const int64_t actual = r.release_ns(k + n) - r.release_ns(k);
        EXPECT_LE(span, actual) << hz << " Hz, n " << n << ", k " << k;
        reached = reached || actual == span;
      }
      EXPECT_TRUE(reached) << hz << " Hz, n " << n;  // and it is the shortest, not just short
    }
  }
  EXPECT_EQ(Rate::parse("120").shortest_span_ns(1), 8'333'333);
  EXPECT_EQ(Rate::parse("13000").shortest_span_ns(1), 76'923);
}

TEST(Rate, RejectsWhatIsNotAPositiveNumber) {
  for (const char* bad : {"", "0", "0.0", "-5", "12a", "1.2.3", "abc", "."}) {
    EXPECT_THROW(Rate::parse(bad), std::invalid_argument) << bad;
  }
  try {
    Rate::parse("12a");
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("'12a'"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace gondola

// Time scales (sky/time_scales.hpp): UTC -> TAI -> TT with ERFA's leap seconds, UT1 = UTC + DUT1,
// Unix seconds and ISO 8601 text.
#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>

#include "sky/iso8601.hpp"
#include "sky/time_scales.hpp"

namespace gondola::sky {
namespace {

constexpr double kDay = 86400.0;
double seconds_between(const TwoPartJd& later, const TwoPartJd& earlier) {
  return ((later.day - earlier.day) + (later.fraction - earlier.fraction)) * kDay;
}

// 2015-01-02T00:00:00Z: TAI-UTC was 35 s (from 2012-07-01 to 2015-06-30, IERS Bulletin C).
constexpr double kJan2_2015_unix = 1420156800.0;

TEST(SkyTime, UtcToTaiToTtCarriesTheLeapSecondsOfTheDate) {
  TimeScales t;
  ASSERT_EQ(time_scales_from_unix(kJan2_2015_unix, 0.0, t), TimeError::none);
  EXPECT_DOUBLE_EQ(t.utc.jd(), 2457024.5);  // the Julian Date of 2015-01-02 0h
  EXPECT_NEAR(seconds_between(t.tai, t.utc), 35.0, 1e-6);
  EXPECT_NEAR(seconds_between(t.tt, t.tai), 32.184, 1e-6);  // TT = TAI + 32.184 s by definition
  EXPECT_NEAR(seconds_between(t.ut1, t.utc), 0.0, 1e-6);    // UT1-UTC defaults to 0
  EXPECT_FALSE(t.leap_seconds_dubious);

  TimeScales after;  // the leap second at the end of 2015-06-30 made it 36 s
  ASSERT_EQ(time_scales_from_civil({2015, 7, 1, 0, 0, 0.0}, 0.0, after), TimeError::none);
  EXPECT_NEAR(seconds_between(after.tai, after.utc), 36.0, 1e-6);
}

TEST(SkyTime, Ut1MinusUtcShiftsOnlyUt1) {
  TimeScales t;
  ASSERT_EQ(time_scales_from_unix(kJan2_2015_unix, -0.47, t), TimeError::none);
  EXPECT_NEAR(seconds_between(t.ut1, t.utc), -0.47, 1e-6);
  EXPECT_NEAR(seconds_between(t.tai, t.utc), 35.0, 1e-6);
  EXPECT_EQ(time_scales_from_unix(kJan2_2015_unix, 0.95, t), TimeError::bad_ut1_minus_utc);
}

TEST(SkyTime, UnixSecondsRoundTripToTheMicrosecond) {
  for (double unix_s : {0.0, 1e9 + 0.25, kJan2_2015_unix + 12345.678, 1700000000.5}) {
    TimeScales t;
    ASSERT_EQ(time_scales_from_unix(unix_s, 0.0, t), TimeError::none);
    EXPECT_NEAR(unix_seconds_of(t), unix_s, 1e-6) << unix_s;
  }
}

TEST(SkyTime, ElapsedTimeIsCountedInSiSecondsAcrossALeapSecond) {
  // 2015-06-30 ended with 23:59:60. Two SI seconds after 23:59:59 it is 00:00:00, not 00:00:01.
  TimeScales start, later;
  ASSERT_EQ(time_scales_from_civil({2015, 6, 30, 23, 59, 59.0}, 0.0, start), TimeError::none);
  ASSERT_EQ(time_scales_after(start, 2.0, later), TimeError::none);
  const CivilUtc c = civil_of(later, 3);
  EXPECT_EQ(c.month, 7);
  EXPECT_EQ(c.day, 1);
  EXPECT_EQ(c.hour, 0);
  EXPECT_NEAR(c.second, 0.0, 1e-3);
  EXPECT_NEAR(unix_seconds_of(later) - unix_seconds_of(start), 1.0, 1e-6);

  TimeScales inside;  // during the leap second: civil 60.5, Unix holds at midnight
  ASSERT_EQ(time_scales_after(start, 1.5, inside), TimeError::none);
  EXPECT_NEAR(civil_of(inside, 3).second, 60.5, 1e-3);
  EXPECT_NEAR(unix_seconds_of(inside), unix_seconds_of(later), 1e-6);
}

TEST(SkyTime, SecondSixtyOnlyOnALeapSecondDay) {
  TimeScales t;
  EXPECT_EQ(time_scales_from_civil({2015, 6, 30, 23, 59, 60.2}, 0.0, t), TimeError::none);
  EXPECT_EQ(time_scales_from_civil({2015, 1, 2, 23, 59, 60.2}, 0.0, t), TimeError::not_a_leap_second);
  EXPECT_EQ(time_scales_from_civil({2015, 2, 30, 0, 0, 0.0}, 0.0, t), TimeError::bad_date);
  EXPECT_EQ(time_scales_from_civil({2015, 2, 3, 24, 0, 0.0}, 0.0, t), TimeError::bad_time);
  EXPECT_EQ(time_scales_from_unix(NAN, 0.0, t), TimeError::not_finite);
}

TEST(SkyTime, FarFutureDatesAreFlaggedDubious) {
  // ERFA cannot know leap seconds announced after its release: five years on, it says so.
  TimeScales t;
  ASSERT_EQ(time_scales_from_civil({2040, 1, 1, 0, 0, 0.0}, 0.0, t), TimeError::none);
  EXPECT_TRUE(t.leap_seconds_dubious);
}

TEST(SkyIso8601, ParsesTheFormWithFractionalSeconds) {
  const CivilUtc c = parse_iso8601_utc("2015-01-02T03:04:05.25Z");
  EXPECT_EQ(c.year, 2015);
  EXPECT_EQ(c.month, 1);
  EXPECT_EQ(c.day, 2);
  EXPECT_EQ(c.hour, 3);
  EXPECT_EQ(c.minute, 4);
  EXPECT_DOUBLE_EQ(c.second, 5.25);
  EXPECT_EQ(format_iso8601_utc(c, 3), "2015-01-02T03:04:05.250Z");
  EXPECT_EQ(format_iso8601_utc(parse_iso8601_utc("2015-01-02T00:00:00Z"), 0), "2015-01-02T00:00:00Z");
}

// Found by tests/fuzz/iso8601_fuzz (its input is kept in tests/fuzz/crashes/): a fraction of a
// hundred nines summed to a whole second, so ":60.999…95Z" read as 61 s, which formats as no time.
TEST(SkyIso8601, DigitsPastTheNanosecondAreDroppedAndNeverCarryIntoTheNextSecond) {
  const std::string nines(100, '9');
  const CivilUtc leap = parse_iso8601_utc("2016-12-31T23:59:60." + nines + "5Z");
  EXPECT_LT(leap.second, 61.0);
  EXPECT_NEAR(leap.second, 60.999999999, 1e-12);
  EXPECT_EQ(format_iso8601_utc(leap, 9), "2016-12-31T23:59:60.999999999Z");
  EXPECT_NEAR(parse_iso8601_utc("2015-01-02T03:04:05.1234567891234Z").second, 5.123456789, 1e-12);
}

TEST(SkyIso8601, ErrorsQuoteTheTextAndTheExpectedForm) {
  for (const char* bad : {"2015-01-02 00:00:00Z", "2015-01-02T00:00:00", "2015-13-02T00:00:00Z", "2015-1-2T0:0:0Z",
                          "2015-01-02T25:00:00Z", "2015-01-02T00:00:00.Z", "2015-01-02T00:00:00Zjunk", "yesterday"}) {
    try {
      parse_iso8601_utc(bad);
      ADD_FAILURE() << "accepted " << bad;
    } catch (const std::invalid_argument& e) {
      const std::string what = e.what();
      EXPECT_NE(what.find(bad), std::string::npos) << what;
      EXPECT_NE(what.find("2015-01-02T00:00:00Z"), std::string::npos) << what;
    }
  }
}

}  // namespace
}  // namespace gondola::sky

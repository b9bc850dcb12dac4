// The timing reference reads cyclictest's histogram output (-q -h N) into the same quantiles
// the timing probe reports, so the two can stand side by side.
#include <gtest/gtest.h>

#include <string>

#include "runtime/process/timing_reference.hpp"

namespace gondola::process {
namespace {

// 1000 samples: 900 at 3 us, 95 at 10 us, 4 at 40 us, 1 overflow (as cyclictest prints them).
const char* kOutput =
    "# /dev/cpu_dma_latency set to 0us\n"
    "# Histogram\n"
    "000000 000000\n000001 000000\n000002 000000\n000003 000900\n"
    "000010 000095\n000040 000004\n000041 000000\n"
    "# Total: 000001000\n"
    "# Min Latencies: 00003\n"
    "# Avg Latencies: 00004\n"
    "# Max Latencies: 02600\n"
    "# Histogram Overflows: 00001\n"
    "# Histogram Overflow at cycle number:\n"
    "# Thread 0: 00517\n";

TEST(CyclictestHistogram, QuantilesComeFromTheBucketsAndOverflowsLieBeyond) {
  const nlohmann::json j = parse_cyclictest_histogram(kOutput);
  ASSERT_TRUE(j.is_object());
  EXPECT_EQ(j["samples"], 1000);
  EXPECT_EQ(j["overflows"], 1);
  EXPECT_EQ(j["avg_us"], 4.0);
  EXPECT_EQ(j["max_us"], 2600.0);
  EXPECT_EQ(j["p50_us"], 3);
  EXPECT_EQ(j["p99_us"], 10);    // 995 samples at or below 10 us
  EXPECT_EQ(j["p999_us"], 40);   // 999 at or below 40 us
}

TEST(CyclictestHistogram, AQuantileAmongTheOverflowsIsUnknownNotTheLastBucket) {
  const std::string text = std::string("000005 000010\n# Total: 000020\n# Avg Latencies: 00900\n") +
                           "# Max Latencies: 05000\n# Histogram Overflows: 00010\n";
  const nlohmann::json j = parse_cyclictest_histogram(text);
  ASSERT_TRUE(j.is_object());
  EXPECT_EQ(j["p50_us"], 5);
  EXPECT_TRUE(j["p99_us"].is_null());
}

TEST(CyclictestHistogram, TextThatIsNotItsOutputGivesNull) {
  EXPECT_TRUE(parse_cyclictest_histogram("").is_null());
  EXPECT_TRUE(parse_cyclictest_histogram("cyclictest: command not found\n").is_null());
  EXPECT_TRUE(parse_cyclictest_histogram("T: 0 ( 1234) P:80 I:77 C: 129870 Min: 1 Act: 3 Avg: 4 Max: 123\n").is_null());
}

}  // namespace
}  // namespace gondola::process

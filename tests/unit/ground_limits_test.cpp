// Limits per channel (ground/limits.hpp): levels with hysteresis, and the limits file's errors.
#include "ground/limits.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>

namespace gondola::ground {
namespace {

Limit band() {
  Limit l;
  l.channel = "tlm/az/telemetry:rate_error_dps";
  l.yellow_high = 1.0;
  l.red_high = 2.0;
  l.yellow_low = -1.0;
  l.red_low = -2.0;
  l.hysteresis = 0.1;
  return l;
}

TEST(GroundLimits, LevelsRiseAtTheBoundAndFallOnlyHysteresisInside) {
  const Limit l = band();
  EXPECT_EQ(l.level(0.5, Level::ok), Level::ok);
  EXPECT_EQ(l.level(1.01, Level::ok), Level::yellow);
  EXPECT_EQ(l.level(0.95, Level::yellow), Level::yellow) << "inside by less than the hysteresis";
  EXPECT_EQ(l.level(0.85, Level::yellow), Level::ok);
  EXPECT_EQ(l.level(2.5, Level::ok), Level::red);
  EXPECT_EQ(l.level(1.95, Level::red), Level::red);
  EXPECT_EQ(l.level(1.5, Level::red), Level::yellow);
  EXPECT_EQ(l.level(-1.5, Level::ok), Level::yellow);
  EXPECT_EQ(l.level(-2.5, Level::ok), Level::red);
}

TEST(GroundLimits, ANonFiniteValueIsRed) {
  EXPECT_EQ(band().level(std::nan(""), Level::ok), Level::red);
  EXPECT_EQ(band().level(INFINITY, Level::ok), Level::red);
}

class LimitsFile : public ::testing::Test {
 protected:
  std::string write(const std::string& text) {
    const auto path = std::filesystem::temp_directory_path() / ("gondola_limits_" + std::to_string(::getpid()) + ".xml");
    std::ofstream(path) << text;
    paths_.push_back(path);
    return path.string();
  }
  void TearDown() override {
    for (const auto& p : paths_) std::filesystem::remove(p);
  }
  std::string error_of(const std::string& text) {
    try {
      read_limits(write(text));
    } catch (const std::runtime_error& e) {
      return e.what();
    }
    return "";
  }
  std::vector<std::filesystem::path> paths_;
};

TEST_F(LimitsFile, TheShippedFileReads) {
  const auto limits = read_limits(GONDOLA_SOURCE_DIR "/deploy/limits.xml");
  ASSERT_TRUE(limits.count("tlm/az/telemetry:rate_error_dps"));
  EXPECT_EQ(limits.at("tlm/az/telemetry:rate_error_dps").unit, "deg/s");
}

TEST_F(LimitsFile, ErrorsNameTheLineAndWhatWouldBeRight) {
  EXPECT_NE(error_of("<limits><limit channel=\"a:b\" yellow_high=\"x\"/></limits>").find("yellow_high=\"x\" is not a finite number"),
            std::string::npos);
  EXPECT_NE(error_of("<limits>\n<limit channel=\"a:b\" yelow_high=\"1\"/></limits>").find(":2: unknown attribute yelow_high"),
            std::string::npos);
  EXPECT_NE(error_of("<limits><limit channel=\"nocolon\" red_high=\"1\"/></limits>").find("topic:member"), std::string::npos);
  EXPECT_NE(error_of("<limits><limit channel=\"a:b\"/></limits>").find("has no bound"), std::string::npos);
  EXPECT_NE(error_of("<limits><limit channel=\"a:b\" yellow_high=\"3\" red_high=\"2\"/></limits>").find("outside its red band"),
            std::string::npos);
  EXPECT_NE(error_of("<limits><limit channel=\"a:b\" red_high=\"2\"/><limit channel=\"a:b\" red_high=\"3\"/></limits>")
                .find("has a limit already"),
            std::string::npos);
  EXPECT_NE(error_of("<limitz/>").find("root element must be <limits>"), std::string::npos);
  EXPECT_NE(error_of("<limits>").find("cannot read the limits file"), std::string::npos);
}

}  // namespace
}  // namespace gondola::ground

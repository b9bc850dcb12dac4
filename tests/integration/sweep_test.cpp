// gondola sweep as a control engineer runs it: every combination of the values one case, each
// case a `gondola run` of its own; the table holds each case's values and results; and a sweep
// that cannot run is refused before any case starts, naming what was wrong.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>

#include "tests/command_line.hpp"

namespace {

namespace fs = std::filesystem;
using ::testing::HasSubstr;

const std::string kSource = GONDOLA_SOURCE_DIR;
const std::string kGondola = GONDOLA_BIN;

gondola::testing::CommandResult gondola(const std::string& args) {
  return gondola::testing::run_command("cd " + kSource + " && " + kGondola + " " + args);
}

fs::path scratch(const std::string& name) {
  const fs::path p = fs::temp_directory_path() / ("gondola-sweep-test-" + name + "-" + std::to_string(::getpid()));
  fs::remove_all(p);
  return p;
}

TEST(Sweep, RunsEveryCombinationAndTabulatesEachCaseWithItsValues) {
  const fs::path out = scratch("grid");
  const auto r = gondola("sweep sine-scan-short --duration 40 --param plant.gondola_inertia_kgm2=4000,6000 "
                         "--param plant.wind_torque_rms_nm=0,2 --out " + out.string());
  ASSERT_EQ(r.status, 0) << r.out;
  std::ifstream in(out / "sweep.json");
  ASSERT_TRUE(in) << r.out;
  const auto cases = nlohmann::json::parse(in);
  ASSERT_EQ(cases.size(), 4u);
  // In order, the last axis fastest; each case ran its own values (its scenario says so).
  const char* inertia[] = {"4000", "4000", "6000", "6000"};
  const char* wind[] = {"0", "2", "0", "2"};
  for (size_t i = 0; i < 4; ++i) {
    const auto& c = cases[i];
    EXPECT_EQ(c["values"]["plant.gondola_inertia_kgm2"], inertia[i]);
    EXPECT_EQ(c["values"]["plant.wind_torque_rms_nm"], wind[i]);
    EXPECT_EQ(c["exit"], "exit 0");
    const fs::path dir = c["dir"].get<std::string>();
    std::ifstream report(dir / "report.json");
    ASSERT_TRUE(report);
    EXPECT_EQ(nlohmann::json::parse(report)["scenario"]["file"], (dir / "scenario.xml").string());
    std::ifstream scenario(dir / "scenario.xml");
    const std::string text((std::istreambuf_iterator<char>(scenario)), std::istreambuf_iterator<char>());
    EXPECT_THAT(text, HasSubstr(std::string("name=\"gondola_inertia_kgm2\" value=\"") + inertia[i] + "\""));
    EXPECT_THAT(text, HasSubstr(std::string("name=\"wind_torque_rms_nm\" value=\"") + wind[i] + "\""));
    EXPECT_TRUE(c["pointing_az_err_rms_arcmin"].is_number());
  }
  // Different plants, different results: the cases are not copies of one run.
  EXPECT_NE(cases[0]["rate_err_rms_dps"], cases[2]["rate_err_rms_dps"]);
  EXPECT_TRUE(fs::is_regular_file(out / "sweep.png"));
  EXPECT_TRUE(fs::is_regular_file(out / "sweep.md"));
  EXPECT_THAT(r.out, HasSubstr("| 4 | 6000 | 2 |"));
  fs::remove_all(out);
}

TEST(Sweep, ASweepThatCannotRunIsRefusedBeforeAnyCaseStarts) {
  const fs::path out = scratch("refused");
  struct Bad {
    std::string args, message;
  } bad[] = {
      {"--param plant.gondola_inertia_kgm2", "expected COMPONENT.PARAMETER=V1,V2,..."},
      {"--param plant.gondola_inertia_kgm2=3000,,7000", "an empty value"},
      {"--param plant.el_initial_deg=30,50", "sets it already"},
      {"--param plant.gondola_inertia_kgm2=3000,1e9", "gondola_inertia_kgm2"},
      {"--param plant.no_such_parameter=1", "no_such_parameter"},
      {"", "expected at least one --param"},
  };
  for (const Bad& b : bad) {
    const auto r = gondola("sweep sine-scan " + b.args + " --out " + out.string());
    EXPECT_EQ(r.status, 2) << b.args << ": " << r.out;
    EXPECT_THAT(r.out, HasSubstr(b.message)) << b.args;
    EXPECT_FALSE(fs::exists(out)) << b.args << ": it left files behind";
  }
  fs::remove_all(out);
}

}  // namespace

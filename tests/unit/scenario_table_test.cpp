// The table of broken scenario files (tests/data/broken-scenarios/*.xml): each is refused through
// the path `gondola run DEPLOY --scenario FILE` takes (load, then check against deploy/sim.xml),
// with exactly the one problem its first line names, file and line included.
#include <gtest/gtest.h>

#include <filesystem>
#include <string>

#include "runtime/process/deployment_check.hpp"
#include "runtime/registry.hpp"
#include "sim/closed_loop/scenario_file.hpp"
#include "tests/expectation_table.hpp"

namespace {

namespace fs = std::filesystem;
using namespace gondola;
const fs::path kSource = GONDOLA_SOURCE_DIR;
const fs::path kData = kSource / "tests" / "data";

std::string problems_of(const fs::path& file) {
  const DeploymentSpec sim = process::load_checked_deployment((kSource / "deploy" / "sim.xml").string(), all_components());
  try {
    closed_loop::check_scenario(closed_loop::load_scenario(file.string()), sim, all_components());
  } catch (const DeploymentError& e) {
    return gondola::testing::replace_all(e.what(), kData.string() + "/", "");
  }
  return "(no error)";
}

std::vector<std::string> broken_cases() { return gondola::testing::xml_cases(kData / "broken-scenarios"); }

class BrokenScenario : public ::testing::TestWithParam<std::string> {};

TEST_P(BrokenScenario, IsRefusedWithItsOneExpectedProblem) {
  const fs::path file = kData / "broken-scenarios" / (GetParam() + ".xml");
  EXPECT_EQ(problems_of(file), gondola::testing::expected_problem_line(file));
}

INSTANTIATE_TEST_SUITE_P(Table, BrokenScenario, ::testing::ValuesIn(broken_cases()),
                         [](const auto& info) { return info.param; });

TEST(BrokenScenarioTable, HasTwentyAndEveryShippedScenarioPasses) {
  EXPECT_GE(broken_cases().size(), 20u);
  for (const auto& entry : fs::directory_iterator(kSource / "sim" / "scenarios")) {
    if (entry.path().extension() == ".xml") {
      EXPECT_EQ(problems_of(entry.path()), "(no error)") << entry.path();
    }
  }
}

}  // namespace

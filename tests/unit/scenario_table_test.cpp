// The table of broken scenario files (tests/data/broken-scenarios/*.xml): each is refused through
// the path `gondola run DEPLOY --scenario FILE` takes (load, then check against deploy/sim.xml),
// with exactly the one problem its first line names, file and line included.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "runtime/process/deployment_check.hpp"
#include "runtime/registry.hpp"
#include "sim/closed_loop/scenario_file.hpp"

namespace {

namespace fs = std::filesystem;
using namespace gondola;
const fs::path kSource = GONDOLA_SOURCE_DIR;
const fs::path kData = kSource / "tests" / "data";

std::string replace_all(std::string s, const std::string& from, const std::string& to) {
  for (std::size_t at = s.find(from); at != std::string::npos; at = s.find(from, at + to.size()))
    s.replace(at, from.size(), to);
  return s;
}

// "<!-- expect: broken-scenarios/x.xml:3: <command>: message -->" gives the text after "expect: ".
std::string expected_problem(const fs::path& file) {
  std::ifstream in(file);
  std::string line;
  std::getline(in, line);
  const std::string open = "<!-- expect: ", close = " -->";
  if (line.rfind(open, 0) != 0 || line.size() < open.size() + close.size() ||
      line.compare(line.size() - close.size(), close.size(), close) != 0)
    return "(no expectation on the first line of " + file.filename().string() + ")";
  return line.substr(open.size(), line.size() - open.size() - close.size());
}

std::string problems_of(const fs::path& file) {
  const DeploymentSpec sim = process::load_checked_deployment((kSource / "deploy" / "sim.xml").string(), all_components());
  try {
    closed_loop::check_scenario(closed_loop::load_scenario(file.string()), sim, all_components());
  } catch (const DeploymentError& e) {
    return replace_all(e.what(), kData.string() + "/", "");
  }
  return "(no error)";
}

std::vector<std::string> broken_cases() {
  std::vector<std::string> names;
  for (const auto& entry : fs::directory_iterator(kData / "broken-scenarios"))
    if (entry.is_regular_file() && entry.path().extension() == ".xml") names.push_back(entry.path().stem().string());
  std::sort(names.begin(), names.end());
  return names;
}

class BrokenScenario : public ::testing::TestWithParam<std::string> {};

TEST_P(BrokenScenario, IsRefusedWithItsOneExpectedProblem) {
  const fs::path file = kData / "broken-scenarios" / (GetParam() + ".xml");
  EXPECT_EQ(problems_of(file), expected_problem(file));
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

// The table of broken deployments (tests/data/broken/*.xml, issue 5): each is refused through the
// path every command takes (process::load_checked_deployment), with exactly the one problem written
// on its first line, file:line and message; and `gondola check|run|launch` exit 2 on one before
// anything starts, 0 on every shipped deployment.
#include <sys/wait.h>
#include <unistd.h>

#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <string>
#include <vector>

#include "runtime/process/deployment_check.hpp"
#include "runtime/registry.hpp"
#include "tests/command_line.hpp"
#include "tests/expectation_table.hpp"

namespace gondola {
namespace {

namespace fs = std::filesystem;

const fs::path kSource = GONDOLA_SOURCE_DIR;
const fs::path kData = kSource / "tests" / "data";

using testing::replace_all;

// The expectation's text; the list of known component types grows with the build, so it is
// written as {known types}.
std::string expected_problem(const fs::path& file) {
  std::string types;
  for (const auto& t : all_components().types()) types += (types.empty() ? "" : ", ") + t;
  return replace_all(testing::expected_problem_line(file), "{known types}", types);
}

// Every problem the commands would print, one a line, with paths relative to tests/data.
std::string problems_of(const fs::path& file) {
  try {
    process::load_checked_deployment(file.string(), all_components());
  } catch (const DeploymentError& e) {
    return replace_all(e.what(), kData.string() + "/", "");
  }
  return "(no error)";
}

std::vector<std::string> broken_cases() { return testing::xml_cases(kData / "broken"); }

class BrokenDeployment : public ::testing::TestWithParam<std::string> {};

TEST_P(BrokenDeployment, IsRefusedWithItsOneExpectedProblem) {
  const fs::path file = kData / "broken" / (GetParam() + ".xml");
  EXPECT_EQ(problems_of(file), expected_problem(file));
}

INSTANTIATE_TEST_SUITE_P(Table, BrokenDeployment, ::testing::ValuesIn(broken_cases()),
                         [](const auto& info) { return info.param; });

TEST(BrokenDeploymentTable, CoversEveryKindOfProblemTheIssueNames) {
  const auto names = broken_cases();
  for (const char* required :
       {"unknown_element", "unknown_attribute", "missing_attribute", "bad_enum", "bad_number", "unknown_type",
        "unknown_port", "port_typo", "type_mismatch", "input_connected_twice", "duplicate_process", "duplicate_task",
        "param_unknown", "param_out_of_range", "param_not_finite", "rate_zero", "rate_negative", "rate_above_ceiling",
        "component_in_two_tasks", "qos_unreadable", "qos_malformed", "process_without_task", "same_port",
        "telemetry_faster_than_task", "bad_host"})
    EXPECT_NE(std::find(names.begin(), names.end(), required), names.end()) << required;
}

TEST(BrokenDeploymentTable, EachBreaksTheValidOneThatPassesEveryCheck) {
  EXPECT_EQ(problems_of(kData / "valid.xml"), "(no error)");
}

// The gondola executable, run from tests/data so that its messages name files as the table does.
using Outcome = gondola::testing::CommandResult;

Outcome gondola(const std::string& arguments) {
  return gondola::testing::run_command("cd '" + kData.string() + "' && '" GONDOLA_EXECUTABLE "' " + arguments);
}

TEST(GondolaCheck, AcceptsEveryShippedDeployment) {
  int deployments = 0;
  for (const auto& entry : fs::directory_iterator(kSource / "deploy")) {
    const std::string name = entry.path().filename().string();
    if (entry.path().extension() != ".xml" || name == "qos.xml" || name == "limits.xml" || name.ends_with(".wiring.xml"))
      continue;  // not deployments: the QoS profiles, the ground station's limits, shared wiring
    ++deployments;
    const Outcome o = gondola("check '" + entry.path().string() + "'");
    EXPECT_EQ(o.status, 0) << entry.path() << "\n" << o.out;
    EXPECT_EQ(o.out.rfind("ok: ", 0), 0u) << o.out;
  }
  EXPECT_GE(deployments, 2);  // sim.xml and demo.xml at least
}

// Every check happens before anything starts: no child process, no output directory, no report,
// and nothing printed but the problem.
TEST(GondolaCheck, EveryCommandExitsTwoOnABrokenDeploymentBeforeStartingAnything) {
  const std::string file = "broken/port_typo.xml";
  const std::string problem = expected_problem(kData / file) + "\n";
  const fs::path out = fs::temp_directory_path() / ("gondola-table-test-" + std::to_string(getpid()));
  fs::remove_all(out);
  for (const std::string& command :
       {"check " + file, "run " + file + " --out '" + out.string() + "'",
        "run " + file + " --realtime --duration 1 --out '" + out.string() + "'",
        "launch " + file + " --duration 1 --out '" + out.string() + "'"}) {
    const Outcome o = gondola(command);
    EXPECT_EQ(o.status, 2) << command;
    EXPECT_EQ(o.out, problem) << command;
    EXPECT_FALSE(fs::exists(out)) << command << " created " << out;
  }
  fs::remove_all(out);
}

// A launch option it cannot honour is a usage error (exit 2) before any process starts, never a
// run on another DDS domain than asked (4294967296 is 0 in an int) nor a C++ exception's text.
TEST(GondolaLaunch, RefusesADomainOrAnOutputDirectoryItCannotUse) {
  const fs::path out = fs::temp_directory_path() / ("gondola-table-launch-" + std::to_string(getpid()));
  fs::remove_all(out);
  const Outcome domain = gondola("launch valid.xml --domain 4294967296 --duration 1 --out '" + out.string() + "'");
  EXPECT_EQ(domain.status, 2) << domain.out;
  EXPECT_NE(domain.out.find("--domain must be a DDS domain id in 0..232"), std::string::npos) << domain.out;
  EXPECT_FALSE(fs::exists(out)) << "a launch started: " << domain.out;
  const Outcome dir = gondola("launch valid.xml --duration 1 --out /proc/gondola-no-such-dir");
  EXPECT_EQ(dir.status, 2) << dir.out;
  EXPECT_NE(dir.out.find("--out /proc/gondola-no-such-dir: cannot create the directory"), std::string::npos)
      << dir.out;
  EXPECT_EQ(dir.out.find("filesystem error"), std::string::npos) << dir.out;
  fs::remove_all(out);
}

}  // namespace
}  // namespace gondola

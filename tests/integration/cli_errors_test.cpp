// The command line as an operator mistypes it: each bad input gives exit status 2 and one line
// naming the option, what was typed and what would be right, before any work starts (no run,
// no DDS, no file written). Every command here ends at argument checking, so the suite is quick.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <string>

#include "tests/command_line.hpp"

namespace {

using ::testing::AllOf;
using ::testing::HasSubstr;
using ::testing::Not;

const std::string kSource = GONDOLA_SOURCE_DIR;
const std::string kGondola = GONDOLA_BIN;

using Result = gondola::testing::CommandResult;

Result gondola(const std::string& args) {
  return gondola::testing::run_command("cd " + kSource + " && " + kGondola + " " + args);
}

// `args` ends at argument checking: exit status 2 and `message` in what it printed.
void expect_usage_error(const std::string& args, const std::string& message) {
  const Result r = gondola(args);
  EXPECT_EQ(r.status, 2) << args << ": " << r.out;
  EXPECT_THAT(r.out, HasSubstr(message)) << args;
}

// What no message to an operator may contain: a C++ library's words instead of ours.
auto NoLibraryText() {
  return AllOf(Not(HasSubstr("terminate")), Not(HasSubstr("basic_string")), Not(HasSubstr("stoi")),
               Not(HasSubstr("filesystem error")));
}

TEST(CliErrors, ANumberTooLargeForItsTypeIsRefusedNotWrappedRound) {
  // 4294967297 = 2^32 + 1 once read as domain 1; 4294968896 = 2^32 + 1600 as a 1600 px figure.
  expect_usage_error("run deploy/sim.xml --realtime --duration 0.1 --domain 4294967297",
                     "--domain 4294967297: expected a whole number in 0..232");
  expect_usage_error("coverage --out /tmp/cli-errors-test --hours 0.01 --width 4294968896",
                     "--width 4294968896: expected a whole number in 200..8000");
  expect_usage_error("coverage --out /tmp/cli-errors-test --hours 0.01 --nside 99999999999999999999",
                     "--nside 99999999999999999999: too large a number");
  expect_usage_error("bench timing --seconds 0.1 --priority 4294967376",
                     "--priority 4294967376: expected a whole number in 1..99");
}

TEST(CliErrors, RecordAndReplaySayWhatIsWrongWithTheArchive) {
  expect_usage_error("record --domain 60", "expected one archive directory (new or empty)");
  expect_usage_error("record --domain 60 deploy", "archive directory deploy is not empty; an archive is never overwritten");
  expect_usage_error("replay /nonexistent-archive --domain 60", "archive /nonexistent-archive does not exist");
  expect_usage_error("replay deploy --domain 60", "archive deploy is not a dirfile: it has no format file");
  expect_usage_error("replay deploy --domain 60 --speed 0", "--speed 0: expected a number in 0.01..1000");
}

TEST(CliErrors, OutOfRangeIntegersNameTheRange) {
  expect_usage_error("bench timing --seconds 0.1 --cpu 4096", "--cpu 4096: expected a whole number in -1..");
  expect_usage_error("topic echo plant.pointing --count -1 --domain 9", "--count -1: expected a whole number in 0..");
}

TEST(CliErrors, NumbersAreDecimalOnly) {
  // strtod alone reads 0x10 as 16 and skips leading blanks.
  expect_usage_error("sky --lat 0x10 --lon 166.67 --utc 2015-01-02T00:00:00Z --sun",
                     "--lat 0x10: expected a finite number in -90..90");
  expect_usage_error("param set modes max_accel_dps2 " + std::string(40, '1') + " --domain 9",
                     "expected 1 to 39 characters");
}

TEST(CliErrors, AModeWithoutItsRequiredOptionsIsRefusedNotSentWithZeros) {
  // A goto without --az was sent as a goto to azimuth 0 (the message field's default).
  expect_usage_error("cmd mode goto --el 40 --to modes --domain 9",
                     "mode goto needs --az (its required options: --az V --el V)");
  expect_usage_error("cmd mode sine_scan --center 225 --amplitude 45 --el 35 --to modes --domain 9",
                     "mode sine_scan needs --accel");
}

TEST(CliErrors, AnEmptyDeploymentNameIsAUsageError) {
  for (const std::string command : {"run ''", "check ''"}) {
    expect_usage_error(command, "expected one deployment file, e.g. deploy/sim.xml");
  }
}

TEST(CliErrors, AnOptionGivenTwiceIsRefused) {
  expect_usage_error("cmd mode stop --to modes --to pivot --domain 9",
                     "--to is given twice (modes and pivot); give it once");
}

TEST(CliErrors, AnOutputDirectoryThatCannotBeMadeIsRefusedBeforeTheWork) {
  // /proc accepts no new directory, even for root. A full-day coverage run would take minutes:
  // refused at once, with the option named, rather than failing on its first file at the end.
  for (const std::string command : {"run deploy/sim.xml --duration 0.1 --quiet", "coverage --hours 24",
                                    "preview scan", "preview elevation"}) {
    const Result r = gondola(command + " --out /proc/gondola-cli-test");
    EXPECT_EQ(r.status, 2) << command << ": " << r.out;
    EXPECT_THAT(r.out, HasSubstr("--out /proc/gondola-cli-test: cannot create the directory")) << command;
    EXPECT_THAT(r.out, NoLibraryText()) << command;
  }
}

TEST(CliErrors, ACommandRefusedBeforeItStartsLeavesNoOutputDirectory) {
  const std::string out = "/tmp/cli-errors-test-refused";
  std::filesystem::remove_all(out);
  for (const std::string command : {"run deploy/nosuch.xml", "coverage --hours 0.01 --track-ra 200",
                                    "preview scan --amplitude 200"}) {
    const Result r = gondola(command + " --out " + out + "/x");
    EXPECT_EQ(r.status, 2) << command << ": " << r.out;
    EXPECT_FALSE(std::filesystem::exists(out)) << command << ": " << r.out;
  }
}

TEST(CliErrors, AnEmptyOutputDirectoryIsRefusedNotTakenForTheRoot) {
  // `--out ""` once wrote /elevation.csv.
  for (const std::string command : {"preview elevation", "preview scan", "coverage --hours 0.01", "run deploy/sim.xml"}) {
    expect_usage_error(command + " --out ''", "--out needs a directory name");
  }
}

TEST(CliErrors, RealTimeOptionsOnSimulatedTimeAreRefusedNotIgnored) {
  expect_usage_error("run deploy/sim.xml --duration 0.1 --domain 5",
                     "--domain applies to real time only: add --realtime");
  expect_usage_error("run deploy/sim.xml --duration 0.1 --no-dds", "--no-dds applies to real time only");
}

TEST(CliErrors, SecurityWithoutItsKeysIsRefusedBeforeAnythingStarts) {
  const std::string none = "/tmp/cli-errors-no-keys";
  std::filesystem::remove_all(none);
  // The launch names the first process without an identity and how to make them.
  expect_usage_error("launch deploy/sim-distributed.xml --duration 1 --out /tmp/cli-errors-launch --security " + none,
                     "no identity 'acs' in " + none + "/identities");
  expect_usage_error("cmd mode stop --to modes --identity ground", "--identity ground needs --security DIR");
  expect_usage_error("run deploy/sim.xml --duration 0.1 --security " + none, "--security applies to real time only");
  const Result init = gondola("security init deploy/sim-distributed.xml");
  EXPECT_EQ(init.status, 2) << init.out;
  EXPECT_THAT(init.out, HasSubstr("--out DIR is required"));
}

TEST(CliErrors, ABusyHostOrALateLinkOfAScenarioIsSimulatedTimeOnly) {
  expect_usage_error("run deploy/sim.xml --realtime --no-dds --scenario sine-scan-busy-host --duration 0.1",
                     "<stall> models a busy host on simulated time; on real time take a CPU away with "
                     "`gondola bench steal`");
}

TEST(CliErrors, LockstepOnSimulatedTimeRefusesWhatItCannotCarry) {
  expect_usage_error("run deploy/sim-distributed.xml --sim-time --duration 0.1",
                     "--sim-time runs one process of a deployment in lockstep with the others: give --process NAME");
  expect_usage_error("run deploy/sim-distributed.xml --process acs --sim-time --realtime --duration 0.1",
                     "leave out --realtime");
  expect_usage_error("run deploy/sim-distributed.xml --process acs --sim-time --no-dds --duration 0.1",
                     "--no-dds applies to real time only (a lockstep run on simulated time has no bridge)");
  expect_usage_error("launch deploy/sim-distributed.xml --sim-time --probe 1 --out /tmp/cli-errors-launch",
                     "--probe measures real time; leave it out with --sim-time");
  expect_usage_error("launch deploy/sim-distributed.xml --sim-time --security /tmp/x --out /tmp/cli-errors-launch",
                     "--security is not carried on the lockstep's topic yet");
  // A scenario's late link between two processes: there the connection's latency_ticks is the latency.
  const Result busy = gondola("launch deploy/sim-distributed.xml --sim-time --scenario sine-scan-busy-host "
                              "--out /tmp/cli-errors-launch");
  EXPECT_EQ(busy.status, 2) << busy.out;
  EXPECT_THAT(busy.out, HasSubstr("sine-scan-busy-host.xml:17: <delay>: <delay> of az.rate_request, which is fed from "
                                  "process pcm: across processes on simulated time a link's latency is its "
                                  "connection's latency_ticks"));
  EXPECT_THAT(busy.out, Not(HasSubstr("(pid ")));  // refused before any process started
}

TEST(CliErrors, RunHelpListsTheScenarios) {
  const Result r = gondola("run --help");
  EXPECT_EQ(r.status, 0) << r.out;
  for (const auto& e : std::filesystem::directory_iterator(kSource + "/sim/scenarios")) {
    if (e.path().extension() != ".xml") continue;
    EXPECT_THAT(r.out, HasSubstr("    " + e.path().stem().string() + " "));
  }
}

TEST(CliErrors, HelpAfterTheSubcommandIsHelpNotAnUnknownOption) {
  const Result r = gondola("topic echo --help");
  EXPECT_EQ(r.status, 0) << r.out;
  EXPECT_THAT(r.out, HasSubstr("usage: gondola topic list"));
  EXPECT_THAT(r.out, Not(HasSubstr("unknown option")));
}

TEST(CliErrors, AUsageErrorIsFollowedByTheSynopsisNotTheWholeHelp) {
  // The whole help of `cmd` is 25 lines: the one line that says what was wrong scrolled away.
  const Result r = gondola("cmd mode stop");
  EXPECT_EQ(r.status, 2) << r.out;
  EXPECT_EQ(r.out.rfind("gondola cmd: --to COMPONENT is required", 0), 0u) << r.out;
  EXPECT_THAT(r.out, HasSubstr("usage: gondola cmd mode"));
  EXPECT_THAT(r.out, HasSubstr("(all options: gondola cmd --help)"));
  EXPECT_LE(std::count(r.out.begin(), r.out.end(), '\n'), 6) << r.out;
}

TEST(CliErrors, RangeMessagesShowTheRangeAsWritten) {
  expect_usage_error("sky --lat -77.85 --lon 166.67 --utc 2015-01-02T00:00:00Z --radec 10 -100",
                     "--radec DEC -100: expected a number in -90..90\n");
  expect_usage_error("coverage --out /tmp/cli-errors-test --hours 0.01 --box 0 -100 0 0 0 0 0 0",
                     "--box DEC1 -100: expected a number in -90..90\n");
}

TEST(CliErrors, AComponentParameterRefusalNamesItOnce) {
  const Result r = gondola("coverage --out /tmp/cli-errors-test --hours 0.01 --nside 16 --el-every 0");
  EXPECT_EQ(r.status, 2) << r.out;
  EXPECT_THAT(r.out, HasSubstr("gondola coverage: modes.science_el_every: 0 is out of range"));
  EXPECT_THAT(r.out, Not(HasSubstr("modes.science_el_every: modes.science_el_every")));
}

TEST(CliErrors, CoverageShowsItsProgressEachSimulatedHour) {
  // Two simulated hours at the lowest frame rate and resolution: a few seconds of CPU.
  const Result r = gondola("coverage --out /tmp/cli-errors-test --hours 2 --rate 1 --nside 1 --width 200");
  EXPECT_EQ(r.status, 0) << r.out;
  EXPECT_THAT(r.out, HasSubstr("simulated 1 / 2 h"));
  EXPECT_THAT(r.out, HasSubstr("simulated 2 / 2 h"));
  EXPECT_TRUE(std::filesystem::exists("/tmp/cli-errors-test/coverage.json"));
}

}  // namespace

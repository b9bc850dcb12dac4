// The ground tools as an operator runs them: `gondola run` of a one-process deployment as a child
// process (ObservingModes and PivotLoop behind a real DDS bridge), then `gondola topic list | echo
// | hz`, `gondola cmd mode`, `gondola cmd pivot-mode` and `gondola param set` as separate
// processes, checked by their output and exit status (0 accepted, 1 refused). The test plays the
// plant: it writes the pointing solution the modes need. Private DDS domain 186.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <fcntl.h>
#include <signal.h>
#include <sys/prctl.h>
#include <sys/wait.h>
#include <unistd.h>

#include <array>
#include <atomic>
#include <cstdio>
#include <string>
#include <thread>

#include <fastdds/dds/publisher/DataWriter.hpp>
#include <nlohmann/json.hpp>

#include <gondola/msg/modes.h>

#include "runtime/clock.hpp"
#include "tests/command_line.hpp"
#include "runtime/dds/discovery.hpp"
#include "runtime/dds/glue.hpp"
#include "runtime/dds/participant.hpp"

namespace gondola {
namespace {

using ::testing::HasSubstr;
using ::testing::StartsWith;

const std::string kSource = GONDOLA_SOURCE_DIR;
const std::string kGondola = GONDOLA_BIN;
constexpr int kDomain = 186;
const std::string kDomainArg = " --domain 186";

using Result = gondola::testing::CommandResult;

// Runs a gondola command line to completion (each has its own --timeout).
Result gondola(const std::string& args) { return gondola::testing::run_command(kGondola + " " + args); }

// pcm as its own OS process for the whole test suite, and the plant's pointing solution at 100 Hz.
class GroundTools : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    child_ = fork();
    if (child_ == 0) {
      prctl(PR_SET_PDEATHSIG, SIGKILL);  // never outlive the test
      const int quiet = open("/dev/null", O_WRONLY);
      dup2(quiet, STDOUT_FILENO);  // its report; the test reads only the tools' output
      dup2(quiet, STDERR_FILENO);
      const std::string xml = kSource + "/tests/data/ground-pcm.xml";
      execl(kGondola.c_str(), kGondola.c_str(), "run", xml.c_str(), "--realtime", "--process", "pcm", "--duration",
            "120", "--domain", "186", "--quiet", static_cast<char*>(nullptr));
      _exit(127);
    }
    plant_ = new dds::Participant(kDomain, "test-plant", "");
    pointing_ = plant_->writer("plant/pointing", *dds::find_glue(type_name_of<msg::PointingSolution>()), false);
    pointing_thread_ = new std::thread([] {
      msg::PointingSolution p;
      p.az_deg(10.0);
      p.el_deg(30.0);
      p.valid(true);
      uint64_t seq = 0;
      while (!stop_) {
        p.header().seq(++seq);
        pointing_->write(&p);
        std::this_thread::sleep_for(std::chrono::milliseconds(10));
      }
    });
  }
  static void TearDownTestSuite() {
    stop_ = true;
    pointing_thread_->join();
    delete pointing_thread_;
    delete plant_;
    kill(child_, SIGINT);
    int status = 0;
    waitpid(child_, &status, 0);
  }
  // pcm is up once its bridge reads the pointing topic.
  void SetUp() override {
    ASSERT_TRUE(dds::poll_until(
        [] {
          dds::fdds::PublicationMatchedStatus s;
          pointing_->get_publication_matched_status(s);
          return s.current_count > 0;
        },
        monotonic_ns() + 30'000'000'000))
        << "gondola run never subscribed to plant.pointing";
  }

  static inline pid_t child_ = -1;
  static inline dds::Participant* plant_ = nullptr;
  static inline dds::fdds::DataWriter* pointing_ = nullptr;
  static inline std::atomic<bool> stop_{false};
  static inline std::thread* pointing_thread_ = nullptr;
};

TEST_F(GroundTools, TopicListShowsTheProcessesTopics) {
  const Result r = gondola("topic list --seconds 3" + kDomainArg);
  ASSERT_EQ(r.status, 0) << r.out;
  EXPECT_THAT(r.out, HasSubstr("cmd/modes/command"));
  EXPECT_THAT(r.out, HasSubstr("gondola::msg::ModeCommand"));
  EXPECT_THAT(r.out, HasSubstr("modes/ack"));
  EXPECT_THAT(r.out, HasSubstr("gondola/heartbeat"));
  EXPECT_THAT(r.out, HasSubstr("tlm/modes/az_rate_request"));
  EXPECT_THAT(r.out, HasSubstr("pcm"));
  EXPECT_THAT(r.out, HasSubstr("test-plant"));
}

TEST_F(GroundTools, EchoPrintsAHeartbeatAsJson) {
  const Result r = gondola("topic echo gondola/heartbeat --count 1 --seconds 20" + kDomainArg);
  ASSERT_EQ(r.status, 0) << r.out;
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j["process_name"], "pcm");
  EXPECT_GT(j["pid"].get<int>(), 0);
  EXPECT_TRUE(j["header"]["seq"].is_number());
}

TEST_F(GroundTools, EchoOfAMissingTopicNamesTheNearest) {
  const Result r = gondola("topic echo modes.akc --discovery 4 --count 1" + kDomainArg);
  EXPECT_EQ(r.status, 1);
  EXPECT_THAT(r.out, HasSubstr("no topic modes.akc"));
  EXPECT_THAT(r.out, HasSubstr("nearest first:\n  modes/ack"));
}

TEST_F(GroundTools, HzMeasuresTheDecimatedTelemetryTap) {
  // 120 Hz decimated to at most 40 Hz: every third frame. Renumbered by the tap, so no gaps.
  const Result r = gondola("topic hz tlm/modes/az_rate_request --seconds 3" + kDomainArg);
  ASSERT_EQ(r.status, 0) << r.out;
  EXPECT_THAT(r.out, HasSubstr("last 1 s: rate"));
  const auto total = r.out.find("total: rate ");
  ASSERT_NE(total, std::string::npos) << r.out;
  const double hz = std::stod(r.out.substr(total + 12));
  EXPECT_GT(hz, 20.0);
  EXPECT_LT(hz, 80.0);
}

TEST_F(GroundTools, ModeCommandsAnswerAcceptedOrRefusedWithExitStatus) {
  const Result stop = gondola("cmd mode stop --to modes --timeout 20" + kDomainArg);
  EXPECT_EQ(stop.status, 0) << stop.out;
  EXPECT_THAT(stop.out, StartsWith("accepted: stop on modes"));

  // Until the first pointing sample reaches modes, a scan is refused for want of it; after that,
  // for its amplitude. The pointing writer is matched, so that takes at most a few tries.
  Result scan;
  for (int attempt = 0; attempt < 20; ++attempt) {
    scan = gondola("cmd mode sine_scan --center 120 --amplitude -1 --accel 0.8 --el 35 --to modes --timeout 20" +
                   kDomainArg);
    if (scan.out.find("pointing solution") == std::string::npos) break;
  }
  EXPECT_EQ(scan.status, 1) << scan.out;
  EXPECT_THAT(scan.out, StartsWith("refused: "));
  EXPECT_THAT(scan.out, HasSubstr("amplitude"));
}

TEST_F(GroundTools, PivotModeNeedsConfirmation) {
  const Result armed = gondola("cmd pivot-mode torque --to pivot --timeout 20" + kDomainArg);
  EXPECT_EQ(armed.status, 1) << armed.out;
  EXPECT_THAT(armed.out, HasSubstr("confirmation required"));
  const Result confirmed = gondola("cmd pivot-mode torque --confirm --to pivot --timeout 20" + kDomainArg);
  EXPECT_EQ(confirmed.status, 0) << confirmed.out;
  const Result back = gondola("cmd pivot-mode velocity --to pivot --timeout 20" + kDomainArg);
  EXPECT_EQ(back.status, 1) << back.out;  // arms the way back; the pivot stays in torque until confirmed
}

TEST_F(GroundTools, ParamSetAnswersWithTheValueInForce) {
  const Result ok = gondola("param set modes max_accel_dps2 0.9 --timeout 20" + kDomainArg);
  EXPECT_EQ(ok.status, 0) << ok.out;
  EXPECT_THAT(ok.out, StartsWith("accepted: modes.max_accel_dps2 = 0.9"));
  const Result bad = gondola("param set modes max_accel_dps2 99 --timeout 20" + kDomainArg);
  EXPECT_EQ(bad.status, 1) << bad.out;
  EXPECT_THAT(bad.out, HasSubstr("out of range"));
}

TEST_F(GroundTools, NoAnswerIsExitStatus3) {
  const Result r = gondola("param set nobody gain 1 --timeout 2" + kDomainArg);
  EXPECT_EQ(r.status, 3) << r.out;
  EXPECT_THAT(r.out, HasSubstr("timeout: "));
}

TEST_F(GroundTools, UsageErrorsAreExitStatus2) {
  EXPECT_EQ(gondola("cmd mode stop" + kDomainArg).status, 2);                         // no --to
  EXPECT_EQ(gondola("cmd mode goto --amplitude 3 --to modes" + kDomainArg).status, 2);  // not a goto option
  EXPECT_EQ(gondola("param set modes max_accel_dps2 ''" + kDomainArg).status, 2);
}

TEST_F(GroundTools, AValueNotOfTheParametersTypeIsRefusedOnBoardWithTheSameMessageAsADeployment) {
  const Result r = gondola("param set modes max_accel_dps2 fast" + kDomainArg);
  EXPECT_EQ(r.status, 1) << r.out;
  EXPECT_THAT(r.out, HasSubstr("modes.max_accel_dps2: 'fast' is not a number; expected a value in"));
}

}  // namespace
}  // namespace gondola

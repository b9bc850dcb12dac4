// A fault as an operator meets it: `gondola run` of a one-process deployment (a PivotLoop behind a
// real DDS bridge) as a child process, the test playing acs (RW state and RW-loop telemetry over
// DDS). A finite but absurd wheel speed makes the pivot's command non-finite: `gondola topic echo
// gondola/events` prints the fatal event with its key, `gondola topic echo gondola/heartbeat`
// counts and names the fault, `gondola resume pivot` brings it back (exit 0) and is refused when
// it is running (exit 1); `gondola safe pivot` holds it without a fault. Private DDS domain 189.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <fcntl.h>
#include <signal.h>
#include <sys/prctl.h>
#include <sys/wait.h>
#include <unistd.h>

#include <atomic>
#include <cstdio>
#include <mutex>
#include <string>
#include <thread>
#include <vector>

#include <fastdds/dds/publisher/DataWriter.hpp>
#include <nlohmann/json.hpp>

#include <gondola/msg/azimuth.h>

#include "runtime/clock.hpp"
#include "runtime/dds/discovery.hpp"
#include "runtime/dds/glue.hpp"
#include "runtime/dds/participant.hpp"
#include "tests/command_line.hpp"

namespace gondola {
namespace {

using ::testing::HasSubstr;
using ::testing::StartsWith;
using json = nlohmann::json;
using Result = gondola::testing::CommandResult;

const std::string kSource = GONDOLA_SOURCE_DIR;
const std::string kGondola = GONDOLA_BIN;
constexpr int kDomain = 189;
const std::string kDomainArg = " --domain 189";

Result gondola(const std::string& args) { return gondola::testing::run_command(kGondola + " " + args); }

// `gondola topic echo TOPIC` running alongside the test as a child process, each line it prints kept.
class Echo {
 public:
  explicit Echo(const std::string& topic) {
    int fds[2];
    if (pipe(fds) != 0) return;
    pid_ = fork();
    if (pid_ == 0) {
      prctl(PR_SET_PDEATHSIG, SIGKILL);
      dup2(fds[1], STDOUT_FILENO);
      close(fds[0]);
      execl(kGondola.c_str(), kGondola.c_str(), "topic", "echo", topic.c_str(), "--seconds", "60", "--discovery", "20",
            "--domain", "189", static_cast<char*>(nullptr));
      _exit(127);
    }
    close(fds[1]);
    out_ = fdopen(fds[0], "r");
    reader_ = std::thread([this] {
      char line[4096];
      while (out_ && std::fgets(line, sizeof line, out_)) {
        std::lock_guard<std::mutex> lock(mutex_);
        lines_.emplace_back(line);
      }
    });
  }
  ~Echo() {
    if (pid_ > 0) {
      kill(pid_, SIGINT);  // it stops on SIGINT like an operator's Ctrl-C
      int status = 0;
      waitpid(pid_, &status, 0);
    }
    if (reader_.joinable()) reader_.join();
    if (out_) std::fclose(out_);
  }
  // The first line printed that parses as JSON and satisfies `wanted`, waiting up to `seconds`.
  template <class Wanted>
  json first(Wanted wanted, double seconds) {
    json found;
    dds::poll_until(
        [&] {
          std::lock_guard<std::mutex> lock(mutex_);
          for (const auto& l : lines_) {
            const json j = json::parse(l, nullptr, false);
            if (!j.is_discarded() && wanted(j)) {
              found = j;
              return true;
            }
          }
          return false;
        },
        monotonic_ns() + static_cast<int64_t>(seconds * 1e9));
    return found;
  }

 private:
  pid_t pid_ = -1;
  FILE* out_ = nullptr;
  std::thread reader_;
  std::mutex mutex_;
  std::vector<std::string> lines_;
};

class FaultTools : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    child_ = fork();
    if (child_ == 0) {
      prctl(PR_SET_PDEATHSIG, SIGKILL);  // never outlive the test
      const int quiet = open("/dev/null", O_WRONLY);
      dup2(quiet, STDOUT_FILENO);
      dup2(quiet, STDERR_FILENO);
      const std::string xml = kSource + "/tests/data/fault-pcm.xml";
      execl(kGondola.c_str(), kGondola.c_str(), "run", xml.c_str(), "--realtime", "--process", "pcm", "--duration",
            "120", "--domain", "189", "--quiet", static_cast<char*>(nullptr));
      _exit(127);
    }
    acs_ = new dds::Participant(kDomain, "test-acs", "");
    rw_state_ = acs_->writer("plant/rw_state", *dds::find_glue(type_name_of<msg::RwState>()), false);
    az_loop_ = acs_->writer("az/telemetry", *dds::find_glue(type_name_of<msg::AzLoopTelemetry>()), false);
    acs_thread_ = new std::thread([] {
      msg::RwState rw;
      msg::AzLoopTelemetry az;
      uint64_t seq = 0;
      while (!stop_) {
        rw.header().seq(++seq);
        rw.speed_dps(wheel_dps_.load());
        az.header().seq(seq);
        rw_state_->write(&rw);
        az_loop_->write(&az);
        std::this_thread::sleep_for(std::chrono::milliseconds(5));
      }
    });
  }
  static void TearDownTestSuite() {
    stop_ = true;
    acs_thread_->join();
    delete acs_thread_;
    delete acs_;
    kill(child_, SIGINT);
    int status = 0;
    waitpid(child_, &status, 0);
  }
  void SetUp() override {
    ASSERT_TRUE(dds::poll_until(
        [] {
          dds::fdds::PublicationMatchedStatus s;
          rw_state_->get_publication_matched_status(s);
          return s.current_count > 0;
        },
        monotonic_ns() + 30'000'000'000))
        << "gondola run never subscribed to plant.rw_state";
    wheel_dps_ = 1.0;
  }

  static inline pid_t child_ = -1;
  static inline dds::Participant* acs_ = nullptr;
  static inline dds::fdds::DataWriter* rw_state_ = nullptr;
  static inline dds::fdds::DataWriter* az_loop_ = nullptr;
  static inline std::atomic<double> wheel_dps_{1.0};
  static inline std::atomic<bool> stop_{false};
  static inline std::thread* acs_thread_ = nullptr;
};

TEST_F(FaultTools, TheFaultIsEchoedWithItsKeyCountedOnTheHeartbeatAndResumed) {
  Echo events("gondola/events");
  // The echo is matched once it prints anything: the pivot has no rate request, and says so each second.
  ASSERT_FALSE(events.first([](const json& j) { return j.contains("key"); }, 30).is_null())
      << "gondola topic echo gondola/events printed no event";

  wheel_dps_ = 1e308;  // finite: the pivot's law, not its input, goes non-finite
  const json e = events.first([](const json& j) { return j.value("key", std::string()) == "command_non_finite"; }, 20);
  ASSERT_FALSE(e.is_null()) << "no command_non_finite event echoed";
  EXPECT_EQ(e["component_name"], "pivot");
  EXPECT_EQ(e["severity"], 3);

  Echo heartbeat("gondola/heartbeat");
  const json hb = heartbeat.first([](const json& j) { return j.value("components_fault", -1) == 1; }, 20);
  ASSERT_FALSE(hb.is_null()) << "no heartbeat counted the fault";
  EXPECT_EQ(hb["first_fault_component"], "pivot");
  EXPECT_EQ(hb["first_fault_key"], "command_non_finite");

  wheel_dps_ = 1.0;
  const Result resumed = gondola("resume pivot --timeout 20" + kDomainArg);
  EXPECT_EQ(resumed.status, 0) << resumed.out;
  EXPECT_THAT(resumed.out, StartsWith("accepted: pivot is running"));
  const Result again = gondola("resume pivot --timeout 20" + kDomainArg);
  EXPECT_EQ(again.status, 1) << again.out;
  EXPECT_THAT(again.out, HasSubstr("refused: pivot is running, not in fault or safe"));
  EXPECT_FALSE(heartbeat.first([](const json& j) { return j.value("components_fault", -1) == 0; }, 20).is_null());
}

TEST_F(FaultTools, SafeHoldsTheComponentWithoutAFaultUntilResumed) {
  const Result safe = gondola("safe pivot --timeout 20" + kDomainArg);
  EXPECT_EQ(safe.status, 0) << safe.out;
  EXPECT_THAT(safe.out, StartsWith("accepted: pivot is safe"));
  const Result twice = gondola("safe pivot --timeout 20" + kDomainArg);
  EXPECT_EQ(twice.status, 1) << twice.out;
  EXPECT_THAT(twice.out, HasSubstr("pivot is safe, not running"));
  Echo heartbeat("gondola/heartbeat");
  const json hb = heartbeat.first([](const json& j) { return j.value("components_safe", -1) == 1; }, 20);
  ASSERT_FALSE(hb.is_null()) << "no heartbeat counted the component in safe";
  EXPECT_EQ(hb["components_fault"], 0);
  EXPECT_EQ(hb["first_fault_component"], "");
  const Result resumed = gondola("resume pivot --timeout 20" + kDomainArg);
  EXPECT_EQ(resumed.status, 0) << resumed.out;
}

TEST_F(FaultTools, ResumeWithoutAComponentIsAUsageError) {
  EXPECT_EQ(gondola("resume" + kDomainArg).status, 2);
  // Several components are resumed in turn (a restarted process's); an empty name among them is
  // refused before anything is sent.
  EXPECT_EQ(gondola("resume pivot ''" + kDomainArg).status, 2);
}

}  // namespace
}  // namespace gondola

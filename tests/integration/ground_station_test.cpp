// The ground station as an operator uses it: `gondola launch deploy/sim-distributed.xml` scanning
// on real time, `gondola ground` beside it, and the dashboard in headless Chromium driven by
// ground/web/test/dashboard.test.mjs (playwright-core): plots fed, mode shown, a limit's alarm
// latched until acknowledged, `stop` from the page answered, pcm killed and shown stale and lost.
// Then the HTTP commanding's refusals: no token, a malformed body, an out-of-range parameter.
// Last, the archive the ground recorded meanwhile replayed onto another domain, with a second
// ground there: the dashboard plots the replay. DDS domains 57 and 59, ports 18157 and 18159;
// the screenshots go to build/ground-dashboard/.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <fcntl.h>
#include <signal.h>
#include <sys/prctl.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <string>
#include <thread>
#include <vector>

#include <nlohmann/json.hpp>

#include "tests/command_line.hpp"

namespace gondola {
namespace {

using ::testing::HasSubstr;

const std::string kSource = GONDOLA_SOURCE_DIR;
const std::string kGondola = GONDOLA_BIN;
const std::string kBuild = GONDOLA_BUILD_DIR;
constexpr const char* kDomain = "57";
const std::string kPage = "http://127.0.0.1:18157";

// A child process for the whole suite, its output in a log file; interrupted (SIGINT, as an
// operator's Ctrl-C) and reaped at the end, killed if the test process dies first.
class Child {
 public:
  Child(const std::vector<std::string>& argv, const std::string& log) {
    pid_ = fork();
    if (pid_ == 0) {
      prctl(PR_SET_PDEATHSIG, SIGKILL);
      const int out = open(log.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
      dup2(out, STDOUT_FILENO);
      dup2(out, STDERR_FILENO);
      std::vector<char*> args;
      for (const auto& a : argv) args.push_back(const_cast<char*>(a.c_str()));
      args.push_back(nullptr);
      execv(args[0], args.data());
      _exit(127);
    }
  }
  ~Child() {
    kill(pid_, SIGINT);
    int status = 0;
    for (int i = 0; i < 100 && waitpid(pid_, &status, WNOHANG) == 0; ++i)
      std::this_thread::sleep_for(std::chrono::milliseconds(100));
    kill(pid_, SIGKILL);
    waitpid(pid_, &status, 0);
  }

 private:
  pid_t pid_ = -1;
};

std::string read_file(const std::string& path) {
  std::ifstream f(path);
  return std::string(std::istreambuf_iterator<char>(f), {});
}

// curl's answer: the body, then the HTTP status on the last line.
struct Http {
  int code = 0;
  nlohmann::json body;
};
Http post(const std::string& path, const std::string& body, const std::string& token) {
  std::string cmd = "curl -s -m 10 -o /dev/stdout -w '\\n%{http_code}' -X POST " + kPage + path + " -d '" + body + "'";
  if (!token.empty()) cmd += " -H 'X-Gondola-Token: " + token + "'";
  const auto r = gondola::testing::run_command(cmd);
  Http h;
  const auto nl = r.out.rfind('\n');
  if (nl == std::string::npos) return h;
  h.code = std::atoi(r.out.c_str() + nl + 1);
  h.body = nlohmann::json::parse(r.out.substr(0, nl), nullptr, false);
  return h;
}

nlohmann::json state() {
  const auto r = gondola::testing::run_command("curl -s -m 5 " + kPage + "/api/state");
  return nlohmann::json::parse(r.out, nullptr, false);
}

class GroundStation : public ::testing::Test {
 public:
  static void SetUpTestSuite() {
    std::filesystem::remove_all(artifacts());  // the command log appends: start it empty
    std::filesystem::create_directories(artifacts());
    launch_ = new Child({kGondola, "launch", kSource + "/deploy/sim-distributed.xml", "--scenario", "sine-scan-short",
                         "--duration", "240", "--domain", kDomain, "--out", artifacts() + "/launch"},
                        artifacts() + "/launch.log");
    ground_ = new Child({kGondola, "ground", "--domain", kDomain, "--listen", "127.0.0.1:18157", "--limits",
                         kSource + "/ground/web/test/dashboard-limits.xml", "--deployment",
                         kSource + "/deploy/sim-distributed.xml", "--token-file", token_file(), "--command-log",
                         artifacts() + "/commands.jsonl", "--record", archive()},
                        artifacts() + "/ground.log");
  }
  static void TearDownTestSuite() {
    delete ground_;
    delete launch_;
  }
  static std::string artifacts() { return kBuild + "/ground-dashboard"; }
  static std::string token_file() { return artifacts() + "/token"; }
  static std::string archive() { return artifacts() + "/archive"; }
  static std::string token() {
    std::string t = read_file(token_file());
    while (!t.empty() && (t.back() == '\n' || t.back() == ' ')) t.pop_back();
    return t;
  }
  // The scan is under way once the ground has heard the modes' status say sine_scan.
  void SetUp() override {
    const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(60);
    while (std::chrono::steady_clock::now() < deadline) {
      const auto s = state();
      if (s.is_object())
        for (const auto& t : s["status"]["topics"])
          if (t["topic"] == "tlm/modes/status" && !t["stale"].get<bool>()) return;
      std::this_thread::sleep_for(std::chrono::milliseconds(500));
    }
    FAIL() << "the ground never heard tlm/modes/status; ground.log:\n" << read_file(artifacts() + "/ground.log");
  }

  static inline Child* launch_ = nullptr;
  static inline Child* ground_ = nullptr;
};

// ctest runs each TEST of a file as its own process, and each would launch the deployment again:
// so one session, in the order an operator would go (the refusals first, which leave the scan as
// it was; the browser last, which stops it and kills pcm).
void a_command_without_the_token_is_refused_with_403_and_not_sent() {
  const Http none = post("/api/command", R"({"kind":"mode","mode":"stop"})", "");
  EXPECT_EQ(none.code, 403);
  EXPECT_THAT(none.body.value("error", ""), HasSubstr("token"));
  const Http wrong = post("/api/command", R"({"kind":"mode","mode":"stop"})", "0123456789abcdef");
  EXPECT_EQ(wrong.code, 403);
  EXPECT_EQ(post("/api/alarms/ack", R"({"all":true})", "").code, 403);
  // Nothing reached the modes: no stop in the command log, and the scan goes on.
  EXPECT_THAT(read_file(GroundStation::artifacts() + "/commands.jsonl"), ::testing::Not(HasSubstr("\"stop\"")));
  std::this_thread::sleep_for(std::chrono::seconds(1));
  bool scanning = false;
  const auto s = state();
  for (const auto& t : s["status"]["topics"])
    if (t["topic"] == "tlm/modes/status") scanning = !t["stale"].get<bool>();
  EXPECT_TRUE(scanning);
}

void a_malformed_command_is_refused_naming_the_member(const std::string& t) {
  const Http not_json = post("/api/command", "{mode", t);
  EXPECT_EQ(not_json.code, 400);
  const Http no_el = post("/api/command", R"({"kind":"mode","mode":"goto","az_deg":10})", t);
  EXPECT_EQ(no_el.code, 400);
  EXPECT_THAT(no_el.body.value("error", ""), HasSubstr("el_deg"));
  const Http bad_kind = post("/api/command", R"({"kind":"launch"})", t);
  EXPECT_EQ(bad_kind.code, 400);
  EXPECT_THAT(bad_kind.body.value("error", ""), HasSubstr("expected mode, pivot_mode, elevation or parameter"));
}

void an_out_of_range_command_gets_the_components_reason_and_changes_nothing(const std::string& t) {
  // Refused on board by the modes themselves (amplitude over its max_amplitude_deg 90).
  const Http wide = post("/api/command",
                         R"({"kind":"mode","mode":"sine_scan","center_az_deg":196,"amplitude_deg":170,"accel_dps2":0.8,"el_deg":40})", t);
  ASSERT_EQ(wide.code, 200);
  EXPECT_EQ(wide.body["status"], "refused");
  EXPECT_THAT(wide.body["reason"].get<std::string>(), HasSubstr("max_amplitude_deg"));
  // A parameter out of its declared range: the component's own words, nothing sent; and on board
  // the value is unchanged (an accepted set of the same parameter answers with the value in force).
  const Http fast = post("/api/command", R"({"kind":"parameter","component":"modes","name":"max_accel_dps2","value":"99"})", t);
  ASSERT_EQ(fast.code, 200);
  EXPECT_EQ(fast.body["status"], "refused");
  EXPECT_THAT(fast.body["reason"].get<std::string>(), HasSubstr("expected 0.01..5"));
  const Http same = post("/api/command", R"({"kind":"parameter","component":"modes","name":"max_accel_dps2","value":"1"})", t);
  ASSERT_EQ(same.code, 200);
  EXPECT_EQ(same.body["status"], "accepted");
  EXPECT_EQ(same.body["value"], "1");
}

void the_dashboard_in_a_browser(const std::string& t) {
  const std::string web = kSource + "/ground/web";
  // "pc[m]": the pattern matches pcm's command line but not the test's own, which holds the pattern.
  const std::string kill_pcm = "pkill -KILL -f -- '--process pc[m] --realtime --domain " + std::string(kDomain) + " '";
  const auto r = gondola::testing::run_command("cd " + web + " && node test/dashboard.test.mjs --url '" + kPage +
                                               "/?token=" + t + "' --artifacts " + GroundStation::artifacts() +
                                               " --kill-pcm-cmd \"" + kill_pcm + "\" --budget 120");
  EXPECT_EQ(r.status, 0) << r.out << "\nground.log:\n" << read_file(GroundStation::artifacts() + "/ground.log");
}

// The recorded session back on DDS (domain 59), read by another ground: its page plots it.
void the_replayed_archive_on_the_dashboard() {
  Child ground({kGondola, "ground", "--domain", "59", "--listen", "127.0.0.1:18159", "--read-only"},
               GroundStation::artifacts() + "/ground-replay.log");
  Child replay({kGondola, "replay", GroundStation::archive(), "--domain", "59", "--from", "2"},
               GroundStation::artifacts() + "/replay.log");
  const auto r = gondola::testing::run_command("cd " + kSource + "/ground/web && node test/dashboard.test.mjs --url "
                                               "'http://127.0.0.1:18159/' --artifacts " + GroundStation::artifacts() +
                                               "/replay --skip b,c,d,e --budget 60");
  EXPECT_EQ(r.status, 0) << r.out << "\nreplay.log:\n" << read_file(GroundStation::artifacts() + "/replay.log");
}

TEST_F(GroundStation, AnOperatorsSession) {
  const std::string t = token();
  ASSERT_FALSE(t.empty()) << "no token in " << token_file();
  {
    SCOPED_TRACE("without the token");
    a_command_without_the_token_is_refused_with_403_and_not_sent();
  }
  {
    SCOPED_TRACE("malformed");
    a_malformed_command_is_refused_naming_the_member(t);
  }
  {
    SCOPED_TRACE("out of range");
    an_out_of_range_command_gets_the_components_reason_and_changes_nothing(t);
  }
  {
    SCOPED_TRACE("the browser");
    the_dashboard_in_a_browser(t);
  }
  delete ground_;  // its archive closed, complete
  ground_ = nullptr;
  {
    SCOPED_TRACE("the replay");
    the_replayed_archive_on_the_dashboard();
  }
}

}  // namespace
}  // namespace gondola

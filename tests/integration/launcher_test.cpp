// gondola launch supervises real OS processes: it stops them on SIGINT in reverse order, they die
// with it when it is killed, it applies the restart policy and reports exit statuses, and two
// launches on different DDS domains never see each other's samples.
#include <gtest/gtest.h>

#include <fcntl.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <functional>
#include <iterator>
#include <set>
#include <string>
#include <thread>
#include <vector>

#include <nlohmann/json.hpp>

namespace {

namespace fs = std::filesystem;
using namespace std::chrono_literals;
const std::string kSource = GONDOLA_SOURCE_DIR;
const std::string kGondola = GONDOLA_BIN;

struct Launch {
  pid_t pid = -1;
  std::string out;
};

Launch start_launch(const std::string& deployment, int domain, const std::string& name,
                    std::vector<std::string> extra = {},
                    const std::function<void(const std::string& out)>& prepare = {}) {
  Launch l;
  l.out = (fs::temp_directory_path() / ("gondola-launch-test-" + name + "-" + std::to_string(getpid()))).string();
  fs::remove_all(l.out);
  fs::create_directories(l.out);
  if (prepare) prepare(l.out);
  std::vector<std::string> args = {kGondola, "launch", deployment, "--domain", std::to_string(domain), "--out", l.out,
                                   "--quiet"};
  args.insert(args.end(), extra.begin(), extra.end());
  l.pid = fork();
  if (l.pid == 0) {
    const int fd = open((l.out + "/launcher.log").c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    dup2(fd, STDERR_FILENO);
    dup2(fd, STDOUT_FILENO);
    std::vector<char*> argv;
    for (auto& a : args) argv.push_back(a.data());
    argv.push_back(nullptr);
    execv(argv[0], argv.data());
    _exit(127);
  }
  return l;
}

// The children of a process, from /proc (ppid is the 4th field of /proc/PID/stat).
std::set<pid_t> children_of(pid_t parent) {
  std::set<pid_t> out;
  for (const auto& e : fs::directory_iterator("/proc")) {
    const std::string name = e.path().filename().string();
    if (name.find_first_not_of("0123456789") != std::string::npos) continue;
    std::ifstream stat(e.path() / "stat");
    std::string line;
    if (!std::getline(stat, line)) continue;
    const auto close = line.rfind(')');
    if (close == std::string::npos) continue;
    char state = 0;
    int ppid = 0;
    if (std::sscanf(line.c_str() + close + 1, " %c %d", &state, &ppid) == 2 && ppid == parent && state != 'Z')
      out.insert(static_cast<pid_t>(std::stoi(name)));
  }
  return out;
}

bool alive(pid_t pid) {
  std::ifstream stat("/proc/" + std::to_string(pid) + "/stat");
  std::string line;
  if (!std::getline(stat, line)) return false;
  const auto close = line.rfind(')');
  return close != std::string::npos && line[close + 2] != 'Z';
}

std::set<pid_t> wait_for_children(pid_t parent, std::size_t n, std::chrono::seconds timeout) {
  const auto until = std::chrono::steady_clock::now() + timeout;
  std::set<pid_t> c;
  while (std::chrono::steady_clock::now() < until) {
    c = children_of(parent);
    if (c.size() >= n) return c;
    std::this_thread::sleep_for(100ms);
  }
  return c;
}

// The launcher's exit status, or -1 if it did not end in time.
int wait_exit(pid_t pid, std::chrono::seconds timeout) {
  const auto until = std::chrono::steady_clock::now() + timeout;
  while (std::chrono::steady_clock::now() < until) {
    int status = 0;
    if (waitpid(pid, &status, WNOHANG) == pid) return WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
    std::this_thread::sleep_for(100ms);
  }
  kill(pid, SIGKILL);
  waitpid(pid, nullptr, 0);
  return -1;
}

nlohmann::json report_of(const Launch& l) {
  std::ifstream in(l.out + "/report.json");
  return in ? nlohmann::json::parse(in) : nlohmann::json();
}

bool all_gone(const std::set<pid_t>& pids, std::chrono::seconds timeout) {
  const auto until = std::chrono::steady_clock::now() + timeout;
  while (std::chrono::steady_clock::now() < until) {
    bool any = false;
    for (pid_t p : pids) any = any || alive(p);
    if (!any) return true;
    std::this_thread::sleep_for(100ms);
  }
  return false;
}

const std::string kDemo = kSource + "/deploy/demo-distributed.xml";

TEST(Launcher, SigintStopsEveryProcessCleanlyAndReportsIt) {
  Launch l = start_launch(kDemo, 201, "sigint");
  const auto kids = wait_for_children(l.pid, 2, 20s);
  ASSERT_EQ(kids.size(), 2u);
  std::this_thread::sleep_for(2s);
  kill(l.pid, SIGINT);
  EXPECT_EQ(wait_exit(l.pid, 30s), 0);
  EXPECT_TRUE(all_gone(kids, 5s));
  const auto r = report_of(l);
  ASSERT_TRUE(r.is_object());
  EXPECT_TRUE(r["all_processes_ok"].get<bool>());
  for (const char* p : {"fast", "frame"}) {
    const auto& exits = r["processes"][p]["exits"];
    ASSERT_EQ(exits.size(), 1u) << p;
    EXPECT_EQ(exits[0]["status"], "exit 0") << p;
    EXPECT_TRUE(exits[0]["stopped"].get<bool>()) << p;
    // Each process wrote its own report on the way out.
    EXPECT_TRUE(r["processes"][p]["report"].is_object()) << p;
  }
}

TEST(Launcher, ChildrenDieWithAKilledLauncher) {
  Launch l = start_launch(kDemo, 202, "sigkill");
  const auto kids = wait_for_children(l.pid, 2, 20s);
  ASSERT_EQ(kids.size(), 2u);
  kill(l.pid, SIGKILL);
  waitpid(l.pid, nullptr, 0);
  EXPECT_TRUE(all_gone(kids, 5s)) << "orphans left behind";
}

TEST(Launcher, RestartPolicyAndExitStatuses) {
  Launch l = start_launch(kSource + "/tests/data/launch/restart.xml", 203, "restart", {"--duration", "12"});
  auto kids = wait_for_children(l.pid, 2, 20s);
  ASSERT_EQ(kids.size(), 2u);
  // The filter's process is the one started second; kill it: on-failure restarts it once.
  const pid_t frame = *kids.rbegin();
  std::this_thread::sleep_for(1s);  // its participant is up
  kill(frame, SIGKILL);
  std::set<pid_t> after;
  const auto until = std::chrono::steady_clock::now() + 10s;
  while (std::chrono::steady_clock::now() < until) {
    after = children_of(l.pid);
    if (after.size() == 2 && !after.count(frame)) break;
    std::this_thread::sleep_for(100ms);
  }
  ASSERT_EQ(after.size(), 2u) << "the killed process was not restarted";
  const pid_t restarted = *after.rbegin();
  std::this_thread::sleep_for(1s);
  kill(restarted, SIGKILL);  // max_restarts = 1: this time it stays down
  const int rc = wait_exit(l.pid, 40s);
  EXPECT_EQ(rc, 1);  // a process failed
  const auto r = report_of(l);
  ASSERT_TRUE(r.is_object());
  const auto& f = r["processes"]["frame"];
  EXPECT_EQ(f["restarts"].get<int>(), 1);
  ASSERT_EQ(f["exits"].size(), 2u);
  EXPECT_EQ(f["exits"][0]["status"], "killed by SIGKILL");
  EXPECT_EQ(f["exits"][1]["status"], "killed by SIGKILL");
  EXPECT_FALSE(f["ok"].get<bool>());
  EXPECT_TRUE(r["processes"]["fast"]["ok"].get<bool>());
}

// A restarted flight computer has lost what it was doing: after its back-off it comes back with
// the components that have a safe state in it (the modes asking for 0 deg/s in stop, pivot and
// elevation idle), does not replay the scenario, and its report says so.
TEST(Launcher, ARestartedFlightComputerComesBackInSafeAfterItsBackOff) {
  Launch l = start_launch(kSource + "/deploy/sim-distributed.xml", 212, "restart-safe",
                          {"--duration", "12", "--scenario", "sine-scan-short"});
  auto kids = wait_for_children(l.pid, 3, 20s);
  ASSERT_EQ(kids.size(), 3u);
  std::this_thread::sleep_for(4s);  // scanning
  const pid_t pcm = *std::next(kids.begin());  // started second, after acs
  kill(pcm, SIGKILL);
  EXPECT_EQ(wait_exit(l.pid, 60s), 0);  // its restart ran to the end
  const auto r = report_of(l);
  ASSERT_TRUE(r.is_object());
  const auto& p = r["processes"]["pcm"];
  EXPECT_EQ(p["restarts"].get<int>(), 1) << p.dump();
  ASSERT_GE(p["exits"].size(), 1u);
  EXPECT_EQ(p["exits"][0]["status"], "killed by SIGKILL");
  EXPECT_DOUBLE_EQ(p["exits"][0].value("restart_in_s", 0.0), 0.5);
  const auto& restart = p["report"]["restart"];
  EXPECT_EQ(restart["number"].get<int>(), 1) << p["report"].dump();
  EXPECT_EQ(restart["started_in_safe"], nlohmann::json::array({"modes", "pivot", "el"}));
  for (const char* c : {"modes", "pivot", "el"}) EXPECT_EQ(p["report"]["components"][c]["state"], "safe") << c;
  EXPECT_EQ(p["report"]["components"]["sky"]["state"], "running");
  std::ifstream in(l.out + "/launcher.log");
  const std::string log((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  EXPECT_NE(log.find("pcm ended (killed by SIGKILL); restart 1 of 3 in 0.5 s, in safe"), std::string::npos) << log;
}

// A stop asked for while a restart waits its pause wins: no process is started after SIGINT.
// The filter's process fails at once here (its --out is a file, not a directory), and SIGINT is
// sent as soon as the launcher says it will restart it.
TEST(Launcher, NoProcessIsStartedAfterTheStopRequest) {
  Launch l = start_launch(kSource + "/tests/data/launch/restart.xml", 206, "stop-in-restart", {"--duration", "60"},
                          [](const std::string& out) { std::ofstream(out + "/frame") << "not a directory\n"; });
  const auto until = std::chrono::steady_clock::now() + 20s;
  std::string log;
  while (std::chrono::steady_clock::now() < until && log.find("frame ended (exit 2); restart 1 of 1") == std::string::npos) {
    std::this_thread::sleep_for(10ms);
    std::ifstream in(l.out + "/launcher.log");
    log.assign(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
  }
  ASSERT_NE(log.find("frame ended (exit 2); restart 1 of 1"), std::string::npos) << log;
  kill(l.pid, SIGINT);
  EXPECT_EQ(wait_exit(l.pid, 30s), 1);  // the filter's process failed
  const auto r = report_of(l);
  ASSERT_TRUE(r.is_object());
  const auto& f = r["processes"]["frame"];
  EXPECT_EQ(f["restarts"].get<int>(), 0);
  ASSERT_EQ(f["exits"].size(), 1u) << f.dump();
  EXPECT_EQ(f["exits"][0]["status"], "exit 2");
  EXPECT_TRUE(r["processes"]["fast"]["exits"].back()["stopped"].get<bool>());
}

TEST(Launcher, TwoLaunchesOnDifferentDomainsDoNotInterfere) {
  Launch a = start_launch(kDemo, 204, "domain-a", {"--duration", "6"});
  Launch b = start_launch(kDemo, 205, "domain-b", {"--duration", "6"});
  EXPECT_EQ(wait_exit(a.pid, 60s), 0);
  EXPECT_EQ(wait_exit(b.pid, 60s), 0);
  for (const Launch* l : {&a, &b}) {
    const auto r = report_of(*l);
    ASSERT_TRUE(r.is_object());
    uint64_t sent = 0, received = 0;
    for (const auto& t : r["processes"]["fast"]["report"]["dds"])
      if (t["topic"] == "source/out") sent = t["samples"];
    for (const auto& t : r["processes"]["frame"]["report"]["dds"])
      if (t["topic"] == "source/out") received = t["samples"];
    EXPECT_GT(received, 0u);
    // One writer's worth: had the other launch's source been seen too, about twice as many.
    EXPECT_LE(received, sent) << l->out;
  }
}

}  // namespace

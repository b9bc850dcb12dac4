// Simulated time across processes (gondola launch --sim-time, docs/lockstep.md): three processes
// in lockstep over DDS give the numbers of the single-process run of the same graph bit for bit,
// two such runs give the same, a process killed mid-run stops the others with its name and
// leaves no result, and two runs on one domain refuse each other. DDS domains 214 (comparisons),
// 215 (the killed process) and 216 (two runs).
#include <gtest/gtest.h>

#include <fcntl.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <map>
#include <string>
#include <thread>
#include <vector>

#include <nlohmann/json.hpp>

#include "tests/command_line.hpp"

namespace {

namespace fs = std::filesystem;
using namespace std::chrono_literals;
using gondola::testing::run_command;
const std::string kSource = GONDOLA_SOURCE_DIR;
const std::string kGondola = GONDOLA_BIN;
const std::string kDistributed = kSource + "/deploy/sim-distributed.xml";

fs::path scratch(const std::string& name) {
  const fs::path p = fs::temp_directory_path() / ("gondola-lockstep-test-" + name + "-" + std::to_string(getpid()));
  fs::remove_all(p);
  return p;
}

nlohmann::json read_json(const fs::path& p) {
  std::ifstream in(p);
  return in ? nlohmann::json::parse(in) : nlohmann::json();
}

std::string read_file(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  return std::string(std::istreambuf_iterator<char>(in), {});
}

// The closed-loop numbers of a report, and the bytes of its figures.
struct Result {
  nlohmann::json az, el, scorer;
  std::map<std::string, std::string> figures;
};

Result result_of(const fs::path& dir, const nlohmann::json& report, const nlohmann::json& scorer_report) {
  Result r{report.value("az", nlohmann::json()), report.value("el", nlohmann::json()),
           scorer_report["components"].value("scorer", nlohmann::json()), {}};
  for (const char* f : {"az_rate.png", "rate_vs_az.png", "rw_speed.png", "elevation.png", "pointing.png"})
    r.figures[f] = read_file(dir / f);
  return r;
}

Result single_process(const std::string& scenario, const std::string& duration) {
  const fs::path out = scratch("single-" + scenario);
  const auto run = run_command(kGondola + " run " + kSource + "/deploy/sim.xml --scenario " + scenario +
                               " --duration " + duration + " --quiet --out " + out.string() + " > /dev/null");
  EXPECT_EQ(run.status, 0) << run.out;
  const nlohmann::json report = read_json(out / "report.json");
  return result_of(out, report, report);
}

Result lockstep(const std::string& scenario, const std::string& duration, const std::string& name) {
  const fs::path out = scratch(name);
  const auto launch = run_command(kGondola + " launch " + kDistributed + " --sim-time --scenario " + scenario +
                                  " --duration " + duration + " --domain 214 --quiet --out " + out.string());
  EXPECT_EQ(launch.status, 0) << launch.out;
  const nlohmann::json report = read_json(out / "report.json");
  EXPECT_EQ(report.value("executor", ""), "simulated, in lockstep");
  const nlohmann::json acs = report["processes"]["acs"]["report"];
  EXPECT_GT(acs["lockstep"]["frames_received"].get<int>(), 100);  // it did go through DDS
  return result_of(out / "acs", report, acs);
}

void expect_identical(const Result& a, const Result& b, const std::string& what) {
  EXPECT_EQ(a.az, b.az) << what;
  EXPECT_EQ(a.el, b.el) << what;
  EXPECT_EQ(a.scorer, b.scorer) << what;
  for (const auto& [name, bytes] : a.figures) {
    EXPECT_FALSE(bytes.empty()) << what << ": " << name;
    EXPECT_TRUE(bytes == b.figures.at(name)) << what << ": " << name << " differs";
  }
}

TEST(Lockstep, ThreeProcessesGiveTheSingleProcessNumbersBitForBitAndAgainOnARerun) {
  const Result one = single_process("sine-scan-short", "60");
  ASSERT_TRUE(one.az.is_object());
  ASSERT_GT(one.az["scored_frames"].get<double>(), 1000);
  EXPECT_LT(one.az["rate_err_rms_dps"].get<double>(), 0.02);  // a real closed loop, not an empty report
  const Result first = lockstep("sine-scan-short", "60", "first");
  const Result second = lockstep("sine-scan-short", "60", "second");
  expect_identical(one, first, "gondola run deploy/sim.xml vs launch --sim-time");
  expect_identical(first, second, "two launches --sim-time");
}

TEST(Lockstep, ElevationStepsAcrossProcessesAreTheSingleProcessOnes) {
  const Result one = single_process("el-steps", "60");
  ASSERT_TRUE(one.el.is_object());
  expect_identical(one, lockstep("el-steps", "60", "el-steps"), "el-steps");
}

TEST(Lockstep, TwoRunsOnOneDomainRefuseEachOtherRatherThanMix) {
  const fs::path a = scratch("same-domain-a"), b = scratch("same-domain-b");
  const std::string launch = kGondola + " launch " + kDistributed +
                             " --sim-time --scenario sine-scan-short --duration 60 --domain 216 --out ";
  gondola::testing::BackgroundCommand first(launch + a.string() + " > " + a.string() + ".log 2>&1");
  const auto second = run_command(launch + b.string());
  EXPECT_NE(first.wait(), 0);
  EXPECT_EQ(second.status, 1) << second.out;
  EXPECT_NE(second.out.find("a second process named"), std::string::npos) << second.out;
  EXPECT_NE(read_file(a.string() + ".log").find("a second process named"), std::string::npos);
  EXPECT_FALSE(read_json(b / "report.json").contains("az"));
}

// One process of the run, started by hand as on a host of its own, stderr to a file.
struct Started {
  pid_t pid = -1;
  fs::path log;
};

Started start_process(const std::string& process, const fs::path& out) {
  Started s;
  fs::create_directories(out);
  s.log = out / (process + ".log");
  s.pid = fork();
  if (s.pid == 0) {
    const int fd = open(s.log.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    dup2(fd, STDERR_FILENO);
    const int devnull = open("/dev/null", O_WRONLY);
    dup2(devnull, STDOUT_FILENO);
    execl(kGondola.c_str(), kGondola.c_str(), "run", kDistributed.c_str(), "--process", process.c_str(), "--sim-time",
          "--scenario", "sine-scan", "--duration", "300", "--domain", "215", "--out", (out / process).c_str(),
          static_cast<char*>(nullptr));
    _exit(127);
  }
  return s;
}

// Its exit status, or -1 (then killed) if it did not end within the test's patience.
int wait_exit(pid_t pid, std::chrono::seconds patience) {
  const auto until = std::chrono::steady_clock::now() + patience;
  while (std::chrono::steady_clock::now() < until) {
    int status = 0;
    if (waitpid(pid, &status, WNOHANG) == pid) return WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
    std::this_thread::sleep_for(20ms);
  }
  kill(pid, SIGKILL);
  waitpid(pid, nullptr, 0);
  return -1;
}

TEST(Lockstep, AKilledProcessStopsTheOthersWithItsNameAndNoResult) {
  const fs::path out = scratch("killed");
  std::map<std::string, Started> p;
  for (const char* name : {"acs", "pcm", "monitor"}) p[name] = start_process(name, out);
  struct KillLeftovers {  // however the test ends, none is left running
    std::map<std::string, Started>& p;
    ~KillLeftovers() {
      for (auto& [name, s] : p)
        if (s.pid > 0 && kill(s.pid, SIGKILL) == 0) waitpid(s.pid, nullptr, 0);
    }
  } leftovers{p};
  // Running once all three have joined (the 300 s scenario takes about 20 s here: time to spare).
  const auto joined_by = std::chrono::steady_clock::now() + 60s;
  auto joined = [&] {
    for (const auto& [name, s] : p)
      if (read_file(s.log).find("every process joined") == std::string::npos) return false;
    return true;
  };
  std::string ended_early;
  while (!joined() && ended_early.empty() && std::chrono::steady_clock::now() < joined_by) {
    std::this_thread::sleep_for(50ms);
    for (auto& [name, s] : p) {
      int status = 0;
      if (s.pid > 0 && waitpid(s.pid, &status, WNOHANG) == s.pid) {
        ended_early += name + " ended (status " + std::to_string(status) + ") ";
        s.pid = -1;
      }
    }
  }
  ASSERT_TRUE(ended_early.empty()) << ended_early << read_file(p["acs"].log) << read_file(p["pcm"].log);
  ASSERT_TRUE(joined()) << read_file(p["acs"].log) << read_file(p["pcm"].log) << read_file(p["monitor"].log);
  std::this_thread::sleep_for(1s);
  kill(p["pcm"].pid, SIGKILL);
  const auto killed_at = std::chrono::steady_clock::now();
  EXPECT_EQ(wait_exit(p["pcm"].pid, 10s), 128 + SIGKILL);
  p["pcm"].pid = -1;
  for (const char* name : {"acs", "monitor"}) {
    EXPECT_EQ(wait_exit(p[name].pid, 30s), 1) << name;
    p[name].pid = -1;
    const double stopped_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - killed_at).count();
    std::printf("%s stopped %.2f s after pcm was killed\n", name, stopped_s);  // measured, not asserted
    const std::string log = read_file(p[name].log);
    EXPECT_NE(log.find("process 'pcm' was lost"), std::string::npos) << name << ": " << log;
    const nlohmann::json report = read_json(out / name / "report.json");
    EXPECT_NE(report["lockstep"].value("error", "").find("'pcm'"), std::string::npos) << report.dump(2);
    EXPECT_EQ(report.value("result", ""), "none: the lockstep run did not reach its end");
    EXPECT_FALSE(report.contains("az")) << name << " claims a result";
  }
}

TEST(Lockstep, TheLauncherStopsTheRunWhenAProcessDiesAndReportsNoResult) {
  const fs::path out = scratch("launch-killed");
  fs::create_directories(out);
  const pid_t launcher = fork();
  if (launcher == 0) {
    const int fd = open((out / "launcher.log").c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    dup2(fd, STDERR_FILENO);
    dup2(fd, STDOUT_FILENO);
    execl(kGondola.c_str(), kGondola.c_str(), "launch", kDistributed.c_str(), "--sim-time", "--scenario", "sine-scan",
          "--duration", "300", "--domain", "215", "--out", out.c_str(), static_cast<char*>(nullptr));
    _exit(127);
  }
  // pcm's pid from the launcher's first line, once every process has joined.
  pid_t pcm = -1;
  const auto until = std::chrono::steady_clock::now() + 60s;
  while (std::chrono::steady_clock::now() < until) {
    const std::string log = read_file(out / "launcher.log");
    const auto at = log.find("pcm (pid ");
    if (at != std::string::npos && log.find("[monitor] gondola: lockstep: every process joined") != std::string::npos &&
        log.find("[acs] gondola: lockstep: every process joined") != std::string::npos) {
      pcm = std::stoi(log.substr(at + 9));
      break;
    }
    std::this_thread::sleep_for(50ms);
  }
  ASSERT_GT(pcm, 0) << read_file(out / "launcher.log");
  std::this_thread::sleep_for(1s);
  kill(pcm, SIGKILL);
  EXPECT_EQ(wait_exit(launcher, 60s), 1);
  const std::string log = read_file(out / "launcher.log");
  EXPECT_NE(log.find("pcm ended (killed by SIGKILL); the lockstep run cannot go on without it"), std::string::npos)
      << log;
  const nlohmann::json report = read_json(out / "report.json");
  EXPECT_FALSE(report["all_processes_ok"].get<bool>());
  EXPECT_EQ(report.value("result", ""), "none: a process of the lockstep run failed");
  EXPECT_FALSE(report.contains("az")) << "the merged report claims a result";
  EXPECT_FALSE(report["processes"]["acs"]["report"].contains("az")) << "acs's report claims a result";
}

}  // namespace

#include "soak/soak_run.hpp"

#include <fcntl.h>
#include <sched.h>
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <atomic>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <mutex>
#include <set>
#include <thread>

#include "runtime/clock.hpp"
#include "runtime/dds/tools.hpp"
#include "runtime/parameter.hpp"
#include "runtime/process/deployment_check.hpp"
#include "runtime/process/report_json.hpp"
#include "runtime/process/runner.hpp"
#include "sim/closed_loop/scenario_file.hpp"
#include "soak/analysis.hpp"
#include "soak/fault_plan.hpp"
#include "soak/host_stall_probe.hpp"
#include "soak/figure.hpp"
#include "soak/rogue.hpp"
#include "soak/signals.hpp"
#include "soak/two_hosts.hpp"

extern char** environ;

namespace gondola::soak {
namespace {

namespace fs = std::filesystem;

double now_s() { return static_cast<double>(monotonic_ns()) * 1e-9; }
// Sleeps, but returns early on Ctrl-C or SIGTERM (process::stop_requested).
void sleep_s(double s) {
  const double until = now_s() + s;
  while (!process::stop_requested() && now_s() < until)
    std::this_thread::sleep_for(std::chrono::duration<double>(std::min(0.05, until - now_s())));
}

// A child with its output in a log file.
class Child {
 public:
  Child(const std::vector<std::string>& argv, const std::string& log) {
    posix_spawn_file_actions_t actions;
    posix_spawn_file_actions_init(&actions);
    posix_spawn_file_actions_addopen(&actions, STDOUT_FILENO, log.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    posix_spawn_file_actions_adddup2(&actions, STDOUT_FILENO, STDERR_FILENO);
    posix_spawn_file_actions_addopen(&actions, STDIN_FILENO, "/dev/null", O_RDONLY, 0);
    std::vector<char*> args;
    for (const auto& a : argv) args.push_back(const_cast<char*>(a.c_str()));
    args.push_back(nullptr);
    const int e = posix_spawn(&pid_, args[0], &actions, nullptr, args.data(), environ);
    posix_spawn_file_actions_destroy(&actions);
    if (e != 0) throw std::runtime_error("cannot start " + argv[0] + ": " + std::strerror(e));
  }
  ~Child() {
    if (pid_ > 0) {
      ::kill(pid_, SIGTERM);
      wait_for(10);
      if (pid_ > 0) {
        ::kill(pid_, SIGKILL);
        wait_for(5);
      }
    }
  }
  Child(const Child&) = delete;
  Child& operator=(const Child&) = delete;
  // Waits up to timeout_s for it to end; true if it has.
  bool wait_for(double timeout_s) {
    const double until = now_s() + timeout_s;
    while (pid_ > 0) {
      int status = 0;
      if (waitpid(pid_, &status, WNOHANG) == pid_) {
        pid_ = -1;
        status_ = status;
        return true;
      }
      if (now_s() > until) return false;
      sleep_s(0.05);
    }
    return true;
  }
  int status() const { return status_; }

 private:
  pid_t pid_ = -1;
  int status_ = 0;
};

std::vector<std::string> cmdline_of(const fs::path& dir) {
  std::ifstream in(dir / "cmdline", std::ios::binary);
  std::vector<std::string> words;
  std::string w;
  while (std::getline(in, w, '\0')) words.push_back(w);
  return words;
}

// The pid of `gondola run ... --process NAME ... --domain D` (a launcher's child), or -1.
pid_t find_process(const std::string& name, int domain) {
  const std::string d = std::to_string(domain);
  std::error_code ec;
  for (const auto& e : fs::directory_iterator("/proc", ec)) {
    const std::string pid = e.path().filename().string();
    if (pid.find_first_not_of("0123456789") != std::string::npos) continue;
    const auto w = cmdline_of(e.path());
    bool is_run = false, is_name = false, is_domain = false;
    for (std::size_t i = 0; i + 1 < w.size(); ++i) {
      is_run = is_run || w[i] == "run";
      is_name = is_name || (w[i] == "--process" && w[i + 1] == name);
      is_domain = is_domain || (w[i] == "--domain" && w[i + 1] == d);
    }
    if (is_run && is_name && is_domain) return static_cast<pid_t>(std::stol(pid));
  }
  return -1;
}

long rss_kib(pid_t pid) {
  std::ifstream in("/proc/" + std::to_string(pid) + "/status");
  std::string line;
  while (std::getline(in, line))
    if (line.rfind("VmRSS:", 0) == 0) return std::stol(line.substr(6));
  return -1;
}

// Every 2 s, the resident memory of each process of the deployment, by pid.
class RssSampler {
 public:
  RssSampler(std::vector<std::string> processes, int domain, double t0)
      : processes_(std::move(processes)), domain_(domain), t0_(t0), thread_([this] { loop(); }) {}
  ~RssSampler() { stop(); }
  void stop() {
    done_ = true;
    if (thread_.joinable()) thread_.join();
  }
  nlohmann::json samples() {
    std::lock_guard<std::mutex> lock(mutex_);
    return samples_;
  }

 private:
  void loop() {
    while (!done_) {
      for (const auto& p : processes_) {
        const pid_t pid = find_process(p, domain_);
        const long kib = pid > 0 ? rss_kib(pid) : -1;
        if (kib < 0) continue;
        std::lock_guard<std::mutex> lock(mutex_);
        samples_.push_back({{"t_s", now_s() - t0_}, {"process", p}, {"pid", pid}, {"rss_kib", kib}});
      }
      for (int i = 0; i < 20 && !done_; ++i) sleep_s(0.1);
    }
  }
  std::vector<std::string> processes_;
  int domain_;
  double t0_;
  std::atomic<bool> done_{false};
  std::mutex mutex_;
  nlohmann::json samples_ = nlohmann::json::array();
  std::thread thread_;
};

struct Run {
  const SoakOptions& o;
  DeploymentSpec spec;
  closed_loop::Scenario scenario;
  std::vector<Fault> faults;
  TwoHosts* hosts = nullptr;
  std::map<std::string, int> side_of_host;  // deployment host -> namespace
  double t0 = 0;
  std::unique_ptr<dds::Commander> ground;

  void say(const char* fmt, ...) __attribute__((format(printf, 2, 3))) {
    if (o.quiet) return;
    std::fprintf(stderr, "[soak %7.1f s] ", now_s() - t0);
    va_list args;
    va_start(args, fmt);
    std::vfprintf(stderr, fmt, args);
    va_end(args);
    std::fprintf(stderr, "\n");
  }

  std::string component_of_type(const std::string& type) const {
    for (const auto& p : spec.processes)
      for (const auto& t : p.tasks)
        for (const auto& c : t.components)
          if (c.type == type) return c.name;
    return {};
  }

  // The ground's part after a restart: every component of the process out of safe, and the scan
  // commanded again. Returns what it did.
  nlohmann::json command_again(const std::string& process, pid_t old_pid) {
    nlohmann::json actions = nlohmann::json::array();
    const double until = now_s() + 40;
    pid_t pid = -1;
    while (now_s() < until && ((pid = find_process(process, o.domain)) <= 0 || pid == old_pid)) sleep_s(0.05);
    if (pid <= 0 || pid == old_pid) {
      actions.push_back({{"action", "wait for restart"}, {"outcome", "not restarted within 40 s"}});
      return actions;
    }
    actions.push_back({{"action", "restarted"}, {"t_s", now_s() - t0}, {"pid", pid}});
    const std::string modes = component_of_type("ObservingModes");
    for (const auto& t : spec.find_process(process)->tasks)
      for (const auto& c : t.components) {
        // A restarted process puts the components that have a safe state in it; they wait there.
        if (!o.registry->create(c.type, c.name)->has_safe_state()) continue;
        dds::CommandOutcome r;
        while (now_s() < until) {
          r = ground->set_parameter(c.name, std::string(kResumeCommand), "", 1.0);
          if (r.status != dds::CommandOutcome::Status::timeout) break;
        }
        if (r.status == dds::CommandOutcome::Status::accepted)
          actions.push_back({{"action", "resume " + c.name}, {"t_s", now_s() - t0}, {"outcome", "accepted"}});
        else if (r.status == dds::CommandOutcome::Status::timeout)
          actions.push_back({{"action", "resume " + c.name}, {"t_s", now_s() - t0}, {"outcome", "no answer: " + r.reason}});
      }
    // The scan again after any restart, as the operator would after a process came back: a
    // restarted ACS restarts the simulated plant at rest at the scenario's initial azimuth, the
    // scan's left end, where the running scan was once seen stuck for 50 s (docs/soak.md).
    if (!scenario.commands.empty()) {
      // A restarted flight computer has no pointing solution until its first star camera fix
      // (the gondola at rest: within a second or two); the modes refuse a scan until then, and
      // the ground tries again, as an operator would on that reason (and on no other).
      msg::ModeCommand cmd = scenario.commands.back().command;
      dds::CommandOutcome r;
      int waited_for_pointing = 0;
      while (now_s() < until) {
        r = ground->send(modes, "command", cmd, 2.0);
        if (r.status == dds::CommandOutcome::Status::timeout) continue;
        if (r.status == dds::CommandOutcome::Status::accepted || r.reason.find("pointing solution") == std::string::npos)
          break;
        ++waited_for_pointing;
        sleep_s(0.5);
      }
      nlohmann::json action = {{"action", "command the scan again"}, {"t_s", now_s() - t0},
                               {"outcome", r.status == dds::CommandOutcome::Status::accepted ? "accepted" : "refused: " + r.reason}};
      if (waited_for_pointing > 0) action["refused_for_no_pointing_solution"] = waited_for_pointing;
      actions.push_back(action);
    }
    return actions;
  }

  nlohmann::json inject(const Fault& f) {
    nlohmann::json rec = {{"fault", f.label()}, {"kind", kind_name(f.kind)}, {"planned_s", f.at_s},
                          {"where", f.where.str()}};
    if (!f.process.empty()) rec["process"] = f.process;
    rec["injected_s"] = now_s() - t0;
    switch (f.kind) {
      case FaultKind::kill: {
        const pid_t pid = find_process(f.process, o.domain);
        rec["pid"] = pid;
        if (pid <= 0 || ::kill(pid, SIGKILL) != 0) {
          rec["error"] = "no running process " + f.process;
          break;
        }
        rec["ground"] = command_again(f.process, pid);
        // The fault ends when the process is back (the ground's part after that is recovery).
        rec["ended_s"] = rec["ground"].empty() || !rec["ground"][0].contains("t_s") ? now_s() - t0 : rec["ground"][0]["t_s"].get<double>();
        break;
      }
      case FaultKind::stop: {
        const pid_t pid = find_process(f.process, o.domain);
        rec["pid"] = pid;
        if (pid <= 0 || ::kill(pid, SIGSTOP) != 0) {
          rec["error"] = "no running process " + f.process;
          break;
        }
        sleep_s(f.for_s);
        ::kill(pid, SIGCONT);
        rec["ended_s"] = now_s() - t0;
        break;
      }
      case FaultKind::link_down:
        hosts->set_link(false);
        sleep_s(f.for_s);
        hosts->set_link(true);
        rec["ended_s"] = now_s() - t0;
        break;
      case FaultKind::packet_loss:
        hosts->set_loss(f.percent);
        sleep_s(f.for_s);
        hosts->set_loss(0);
        rec["ended_s"] = now_s() - t0;
        break;
      case FaultKind::rogue: {
        rec["rogue"] = send_rogue_commands(*ground, spec, f.count, static_cast<uint64_t>(f.at_s * 1000) + 1);
        rec["ended_s"] = now_s() - t0;
        break;
      }
    }
    return rec;
  }
};

nlohmann::json read_lines(const std::string& path) {
  nlohmann::json lines = nlohmann::json::array();
  std::ifstream in(path);
  std::string line;
  while (std::getline(in, line)) {
    auto j = nlohmann::json::parse(line, nullptr, false);
    if (!j.is_discarded()) lines.push_back(std::move(j));
  }
  return lines;
}

nlohmann::json read_json(const std::string& path) {
  std::ifstream in(path);
  if (!in) return nullptr;
  auto j = nlohmann::json::parse(in, nullptr, false);
  return j.is_discarded() ? nlohmann::json() : j;
}

}  // namespace

nlohmann::json run_soak(const SoakOptions& o) {
  if (geteuid() != 0) throw SoakSetupError("gondola soak needs root: it makes network namespaces (ip netns) and drops packets (nft)");
  for (const char* tool : {"/usr/sbin/ip", "/usr/sbin/nft", "/usr/bin/unshare"})
    if (access(tool, X_OK) != 0)
      throw SoakSetupError(std::string(tool) + " is missing: make deps installs iproute2, nftables and util-linux");
  Run run{o, process::load_checked_deployment(o.deployment_file, *o.registry), {}, {}, nullptr, {}, 0, nullptr};
  run.scenario = closed_loop::load_scenario(closed_loop::resolve_scenario(o.scenario, o.deployment_file));
  closed_loop::check_scenario(run.scenario, run.spec, *o.registry);
  closed_loop::check_scenario_for_real_time(run.scenario);
  run.faults = schedule(load_fault_plan(o.faults_file), run.spec, o.duration_s);

  // The deployment's first host alone on one side, every other host on the second (the ground's).
  std::vector<std::string> host_names;
  for (const auto& p : run.spec.processes)
    if (std::find(host_names.begin(), host_names.end(), p.host) == host_names.end()) host_names.push_back(p.host);
  if (host_names.size() < 2)
    throw SoakSetupError(o.deployment_file + ": every process is on host '" + host_names.front() +
                         "'; a soak needs processes on two hosts at least (the process attribute host)");
  for (std::size_t i = 0; i < host_names.size(); ++i) run.side_of_host[host_names[i]] = i == 0 ? 0 : 1;

  process::install_stop_handlers();  // Ctrl-C: the launchers are stopped and the namespaces removed
  TwoHosts hosts(o.domain);
  run.hosts = &hosts;
  fs::create_directories(o.out_dir);
  const std::string bin = o.gondola_bin;
  const std::string domain = std::to_string(o.domain);
  char duration[32];
  std::snprintf(duration, sizeof duration, "%.9g", o.duration_s);
  run.t0 = now_s();
  std::vector<std::unique_ptr<Child>> launchers, watchers;
  // Two computers share this machine's CPUs: the second host and the soak's own processes keep to
  // CPU 0, so that the first host's real-time CPUs stay its own, as on separate machines.
  const std::string second_cpus = std::thread::hardware_concurrency() > 1 ? "0" : "";
  for (const auto& h : host_names) {
    const int side = run.side_of_host[h];
    const std::string hostname = side == 0 ? "soak-" + h : "soak-ground";
    launchers.push_back(std::make_unique<Child>(
        hosts.on_host(side, hostname,
                      {bin, "launch", o.deployment_file, "--host", h, "--domain", domain, "--scenario", o.scenario,
                       "--duration", duration, "--out", o.out_dir + "/" + h},
                      side == 0 ? "" : second_cpus),
        o.out_dir + "/" + h + ".log"));
  }
  char watch_s[32];
  std::snprintf(watch_s, sizeof watch_s, "%.9g", o.duration_s + 5);
  for (int side = 0; side < 2; ++side)
    watchers.push_back(std::make_unique<Child>(
        hosts.on_host(side, side == 0 ? "soak-" + host_names[0] : "soak-ground",
                      {bin, "soak", "watch", "--domain", domain, "--duration", watch_s, "--out",
                       o.out_dir + "/watch-" + std::to_string(side) + ".jsonl"},
                      second_cpus),
        o.out_dir + "/watch-" + std::to_string(side) + ".log"));
  std::vector<std::string> names;
  for (const auto& p : run.spec.processes) names.push_back(p.name);
  RssSampler rss(names, o.domain, run.t0);
  HostStallProbe host(run.t0);

  // This process is the ground from here on: its commands leave from the second host.
  hosts.enter(1);
  if (!second_cpus.empty()) {
    cpu_set_t cpus;
    CPU_ZERO(&cpus);
    CPU_SET(0, &cpus);
    sched_setaffinity(0, sizeof cpus, &cpus);
  }
  run.ground = std::make_unique<dds::Commander>(dds::Domain(o.domain));
  run.say("%zu faults over %.0f s on domain %d; hosts: %s alone, the rest beside the ground", run.faults.size(),
          o.duration_s, o.domain, host_names[0].c_str());
  nlohmann::json records = nlohmann::json::array();
  for (const Fault& f : run.faults) {
    sleep_s(run.t0 + f.at_s - now_s());
    if (process::stop_requested()) break;
    run.say("%s", f.label().c_str());
    records.push_back(run.inject(f));
  }
  if (process::stop_requested()) throw std::runtime_error("interrupted: the deployment is stopped, nothing analysed");
  run.say("faults done; the run ends at %.0f s", o.duration_s);
  for (auto& l : launchers) l->wait_for(std::max(0.0, run.t0 + o.duration_s - now_s()) + 60);
  for (auto& w : watchers) w->wait_for(15);
  rss.stop();
  host.stop();

  // What the analysis reads besides the watchers' lines and launchers' reports, kept so that
  // `gondola soak analyse DIR` can read it again.
  nlohmann::json log = {{"deployment", o.deployment_file}, {"faults_file", o.faults_file}, {"scenario", o.scenario},
                        {"dds_domain", o.domain}, {"duration_s", o.duration_s}, {"t0", run.t0},
                        {"faults", records}, {"rss", rss.samples()}, {"host_stalls", host.stalls()},
                        {"hosts", host_names},
                        {"scan_period_s", scan_period_s(run.scenario)}};
  process::write_json(o.out_dir, "soak-log.json", log);
  nlohmann::json report = analyse_soak_dir(o.out_dir, *o.registry);
  return report;
}

nlohmann::json analyse_soak_dir(const std::string& dir, const Registry& registry) {
  const nlohmann::json log = read_json(dir + "/soak-log.json");
  if (!log.is_object()) throw std::runtime_error(dir + "/soak-log.json: missing or not JSON (is " + dir + " a soak's output?)");
  const DeploymentSpec spec = process::load_checked_deployment(log["deployment"].get<std::string>(), registry);
  SoakInputs in;
  in.spec = &spec;
  in.t0 = log["t0"].get<double>();
  in.duration_s = log["duration_s"].get<double>();
  in.faults = log["faults"];
  in.rss = log["rss"];
  in.host_stalls = log.value("host_stalls", nlohmann::json::array());
  in.scan_period_s = log["scan_period_s"].get<double>();
  for (int side = 0; side < 2; ++side) in.watch[side] = read_lines(dir + "/watch-" + std::to_string(side) + ".jsonl");
  const auto hosts = log["hosts"].get<std::vector<std::string>>();
  for (const auto& p : spec.processes)
    in.side_of_process[p.name] = !hosts.empty() && p.host == hosts.front() ? 0 : 1;
  for (const auto& h : hosts) in.launches[h] = read_json(dir + "/" + h + "/report.json");
  nlohmann::json report = analyse(in);
  for (const char* k : {"deployment", "faults_file", "scenario", "dds_domain", "duration_s"}) report[k] = log[k];
  write_soak_figure(in, report, dir + "/soak.png");
  report["figure"] = dir + "/soak.png";
  std::ofstream(dir + "/table.txt") << summary_text(report);
  process::write_json(dir, "report.json", report);
  return report;
}

}  // namespace gondola::soak

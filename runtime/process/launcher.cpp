#include "runtime/process/launcher.hpp"

#include <fcntl.h>
#include <poll.h>
#include <signal.h>
#include <sys/prctl.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <optional>
#include <thread>
#include <vector>

#include "runtime/process/child_process.hpp"
#include "runtime/process/deployment_check.hpp"
#include "runtime/registry.hpp"
#include "runtime/process/report_json.hpp"
#include "runtime/process/runner.hpp"
#include "runtime/process/timing_reference.hpp"
#include "runtime/dds/security.hpp"
#include "runtime/assembly.hpp"
#include "runtime/cpu_placement.hpp"
#include "runtime/deployment.hpp"
#include "runtime/fixed_text.hpp"

namespace gondola::process {

namespace {

using Clock = std::chrono::steady_clock;
constexpr double kBackstopS = 30.0;

struct Child {
  const ProcessSpec* spec = nullptr;
  pid_t pid = -1;
  int stderr_fd = -1;
  std::string partial;  // an unfinished stderr line
  int restarts = 0;
  bool running = false;
  int last_status = 0;  // from waitpid
  std::optional<std::chrono::steady_clock::time_point> restart_at;  // a restart waiting out its back-off
  std::vector<nlohmann::json> exits;
};

// The pause before restart n (1, 2, ...): 0.5 s, doubling, at most 8 s, so that a process that
// fails at once does not spin, while the launcher goes on watching the others.
double backoff_s(int n) { return std::min(8.0, 0.5 * static_cast<double>(1 << std::min(n - 1, 4))); }

bool failed(int status) { return !WIFEXITED(status) || WEXITSTATUS(status) != 0; }

// Read once, at the first start: once the executable is replaced on disk (a rebuild during a
// run), /proc/self/exe names "<path> (deleted)" and every restart after that failed (exit 127).
std::string self_exe() {
  static const std::string path = [] {
    std::error_code ec;
    auto p = std::filesystem::read_symlink("/proc/self/exe", ec);
    return ec ? std::string("gondola") : p.string();
  }();
  return path;
}

std::vector<std::string> child_args(const LaunchOptions& o, const ProcessSpec& p, int domain, int restart) {
  std::vector<std::string> a = {self_exe(), "run", o.deployment_file, "--process", p.name,
                                o.sim_time ? "--sim-time" : "--realtime", "--domain", std::to_string(domain),
                                "--out", (std::filesystem::path(o.out_dir) / p.name).string()};
  if (o.duration_s && o.sim_time) {
    char buf[64];
    std::snprintf(buf, sizeof buf, "%.17g", *o.duration_s);  // simulated: each process ends there itself
    a.insert(a.end(), {"--duration", buf});
  } else if (o.duration_s) {
    // The launcher ends the run itself, stopping the processes in reverse order, so that no
    // process outlives the ones it serves by its own clock; this is only a backstop.
    char buf[64];
    std::snprintf(buf, sizeof buf, "%.9g", *o.duration_s + kBackstopS);
    a.insert(a.end(), {"--duration", buf});
  }
  if (!o.security_dir.empty()) a.insert(a.end(), {"--security", o.security_dir});
  if (restart > 0) a.insert(a.end(), {"--restarted", std::to_string(restart)});
  a.insert(a.end(), o.run_arguments.begin(), o.run_arguments.end());
  if (o.quiet) a.push_back("--quiet");
  return a;
}

void start_child(Child& c, const LaunchOptions& o, int domain) {
  int fds[2];
  if (pipe2(fds, O_CLOEXEC) != 0) throw std::runtime_error(std::string("pipe: ") + std::strerror(errno));
  const std::vector<std::string> args = child_args(o, *c.spec, domain, c.restarts);
  const pid_t parent = getpid();
  const pid_t pid = fork();
  if (pid < 0) throw std::runtime_error(std::string("fork: ") + std::strerror(errno));
  if (pid == 0) {
    // The child dies with the launcher, whatever kills the launcher.
    prctl(PR_SET_PDEATHSIG, SIGKILL);
    if (getppid() != parent) _exit(127);
    setpgid(0, 0);  // a terminal's Ctrl-C reaches the launcher, which stops children in order
    dup2(fds[1], STDERR_FILENO);
    const int devnull = open("/dev/null", O_WRONLY);
    if (devnull >= 0) dup2(devnull, STDOUT_FILENO);  // the report goes to its file
    std::vector<char*> argv;
    for (const auto& s : args) argv.push_back(const_cast<char*>(s.c_str()));
    argv.push_back(nullptr);
    execv(argv[0], argv.data());
    std::fprintf(stderr, "cannot start %s: %s\n", argv[0], std::strerror(errno));
    _exit(127);
  }
  close(fds[1]);
  fcntl(fds[0], F_SETFL, O_NONBLOCK);
  c.pid = pid;
  c.stderr_fd = fds[0];
  c.running = true;
}

void forward_output(Child& c, bool flush_all) {
  char buf[4096];
  for (;;) {
    const ssize_t n = read(c.stderr_fd, buf, sizeof buf);
    if (n <= 0) break;
    c.partial.append(buf, static_cast<std::size_t>(n));
  }
  std::size_t nl;
  while ((nl = c.partial.find('\n')) != std::string::npos) {
    std::fprintf(stderr, "[%s] %s\n", c.spec->name.c_str(), c.partial.substr(0, nl).c_str());
    c.partial.erase(0, nl + 1);
  }
  if (flush_all && !c.partial.empty()) {
    std::fprintf(stderr, "[%s] %s\n", c.spec->name.c_str(), c.partial.c_str());
    c.partial.clear();
  }
}

// Fast DDS names a participant's data-sharing segments fast_datasharing_<GUID prefix>_<entity>,
// the prefix "01.0f.HH.HH.PL.PH...." holding the process id's low 16 bits (PL, PH). A process that
// did not end cleanly leaves them in /dev/shm, and `fastdds shm clean` does not remove them
// (docs/platform-notes.md): a child crashing and restarting would fill /dev/shm over a flight.
// Removed here for one ended child, unless a live process shares those 16 bits (it could own such a
// name). deploy/qos.xml turns data-sharing off, so only a deployment with its own QoS file makes
// them.
void remove_data_sharing_segments(pid_t ended) {
  const unsigned low = static_cast<unsigned>(ended) & 0xffffu;
  std::error_code ec;
  for (unsigned long p = low; p <= 4194304; p += 0x10000)  // pid_max can be at most 2^22
    if (p != static_cast<unsigned long>(ended) && p > 0 && std::filesystem::exists("/proc/" + std::to_string(p), ec))
      return;
  char pid_bytes[8];
  std::snprintf(pid_bytes, sizeof pid_bytes, "%02x.%02x", low & 0xffu, low >> 8);
  const std::string prefix = "fast_datasharing_01.0f.";
  for (const auto& e : std::filesystem::directory_iterator("/dev/shm", ec)) {
    const std::string name = e.path().filename().string();
    // fast_datasharing_01.0f.HH.HH.PL.PH: the pid bytes start 6 characters after the prefix.
    if (name.size() >= prefix.size() + 11 && name.rfind(prefix, 0) == 0 &&
        name.compare(prefix.size() + 6, 5, pid_bytes) == 0) {
      std::error_code ignored;
      std::filesystem::remove(e.path(), ignored);
    }
  }
}

// Waits up to `timeout` for a child to end; true if it did.
bool reap(Child& c, double timeout_s) {
  const auto until = Clock::now() + std::chrono::duration<double>(timeout_s);
  do {
    int status = 0;
    if (waitpid(c.pid, &status, WNOHANG) == c.pid) {
      c.running = false;
      c.last_status = status;
      remove_data_sharing_segments(c.pid);
      return true;
    }
    forward_output(c, false);
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  } while (Clock::now() < until);
  return false;
}

void stop_all(std::vector<Child>& children, double timeout_s) {
  for (auto it = children.rbegin(); it != children.rend(); ++it) {
    if (!it->running) continue;
    kill(it->pid, SIGTERM);
    if (!reap(*it, timeout_s)) {
      std::fprintf(stderr, "gondola launch: %s did not stop within %.1f s after SIGTERM; killing it\n",
                   it->spec->name.c_str(), timeout_s);
      kill(it->pid, SIGKILL);
      reap(*it, 5.0);
    }
    it->exits.push_back({{"status", exit_text(it->last_status)}, {"failed", failed(it->last_status)}, {"stopped", true}});
  }
}

void clean_shared_memory() {
  // Segments, port files and semaphores of killed participants stay in /dev/shm; `fastdds shm
  // clean` removes them (docs/platform-notes.md).
  const pid_t pid = fork();
  if (pid == 0) {
    const int devnull = open("/dev/null", O_WRONLY);
    dup2(devnull, STDOUT_FILENO);
    dup2(devnull, STDERR_FILENO);
    execlp("fastdds", "fastdds", "shm", "clean", static_cast<char*>(nullptr));
    _exit(127);
  }
  if (pid > 0) waitpid(pid, nullptr, 0);
}

nlohmann::json read_json(const std::filesystem::path& p) {
  std::ifstream in(p);
  if (!in) return nullptr;
  try {
    return nlohmann::json::parse(in);
  } catch (const std::exception&) {
    return nullptr;
  }
}

}  // namespace

nlohmann::json launch_deployment(const LaunchOptions& options) {
  // Everything is checked before anything starts.
  if (!options.registry) throw std::invalid_argument("launch: no component registry given");
  const DeploymentSpec spec = load_checked_deployment(options.deployment_file, *options.registry);
  if (options.check_before_start) options.check_before_start(spec);
  std::vector<Child> children;
  for (const auto& p : spec.processes)
    if (options.host.empty() || p.host == options.host) {
      Child c;
      c.spec = &p;
      children.push_back(std::move(c));
    }
  if (children.empty()) {
    std::vector<std::string> hosts;
    for (const auto& p : spec.processes)
      if (!p.host.empty() && std::find(hosts.begin(), hosts.end(), p.host) == hosts.end()) hosts.push_back(p.host);
    std::string known;
    for (const auto& h : hosts) known += (known.empty() ? "" : ", ") + h;
    const std::string_view hint = nearest_name(options.host, hosts);
    throw DeploymentError(spec.where, "no process of this deployment runs on host '" + options.host + "'" +
                                          (hint.empty() ? "" : "; did you mean '" + std::string(hint) + "'?") +
                                          (hosts.empty() ? "; no <process> names a host= (launch without --host)"
                                                         : "; hosts named by <process host=...>: " + known));
  }
  const int domain = options.domain >= 0 ? options.domain : spec.domain;
  // Every process's identity must be there: a missing one stops the launch before any process
  // starts, not one process after the others are up.
  if (const std::string dir = options.security_dir.empty() ? spec.security_dir : options.security_dir; !dir.empty())
    for (const Child& c : children) {
      try {
        dds::check_security_files({dir, c.spec->name});
      } catch (const std::runtime_error& e) {
        throw LaunchOptionError(e.what());
      }
    }
  std::error_code out_error;
  std::filesystem::create_directories(options.out_dir, out_error);
  if (out_error)
    throw LaunchOptionError("--out " + options.out_dir + ": cannot create the directory (" + out_error.message() +
                                ")");

  nlohmann::json reference;
  if (options.probe_s > 0) {
    const std::string task = fastest_realtime_task(spec, options.host);
    if (!options.quiet && !task.empty())
      std::fprintf(stderr, "gondola launch: measuring the machine first: a bare task like %s, %.0f s each with the "
                   "timing probe and cyclictest ...\n", task.c_str(), options.probe_s);
    reference = measure_timing_reference(spec, task, options.probe_s, self_exe());
  }
  install_stop_handlers();
  signal(SIGPIPE, SIG_IGN);
  // The launcher's own thread stays off this host's real-time CPUs too (each child applies its own).
  keep_off(reserved_cpus(spec, options.host.empty() ? "" : children.front().spec->name));
  const auto t0 = Clock::now();
  for (auto& c : children) start_child(c, options, domain);
  if (!options.quiet) {
    std::fprintf(stderr, "gondola launch: %s on DDS domain %d:", spec.name.c_str(), domain);
    for (const auto& c : children) std::fprintf(stderr, " %s (pid %d)", c.spec->name.c_str(), c.pid);
    std::fprintf(stderr, "\n");
  }

  bool stopping = false;
  // On simulated time, when the first process failed: the others notice it themselves (the
  // lockstep's liveliness, about 1 s) and end naming it; any still running after this are stopped.
  std::optional<Clock::time_point> lockstep_broken_at;
  constexpr double kLockstepGraceS = 1.5;
  while (true) {
    std::vector<pollfd> fds;
    bool restarts_pending = false;
    for (auto& c : children) {
      if (c.running) fds.push_back({c.stderr_fd, POLLIN, 0});
      restarts_pending = restarts_pending || c.restart_at;
    }
    if (fds.empty() && !restarts_pending) break;
    poll(fds.data(), fds.size(), 100);
    for (auto& c : children) {
      if (!c.running) continue;
      forward_output(c, false);
      int status = 0;
      if (waitpid(c.pid, &status, WNOHANG) != c.pid) continue;
      c.running = false;
      c.last_status = status;
      remove_data_sharing_segments(c.pid);
      forward_output(c, true);
      c.exits.push_back({{"status", exit_text(status)}, {"failed", failed(status)}, {"stopped", false}});
      const RestartPolicy policy = c.spec->restart;
      const bool wants = policy == RestartPolicy::always || (policy == RestartPolicy::on_failure && failed(status));
      if (options.sim_time) {
        // A restarted process could not rejoin a lockstep run: its simulated time began again at 0.
        if (failed(status) && !lockstep_broken_at) {
          lockstep_broken_at = Clock::now();
          std::fprintf(stderr, "gondola launch: %s ended (%s); the lockstep run cannot go on without it: the others "
                       "stop, and the run has no result\n", c.spec->name.c_str(), exit_text(status).c_str());
        } else if (!options.quiet || failed(status)) {
          std::fprintf(stderr, "gondola launch: %s ended (%s)\n", c.spec->name.c_str(), exit_text(status).c_str());
        }
      } else if (!stopping && !stop_requested().load() && wants && c.restarts < c.spec->max_restarts) {
        const double pause_s = backoff_s(c.restarts + 1);
        std::fprintf(stderr, "gondola launch: %s ended (%s); restart %d of %d in %.1f s, in safe (resume its "
                     "components, then command them again)\n", c.spec->name.c_str(), exit_text(status).c_str(),
                     c.restarts + 1, c.spec->max_restarts, pause_s);
        c.exits.back()["restart_in_s"] = pause_s;
        close(c.stderr_fd);
        c.stderr_fd = -1;
        c.restart_at = Clock::now() + std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(pause_s));
      } else if (!options.quiet || failed(status)) {
        std::fprintf(stderr, "gondola launch: %s ended (%s)\n", c.spec->name.c_str(), exit_text(status).c_str());
      }
    }
    // Restarts whose back-off is over; a stop asked for meanwhile wins: nothing starts after it.
    for (auto& c : children) {
      if (!c.restart_at || Clock::now() < *c.restart_at) continue;
      c.restart_at.reset();
      if (stopping || stop_requested().load()) continue;
      ++c.restarts;
      start_child(c, options, domain);
    }
    const double elapsed = std::chrono::duration<double>(Clock::now() - t0).count();
    const bool done = !options.sim_time && options.duration_s && elapsed >= *options.duration_s;
    const bool broken = lockstep_broken_at &&
                        std::chrono::duration<double>(Clock::now() - *lockstep_broken_at).count() > kLockstepGraceS;
    if (!stopping && (stop_requested().load() || done || broken)) {
      stopping = true;
      for (auto& c : children) c.restart_at.reset();
      stop_all(children, options.stop_timeout_s);
    }
  }
  for (auto& c : children)
    if (c.stderr_fd >= 0) close(c.stderr_fd);
  clean_shared_memory();

  // One report: each process's own, and the closed-loop sections hoisted from whichever has them.
  nlohmann::json report;
  report["deployment"] = spec.name;
  report["file"] = spec.file;
  report["dds_domain"] = domain;
  report["wall_time_s"] = std::chrono::duration<double>(Clock::now() - t0).count();
  report["stopped_by_signal"] = stop_requested().load();
  nlohmann::json processes = nlohmann::json::object();
  bool all_ok = true;
  for (const auto& c : children) {
    nlohmann::json p;
    p["restarts"] = c.restarts;
    p["exits"] = c.exits;
    const bool ok = !c.exits.empty() && !c.exits.back()["failed"].get<bool>();
    all_ok = all_ok && ok;
    p["ok"] = ok;
    p["report"] = read_json(std::filesystem::path(options.out_dir) / c.spec->name / "report.json");
    for (const std::string& k : options.summary_keys)
      if (p["report"].is_object() && p["report"].contains(k) && !report.contains(k)) report[k] = p["report"][k];
    processes[c.spec->name] = p;
  }
  report["processes"] = processes;
  report["all_processes_ok"] = all_ok;
  if (options.sim_time) {
    report["executor"] = "simulated, in lockstep";
    if (!all_ok) {
      // No numbers from a run whose processes did not all reach the end together.
      for (const std::string& k : options.summary_keys) report.erase(k);
      report["result"] = "none: a process of the lockstep run failed";
    }
  }
  if (!reference.is_null()) report["timing_reference"] = reference;
  write_json(options.out_dir, "report.json", report);
  return report;
}

}  // namespace gondola::process

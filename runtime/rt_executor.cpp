#include "runtime/rt_executor.hpp"

#include <pthread.h>
#include <sched.h>
#include <sys/mman.h>
#include <sys/prctl.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <mutex>

#include "runtime/clock.hpp"

namespace gondola {

namespace {

constexpr const char* kFix =
    "run as root, or grant the capabilities (sudo setcap cap_sys_nice,cap_ipc_lock+ep build/gondola), "
    "or raise rtprio and memlock in /etc/security/limits.conf";

std::once_flag g_warn_once;
std::mutex g_warning_mutex;
std::string g_warning;

void warn_once(const std::string& what) {
  {
    std::lock_guard<std::mutex> lock(g_warning_mutex);
    if (g_warning.empty()) g_warning = what + "; " + kFix;
  }
  std::call_once(g_warn_once, [&] {
    std::fprintf(stderr, "gondola: warning: real-time scheduling not granted (%s); running anyway with realtime: false; fix: %s\n",
                 what.c_str(), kFix);
  });
}

void sleep_until(int64_t t_abs_ns) {
  timespec ts{static_cast<time_t>(t_abs_ns / 1000000000), static_cast<long>(t_abs_ns % 1000000000)};
  while (clock_nanosleep(CLOCK_MONOTONIC, TIMER_ABSTIME, &ts, nullptr) == EINTR) {
  }
}

// Touches the top of this thread's stack once, so a deep call in some later step (a SUNDIALS
// solve, an event's formatting) finds its pages already there instead of faulting them in.
[[gnu::noinline]] void prefault_stack() {
  constexpr std::size_t kBytes = 256 * 1024;
  volatile unsigned char pages[kBytes];
  (void)pages;
  for (std::size_t i = 0; i < kBytes; i += 4096) pages[i] = 0;
}

// Returns true when the thread got everything the task asked for.
bool apply_thread_policy(const Task& task, bool use_realtime) {
  prctl(PR_SET_TIMERSLACK, 1UL, 0, 0, 0);
  pthread_setname_np(pthread_self(), task.name().substr(0, 15).c_str());
  if (!use_realtime) return false;
  bool ok = true;
  if (task.options().cpu >= 0) {
    cpu_set_t set;
    CPU_ZERO(&set);
    CPU_SET(task.options().cpu, &set);
    if (int e = pthread_setaffinity_np(pthread_self(), sizeof set, &set); e != 0) {
      warn_once("task " + task.name() + ": CPU affinity " + std::to_string(task.options().cpu) + ": " + std::strerror(e));
      ok = false;
    }
  }
  if (task.options().priority > 0) {
    sched_param sp{};
    sp.sched_priority = task.options().priority;
    if (int e = pthread_setschedparam(pthread_self(), SCHED_FIFO, &sp); e != 0) {
      warn_once("task " + task.name() + ": SCHED_FIFO priority " + std::to_string(task.options().priority) + ": " +
                std::strerror(e));
      ok = false;
    }
  } else {
    ok = false;  // normal scheduling was asked for: not a real-time task
  }
  return ok;
}

}  // namespace

RealtimeExecutor::RealtimeExecutor(RealtimeOptions options) : options_(options) {}

RealtimeExecutor::~RealtimeExecutor() { stop(); }

void RealtimeExecutor::add(Task& task) {
  task.time_components();
  tasks_.push_back(&task);
}

int64_t RealtimeExecutor::now_ns() const { return monotonic_ns() - epoch_ns_; }

bool RealtimeExecutor::realtime() const {
  if (options_.lock_memory && !memory_locked_) return false;
  for (auto* t : tasks_)
    if (!t->stats().realtime.load()) return false;
  return !tasks_.empty();
}

std::string RealtimeExecutor::realtime_warning() const {
  std::lock_guard<std::mutex> lock(g_warning_mutex);
  if (!g_warning.empty()) return g_warning;
  if (!realtime()) return "a task asked for normal scheduling (priority 0)";
  return "";
}

void RealtimeExecutor::start() {
  if (running()) return;
  if (options_.lock_memory && options_.use_realtime) {
    if (mlockall(MCL_CURRENT | MCL_FUTURE) == 0) {
      memory_locked_ = true;
    } else {
      warn_once(std::string("mlockall: ") + std::strerror(errno));
    }
  }
  stop_ = false;
  epoch_ns_ = monotonic_ns() + options_.start_delay_ns;
  for (auto* t : tasks_) threads_.emplace_back([this, t] { run_task(*t); });
}

void RealtimeExecutor::stop() {
  stop_ = true;
  for (auto& th : threads_)
    if (th.joinable()) th.join();
  threads_.clear();
}

void RealtimeExecutor::run_task(Task& task) {
  TaskStats& stats = task.stats();
  stats.realtime = apply_thread_policy(task, options_.use_realtime);
  const Rate rate = task.rate();
  const int64_t period = rate.period_ns();
  uint64_t k = 0;
  int64_t previous_release = 0;
  if (stats.realtime) prefault_stack();
  stats.mark_thread_start();
  while (!stop_.load(std::memory_order_relaxed)) {
    const int64_t release = rate.release_ns(k);
    const int64_t release_abs = epoch_ns_ + release;
    if (options_.spin_ns > 0) {
      if (monotonic_ns() < release_abs - options_.spin_ns) sleep_until(release_abs - options_.spin_ns);
      while (monotonic_ns() < release_abs) {
      }
    } else {
      sleep_until(release_abs);
    }
    const int64_t wake = monotonic_ns() - epoch_ns_;
    stats.lateness_ns.record(wake - release);

    // Woke after later releases had already passed: run only the newest, count the rest as slips.
    uint64_t run_k = k;
    const uint64_t newest = rate.last_release_at_or_before(wake);
    if (newest > k) {
      const uint64_t skipped = newest - k;
      stats.slips.store(stats.slips.load(std::memory_order_relaxed) + skipped, std::memory_order_relaxed);
      if (skipped > stats.longest_slip.load(std::memory_order_relaxed))
        stats.longest_slip.store(skipped, std::memory_order_relaxed);
      run_k = newest;
    }
    Tick tick;
    tick.time_ns = rate.release_ns(run_k);
    tick.period_ns = period;
    tick.index = run_k;
    tick.dt_s = run_k == 0 ? static_cast<double>(period) * 1e-9 : static_cast<double>(tick.time_ns - previous_release) * 1e-9;
    task.step(tick);
    const int64_t done = monotonic_ns() - epoch_ns_;
    stats.exec_ns.record(done - wake);
    stats.ticks.store(stats.ticks.load(std::memory_order_relaxed) + 1, std::memory_order_relaxed);
    previous_release = tick.time_ns;

    // An overrun shows at the next wake-up: sleep_until returns at once and the check above skips.
    k = run_k + 1;
  }
  stats.mark_thread_end();
}

}  // namespace gondola

#pragma once
// Runs a shell command line to its end, as the tests of build/gondola need: its exit status
// (-1 if it did not exit) and what it printed, stdout and stderr together.
#include <sys/wait.h>

#include <cstdio>
#include <cstdlib>
#include <string>
#include <thread>

namespace gondola::testing {

struct CommandResult {
  int status = -1;
  std::string out;
};

inline CommandResult run_command(const std::string& command_line) {
  CommandResult r;
  FILE* pipe = popen((command_line + " 2>&1").c_str(), "r");
  if (!pipe) {
    r.out = "popen failed: " + command_line;
    return r;
  }
  char buffer[4096];
  while (std::size_t n = std::fread(buffer, 1, sizeof buffer, pipe)) r.out.append(buffer, n);
  const int w = pclose(pipe);
  r.status = WIFEXITED(w) ? WEXITSTATUS(w) : -1;
  return r;
}

// A command line run to its end on a thread of its own (a deployment while the test talks to it),
// joined however the test ends, so that a failed assertion never leaves it running.
class BackgroundCommand {
 public:
  explicit BackgroundCommand(std::string command_line)
      : thread_([this, c = std::move(command_line)] { status_ = std::system(c.c_str()); }) {}
  ~BackgroundCommand() { wait(); }
  BackgroundCommand(const BackgroundCommand&) = delete;
  BackgroundCommand& operator=(const BackgroundCommand&) = delete;
  int wait() {  // its status as std::system gives it
    if (thread_.joinable()) thread_.join();
    return status_;
  }

 private:
  int status_ = -1;  // declared first: set by the thread
  std::thread thread_;
};

}  // namespace gondola::testing

#pragma once
// A child process whose standard input and output are pipes to this one (its standard error is
// this one's): a bench's peer, told to stop by the end of its input and answering on its output.
// Also how any child's exit reads in a message (the launcher's too).
#include <sys/types.h>

#include <string>
#include <vector>

namespace gondola::process {

class ChildProcess {
 public:
  // Starts argv[0] (a path) with argv; `name` says which in messages. Throws std::runtime_error
  // if it cannot.
  ChildProcess(std::string name, const std::vector<std::string>& argv);
  ~ChildProcess();  // a child still running is killed and reaped
  ChildProcess(const ChildProcess&) = delete;
  ChildProcess& operator=(const ChildProcess&) = delete;

  void close_input();          // the end of its standard input
  std::string read_output();   // everything it writes to standard output, until it closes it
  int wait();                  // its exit status as waitpid gives it
  const std::string& name() const { return name_; }

 private:
  std::string name_;
  pid_t pid_ = -1;
  int to_child_ = -1, from_child_ = -1;
};

// "exit 3", "killed by SIGSEGV"
std::string exit_text(int status);

}  // namespace gondola::process

#pragma once
#include <string>
#include <vector>

namespace gondola::app {

struct Command {
  const char* name;
  const char* summary;
  const char* help;
  int (*run)(const std::vector<std::string>& args);
};

const std::vector<Command>& commands();

// One function per subcommand, each in its own file.
int cmd_run(const std::vector<std::string>& args);
std::string scenarios_help();  // app/cmd_run.cpp: the scenarios `gondola run --help` lists
int cmd_bench(const std::vector<std::string>& args);
int cmd_check(const std::vector<std::string>& args);
int cmd_describe(const std::vector<std::string>& args);
int cmd_launch(const std::vector<std::string>& args);
int cmd_sky(const std::vector<std::string>& args);
int cmd_coverage(const std::vector<std::string>& args);
int cmd_soak(const std::vector<std::string>& args);
int cmd_sweep(const std::vector<std::string>& args);  // app/cmd_sweep.cpp: a parameter sweep of a scenario  // app/cmd_soak.cpp: the fault-injection soak
// Ground tools on a running deployment over DDS (runtime/dds/tools.hpp).
int cmd_topic(const std::vector<std::string>& args);  // app/cmd_topic.cpp: list | echo | hz
int cmd_record(const std::vector<std::string>& args);  // app/cmd_record.cpp: the archive (ground/archive/)
int cmd_replay(const std::vector<std::string>& args);  // app/cmd_replay.cpp: an archive back onto DDS
int cmd_cmd(const std::vector<std::string>& args);    // app/cmd_cmd.cpp: mode | pivot-mode
int cmd_param(const std::vector<std::string>& args);  // app/cmd_param.cpp: set
int cmd_resume(const std::vector<std::string>& args); // app/cmd_lifecycle.cpp: out of fault or safe
int cmd_safe(const std::vector<std::string>& args);   // app/cmd_lifecycle.cpp: into safe
int cmd_ground(const std::vector<std::string>& args);  // app/cmd_ground.cpp: the ground station
int cmd_security(const std::vector<std::string>& args);  // app/cmd_security.cpp: init
int cmd_preview(const std::vector<std::string>& args);  // dispatches to the preview_* below
// `gondola preview <what>`, one file each (app/preview_<what>.cpp).
int preview_elevation(const std::vector<std::string>& args);
int preview_scan(const std::vector<std::string>& args);  // defined by app/preview_scan.cpp (scan preview work)

}  // namespace gondola::app

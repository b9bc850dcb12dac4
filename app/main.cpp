// gondola: one executable, subcommands in the style of git or ros2.
#include <algorithm>
#include <cstdio>
#include <cstring>
#include <string>
#include <vector>

#include "app/commands.hpp"
#include "app/cli.hpp"
#include "runtime/deployment.hpp"

namespace {

void usage(FILE* to) {
  std::fprintf(to,
               "usage: gondola <command> [options]\n"
               "\n"
               "commands:\n");
  for (const auto& c : gondola::app::commands()) std::fprintf(to, "  %-10s %s\n", c.name, c.summary);
  std::fprintf(to, "\n'gondola <command> --help' shows a command's options.\n");
}

// The synopsis of a command's help (its "usage:" line and their continuations, indented deeper
// than the two spaces of the option lines): after an error the error stays in sight.
std::string usage_lines(const char* help) {
  std::string out, line;
  for (const char* p = help;; ++p) {
    if (*p != '\n' && *p != '\0') {
      line += *p;
      continue;
    }
    if (line.rfind("usage:", 0) != 0 && line.rfind("   ", 0) != 0) break;
    out += line + '\n';
    line.clear();
    if (*p == '\0') break;
  }
  return out;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc < 2 || std::strcmp(argv[1], "--help") == 0 || std::strcmp(argv[1], "help") == 0) {
    usage(argc < 2 ? stderr : stdout);
    return argc < 2 ? 2 : 0;
  }
  const std::string name = argv[1];
  const std::vector<std::string> args(argv + 2, argv + argc);
  for (const auto& c : gondola::app::commands()) {
    if (name != c.name) continue;
    // --help anywhere: `gondola topic echo --help` as well as `gondola topic --help`.
    if (std::find(args.begin(), args.end(), "--help") != args.end()) {
      std::printf("%s\n", c.help);
      if (name == "run") std::printf("%s", gondola::app::scenarios_help().c_str());
      return 0;
    }
    try {
      return c.run(args);
    } catch (const gondola::cli::UsageError& e) {
      std::fprintf(stderr, "gondola %s: %s\n%s(all options: gondola %s --help)\n", c.name, e.what(),
                   usage_lines(c.help).c_str(), c.name);
      return 2;
    } catch (const gondola::DeploymentError& e) {
      std::fprintf(stderr, "%s\n", e.what());
      return 2;
    } catch (const std::exception& e) {
      std::fprintf(stderr, "gondola %s: error: %s\n", c.name, e.what());
      return 1;
    }
  }
  std::fprintf(stderr, "gondola: unknown command '%s'\n", name.c_str());
  usage(stderr);
  return 2;
}

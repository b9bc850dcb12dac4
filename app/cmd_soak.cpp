// `gondola soak DEPLOY.xml --faults FILE`: the deployment across two hosts of network namespaces,
// faults injected while it scans, and what each did (soak/). `gondola soak watch` is the watcher
// the soak starts on each host.
#include <unistd.h>

#include <climits>
#include <cstdio>

#include "app/cli.hpp"
#include "app/commands.hpp"
#include "runtime/registry.hpp"
#include "soak/analysis.hpp"
#include "soak/signals.hpp"
#include "soak/soak_run.hpp"
#include "soak/watch.hpp"

namespace gondola::app {
namespace {

std::string this_executable() {
  char path[PATH_MAX];
  const ssize_t n = readlink("/proc/self/exe", path, sizeof path - 1);
  if (n <= 0) throw std::runtime_error("cannot read /proc/self/exe");
  path[n] = '\0';
  return path;
}

int domain_option(const cli::Args& args, long fallback) {
  return static_cast<int>(args.integer_in("--domain", fallback, 0, 232));
}

int soak_watch(const std::vector<std::string>& argv) {
  cli::Args args(argv, {}, {"--domain", "--out", "--duration"});
  soak::WatchOptions o;
  o.domain = dds::Domain(domain_option(args, 0));
  o.out_file = args.get_or("--out", "");
  if (o.out_file.empty()) throw cli::UsageError("soak watch needs --out FILE (the JSON lines it writes)");
  o.duration_s = args.number_in("--duration", 60, 1, 1e7);
  o.topics = soak::watched_topics();
  soak::run_watch(o);
  return 0;
}

}  // namespace

int cmd_soak(const std::vector<std::string>& argv) {
  if (!argv.empty() && argv[0] == "watch") return soak_watch({argv.begin() + 1, argv.end()});
  if (!argv.empty() && argv[0] == "analyse") {
    if (argv.size() != 2) throw cli::UsageError("expected: gondola soak analyse DIR (a soak's --out)");
    const nlohmann::json report = soak::analyse_soak_dir(argv[1], all_components());
    std::fprintf(stderr, "%s", soak::summary_text(report).c_str());
    return report["passed"].get<bool>() ? 0 : 1;
  }
  cli::Args args(argv, {"--quiet"}, {"--faults", "--duration", "--out", "--domain", "--scenario"});
  if (args.positional().size() != 1) throw cli::UsageError("expected one deployment file, e.g. deploy/soak.xml");
  soak::SoakOptions o;
  o.deployment_file = args.positional()[0];
  o.faults_file = args.get_or("--faults", "");
  if (o.faults_file.empty()) throw cli::UsageError("--faults FILE is required (e.g. deploy/faults/short.xml)");
  o.duration_s = args.number_in("--duration", 300, 30, 1e6);
  o.domain = domain_option(args, 218);
  o.scenario = args.get_or("--scenario", o.scenario);
  o.out_dir = args.get_or("--out", "soak-out");
  const std::string created = cli::make_output_dir("--out", o.out_dir);
  o.quiet = args.flag("--quiet");
  o.gondola_bin = this_executable();
  o.registry = &all_components();
  nlohmann::json report;
  try {
    report = soak::run_soak(o);
  } catch (const soak::SoakSetupError& e) {
    cli::remove_created_dir(created);
    throw cli::UsageError(e.what());
  }
  std::fprintf(stderr, "%s", soak::summary_text(report).c_str());
  std::fprintf(stderr, "report: %s/report.json, figure: %s/soak.png\n", o.out_dir.c_str(), o.out_dir.c_str());
  return report["passed"].get<bool>() ? 0 : 1;
}

}  // namespace gondola::app

// `gondola ground`: the ground station (ground/station.hpp): dashboard, commanding with a token.
#include <sys/stat.h>

#include <chrono>
#include <cstdio>
#include <fstream>
#include <memory>
#include <random>
#include <set>
#include <thread>

#include "app/cli.hpp"
#include "app/commands.hpp"
#include "app/tool_domain.hpp"
#include "ground/archive/dirfile_recorder.hpp"
#include "ground/station.hpp"
#include "runtime/cpu_placement.hpp"
#include "runtime/clock.hpp"
#include "runtime/process/runner.hpp"

#ifndef GONDOLA_WEB_ROOT
#define GONDOLA_WEB_ROOT ""
#endif

namespace gondola::app {

namespace {
// 128 random bits as hex: not guessable by another user of the ground network.
std::string fresh_token() {
  std::random_device rd;
  std::string out;
  char buf[9];
  for (int i = 0; i < 4; ++i) {
    std::snprintf(buf, sizeof buf, "%08x", static_cast<unsigned>(rd()));
    out += buf;
  }
  return out;
}

void write_token_file(const std::string& path, const std::string& token) {
  std::ofstream f(path, std::ios::trunc);
  if (!f) throw cli::UsageError("--token-file " + path + ": cannot write it (does its directory exist?)");
  f << token << "\n";
  f.close();
  chmod(path.c_str(), 0600);  // the token is the right to command: the owner's alone
}

// The page's address as an operator types it: the wildcard listen address is reached on loopback.
std::string page_address(const std::string& listen) {
  std::string host_port = listen;
  if (host_port.rfind("0.0.0.0:", 0) == 0) host_port = "127.0.0.1:" + host_port.substr(8);
  if (host_port.find(':') == std::string::npos) host_port = "127.0.0.1:" + host_port;
  return "http://" + host_port + "/";
}
}  // namespace

int cmd_ground(const std::vector<std::string>& argv) {
  cli::Args args(argv, {"--read-only"},
                 with_domain_options({"--listen", "--web-root", "--limits", "--deployment", "--token-file",
                                      "--command-log", "--seconds", "--record"}));
  if (!args.positional().empty()) throw cli::UsageError("unexpected argument " + args.positional()[0]);
  ground::StationOptions o;
  o.domain = tool_domain(args, kCommandingIdentity);
  o.listen = args.get_or("--listen", "127.0.0.1:8080");
  o.web_root = args.get_or("--web-root", GONDOLA_WEB_ROOT);
  o.limits_file = args.get_or("--limits", "");
  o.command_log = args.get_or("--command-log", "");
  const double seconds = args.number_in("--seconds", 0.0, 0.0, 1e7);
  if (const auto d = args.get("--deployment")) o.deployment = load_deployment(*d);
  if (!args.flag("--read-only")) o.token = fresh_token();
  const std::string token_file = args.get_or("--token-file", "");
  if (!token_file.empty() && !o.token.empty()) write_token_file(token_file, o.token);

  // The archive first: a directory that exists is refused before anything listens.
  std::unique_ptr<ground::archive::DirfileRecorder> recorder;
  if (const auto dir = args.get("--record")) {
    try {
      recorder = std::make_unique<ground::archive::DirfileRecorder>(*dir);
    } catch (const std::runtime_error& e) {
      throw cli::UsageError(std::string("--record: ") + e.what());
    }
    o.on_sample = [r = recorder.get()](const dds::FlatSample& s) { r->record(s); };
    o.on_command = [r = recorder.get()](const nlohmann::json& entry) {
      ground::archive::CommandRecord c;
      c.utc_ns = static_cast<int64_t>(entry.value("t", 0.0) * 1e9);
      c.who = entry.value("who", "");
      c.what = entry["what"].dump();
      const auto& a = entry["answer"];
      c.answer = a.value("status", "") + (a.value("reason", "").empty() ? "" : ": " + a.value("reason", ""));
      r->command_log(c);
    };
  }

  // On a host it shares with the flight processes, the ground keeps off the CPUs their real-time
  // tasks own (runtime/cpu_placement.hpp: a normal thread in a system call delays their wake-up),
  // before it creates a thread. On a ground host of its own this changes nothing that matters.
  if (o.deployment) {
    const std::set<int> reserved = reserved_cpus(*o.deployment, "");
    if (!reserved.empty()) {
      const CpuPlacement placed = keep_off(reserved);
      std::string cpus;
      for (int c : placed.allowed) cpus += (cpus.empty() ? "" : ",") + std::to_string(c);
      if (placed.note.empty()) {
        std::printf("ground: on CPUs %s, off the deployment's real-time CPUs\n", cpus.c_str());
      } else {
        std::printf("ground: CPUs not changed: %s\n", placed.note.c_str());
      }
    }
  }

  process::install_stop_handlers();
  auto station = std::make_unique<ground::Station>(o);
  const std::string page = page_address(o.listen);
  if (o.token.empty()) {
    std::printf("ground: domain %d, page %s (read-only)\n", o.domain.id, page.c_str());
  } else if (!token_file.empty()) {
    std::printf("ground: domain %d, page %s (commanding token in %s: open %s?token=<its contents>)\n", o.domain.id,
                page.c_str(), token_file.c_str(), page.c_str());
  } else {
    std::printf("ground: domain %d, page %s?token=%s (commanding token %s)\n", o.domain.id, page.c_str(),
                o.token.c_str(), o.token.c_str());
  }
  std::fflush(stdout);
  const int64_t start = monotonic_ns();
  int64_t next_progress = start + 5'000'000'000;
  while (!process::stop_requested() && (seconds <= 0 || monotonic_ns() - start < static_cast<int64_t>(seconds * 1e9))) {
    std::this_thread::sleep_for(std::chrono::milliseconds(100));
    if (monotonic_ns() >= next_progress) {
      next_progress += 10'000'000'000;
      std::printf("%s\n", station->progress_line().c_str());
      std::fflush(stdout);
    }
  }
  std::printf("%s\n", station->progress_line().c_str());
  station.reset();  // its feed hands the recorder no more samples
  if (recorder) {
    recorder->close();
    const auto c = recorder->counts();
    std::printf("ground: archive %s: %zu topics, %llu samples, %.2f MB%s%s\n", recorder->dir().c_str(), c.topics,
                static_cast<unsigned long long>(c.samples), static_cast<double>(c.bytes) / 1e6,
                c.first_error.empty() ? "" : "; writing failed: ", c.first_error.c_str());
  }
  std::printf("ground: stopped\n");
  return 0;
}

}  // namespace gondola::app

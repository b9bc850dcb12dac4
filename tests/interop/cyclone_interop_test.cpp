// Another vendor's DDS against a running gondola: `gondola launch deploy/sim-distributed.xml`
// (three processes, real time, DDS domain 208) and cyclone_peer, an Eclipse Cyclone DDS
// participant built from the same IDL by Cyclone's own compiler. Every topic the deployment
// shows can be created there and every periodic one delivers samples that decode (their
// header's sequence number counts up); a stop command it sends is acknowledged by gondola and
// the scan stops.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <sys/wait.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <thread>

#include <nlohmann/json.hpp>

#include "runtime/dds/tools.hpp"
#include "tests/command_line.hpp"

namespace {

namespace fs = std::filesystem;
using ::testing::HasSubstr;

constexpr int kDomain = 208;

using Ran = gondola::testing::CommandResult;
const auto run = gondola::testing::run_command;

bool periodic(const gondola::dds::TopicInfo& t) {
  if (t.writers.empty()) return false;  // command topics: gondola only reads them
  for (const auto& w : t.writers)
    if (w.reliable) return false;  // acknowledgements, events: written when something happens
  return true;
}

TEST(CycloneInterop, EveryTopicOfTheDeploymentReadsThereAndItsStopCommandIsAcknowledged) {
  const fs::path out = fs::temp_directory_path() / ("gondola-cyclone-" + std::to_string(::getpid()));
  fs::remove_all(out);
  const std::string launch_cmd = std::string(GONDOLA_BIN) + " launch " + GONDOLA_SOURCE_DIR +
                                 "/deploy/sim-distributed.xml --scenario sine-scan-short --duration 35 --domain " +
                                 std::to_string(kDomain) + " --out " + out.string() + " --quiet > " + out.string() +
                                 ".log 2>&1";
  gondola::testing::BackgroundCommand launch(launch_cmd);
  std::this_thread::sleep_for(std::chrono::seconds(6));

  const auto topics = gondola::dds::discover_topics(kDomain, 10.0, 1.5);
  std::string specs;
  std::map<std::string, bool> expect_samples;
  for (const auto& t : topics) {
    if (t.type.rfind("gondola::msg::", 0) != 0) continue;
    specs += " " + t.name + "=" + t.type;
    expect_samples[t.name] = periodic(t);
  }
  ASSERT_GE(expect_samples.size(), 10u) << "too few topics discovered; launcher log: " << out.string() << ".log";

  const Ran peer_read = run(std::string(CYCLONE_PEER) + " read " + std::to_string(kDomain) + " 4" + specs);
  EXPECT_EQ(peer_read.status, 0) << peer_read.out;
  std::map<std::string, std::pair<long, unsigned long long>> got;  // topic -> samples, last seq
  std::istringstream lines(peer_read.out);
  for (std::string line; std::getline(lines, line);) {
    char name[200];
    long samples = 0;
    unsigned long long seq = 0;
    if (std::sscanf(line.c_str(), "topic %199s created samples %ld last_seq %llu", name, &samples, &seq) == 3)
      got[name] = {samples, seq};
  }
  for (const auto& [name, periodic_topic] : expect_samples) {
    ASSERT_TRUE(got.count(name)) << name << " was not created by Cyclone DDS:\n" << peer_read.out;
    if (!periodic_topic) continue;
    EXPECT_GT(got[name].first, 0) << name << " delivered nothing to Cyclone DDS";
    EXPECT_GT(got[name].second, 0u) << name << ": its samples did not decode (sequence number 0)";
  }

  const Ran stop = run(std::string(CYCLONE_PEER) + " command " + std::to_string(kDomain) + " 0 10");
  EXPECT_EQ(stop.status, 0) << stop.out;
  EXPECT_THAT(stop.out, HasSubstr("accepted 1"));

  EXPECT_EQ(launch.wait(), 0) << "launcher log: " << out.string() << ".log";
  std::ifstream in(out / "report.json");
  ASSERT_TRUE(in) << "no report; launcher log: " << out.string() << ".log";
  const auto r = nlohmann::json::parse(in);
  const auto& modes = r["processes"]["pcm"]["report"]["components"]["modes"];
  // The scenario's own commands and Cyclone's stop, all accepted.
  EXPECT_GE(modes["commands_accepted"].get<double>(), 2.0) << modes.dump();
  EXPECT_EQ(modes["commands_refused"].get<double>(), 0.0);
  std::printf("cyclone: %zu topics created, %zu periodic read; %s", got.size(),
              static_cast<size_t>(std::count_if(expect_samples.begin(), expect_samples.end(),
                                                [](const auto& e) { return e.second; })),
              stop.out.c_str());
  fs::remove_all(out);
}

}  // namespace

// `gondola bench latency`, briefly, as an operator runs it: every path (gondola's ports and
// bridges, unpinned and pinned, and raw Fast DDS) carries samples and loses none, counted from
// sequence numbers, and the report holds what docs/real-time.md reads from it. No latency bound is
// asserted: timing on this machine is measured and reported, never a test's pass mark.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <fstream>
#include <sstream>
#include <string>

#include <nlohmann/json.hpp>

#include "tests/command_line.hpp"

namespace {

using ::testing::HasSubstr;

const std::string kSource = GONDOLA_SOURCE_DIR;
const std::string kGondola = GONDOLA_BIN;

// stdout alone (the report); the summary on stderr goes to `stderr_file`.
gondola::testing::CommandResult bench(const std::string& args, const std::string& stderr_file) {
  return gondola::testing::run_command("{ cd " + kSource + " && " + kGondola + " bench latency " + args + " 2>" +
                                       stderr_file + "; }");
}

std::string read_file(const std::string& path) {
  std::ifstream in(path);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

void expect_ordered_quantiles(const nlohmann::json& path, const std::string& name) {
  const auto& l = path.at("latency_us");
  for (const char* key : {"p50", "p90", "p99", "p999", "max", "mean"}) EXPECT_TRUE(l.contains(key)) << name << " " << key;
  EXPECT_GT(l.at("p50").get<double>(), 0.0) << name;
  EXPECT_LE(l.at("p50").get<double>(), l.at("p99").get<double>()) << name;
  EXPECT_LE(l.at("p99").get<double>(), l.at("max").get<double>()) << name;
}

TEST(BenchLatency, EveryPathCarriesSamplesAndLosesNone) {
  const std::string err = ::testing::TempDir() + "bench_latency_test.stderr";
  // Domain 211 is this test's own. 2 kHz, not the 13 kHz the bench defaults to: at 13 kHz the
  // bridges need over a CPU between them here (docs/real-time.md), and beside other engineers'
  // builds the writing bridge was once held off long enough for its tap to overflow (1 run in 20):
  // that is a measurement of the machine, for the bench to report. At 2 kHz a lost sample means
  // a fault in the path or its sequence accounting.
  const auto r = bench("--rate 2000 --seconds 1.5 --pinned --json --domain 211 --qos " + kSource + "/deploy/qos.xml", err);
  ASSERT_EQ(r.status, 0) << r.out << read_file(err);
  const nlohmann::json j = nlohmann::json::parse(r.out);

  for (const char* name : {"gondola", "gondola_pinned", "raw"}) {
    ASSERT_TRUE(j.contains(name)) << name;
    const nlohmann::json& p = j.at(name);
    expect_ordered_quantiles(p, name);
    EXPECT_GT(p.at("sent").get<uint64_t>(), 0u) << name;
    EXPECT_GT(p.at("received").get<uint64_t>(), 0u) << name;
    EXPECT_EQ(p.at("lost").get<uint64_t>(), 0u) << name << ": " << p.dump();
  }
  for (const char* name : {"gondola", "gondola_pinned"}) {
    const nlohmann::json& p = j.at(name);
    // Every sample the source wrote is accounted for by its sequence number: received, or
    // written before the sink's reader had matched the source's writer (not loss).
    EXPECT_EQ(p.at("gaps").get<uint64_t>(), 0u) << name;
    EXPECT_EQ(p.at("duplicates").get<uint64_t>(), 0u) << name;
    EXPECT_EQ(p.at("received").get<uint64_t>() + p.at("before_first_received").get<uint64_t>(),
              p.at("sent").get<uint64_t>())
        << name;
    EXPECT_TRUE(p.at("source_task").contains("slips")) << name;
  }
  EXPECT_EQ(j.at("gondola").at("source_task").at("cpu").get<int>(), -1);
  EXPECT_GE(j.at("gondola_pinned").at("source_task").at("cpu").get<int>(), 0);
  EXPECT_TRUE(j.at("raw").contains("one_way_by_clock_us"));
  EXPECT_GT(j.at("raw").at("pings_per_s").get<double>(), 0.0);

  EXPECT_GT(j.at("ratio_p50").get<double>(), 0.0);
  EXPECT_DOUBLE_EQ(j.at("bar").at("ratio_p50_at_most").get<double>(), 1.5);
  EXPECT_TRUE(j.at("bar").at("lost_met").get<bool>());
  EXPECT_THAT(j.at("measured").get<std::string>(), HasSubstr("not waiting for the sink's next step"));
  EXPECT_EQ(j.at("dds_domain").get<int>(), 211);
  EXPECT_TRUE(j.at("machine").contains("cpus"));
  EXPECT_THAT(read_file(err), HasSubstr("gondola/raw at p50"));
}

TEST(BenchLatency, OptionsAreCheckedBeforeAnythingStarts) {
  const std::string err = ::testing::TempDir() + "bench_latency_options.stderr";
  auto expect_refused = [&](const std::string& args, const std::string& message) {
    const auto r = bench(args, err);
    EXPECT_EQ(r.status, 2) << args;
    EXPECT_THAT(read_file(err), HasSubstr(message)) << args;
  };
  expect_refused("--seconds 0", "--seconds 0: expected a number in 0.1..3600");
  expect_refused("--rate 200000", "--rate 200000: expected a number in 1..100000");
  expect_refused("--cpu 1", "--cpu is the pinned path's CPU: add --pinned");
  expect_refused("--qos /nonexistent/qos.xml", "--qos /nonexistent/qos.xml: cannot be read");
  expect_refused("--domain 233", "--domain 233: expected a whole number in 0..232");
  const auto peer = gondola::testing::run_command("cd " + kSource + " && " + kGondola + " bench latency-peer nobody");
  EXPECT_EQ(peer.status, 2);
  EXPECT_THAT(peer.out, HasSubstr("expected one role, source, sink, ping or pong"));
}

}  // namespace

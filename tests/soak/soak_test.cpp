// The short soak under faults: `gondola soak deploy/soak.xml --faults deploy/faults/short.xml`,
// 330 s of the canonical scan on real time across two hosts made of network namespaces, ten
// faults of every kind (each process killed once, acs and the console stopped, the link cut,
// packets lost, a rogue ground's malformed commands). Asserts the soak's gates from its report, one by one so
// that a failure says which: every safe state within 1 s, every recovery, the az rate error back
// under the bar, no process ended that no fault killed, no reliable sample lost and no warning
// outside the faults' windows, resident memory growth under 5 %. Timing is printed, not bounded
// beyond the gates the issue sets. Needs root (ip netns).
#include <gtest/gtest.h>
#include <unistd.h>

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <set>
#include <string>

#include <nlohmann/json.hpp>

namespace {

namespace fs = std::filesystem;

TEST(Soak, TenFaultsOfEveryKindAcrossTwoHostsEachRecoveredWithinTheGates) {
  ASSERT_EQ(geteuid(), 0u) << "the soak makes network namespaces: run make test as root";
  // In the build tree, where `make test` prints its table after the tests (Makefile).
  const fs::path out = fs::path(GONDOLA_BUILD_DIR) / "soak-short";
  fs::remove_all(out);
  const std::string log = out.string() + ".log";
  const std::string cmd = std::string(GONDOLA_BIN) + " soak " + GONDOLA_SOURCE_DIR + "/deploy/soak.xml --faults " +
                          GONDOLA_SOURCE_DIR + "/deploy/faults/short.xml --duration 330 --domain 207 --out " +
                          out.string() + " > " + log + " 2>&1";
  const int rc = std::system(cmd.c_str());
  std::ifstream said(log);
  const std::string text(std::istreambuf_iterator<char>(said), {});
  std::printf("%s", text.c_str());  // the per-fault table, in the test's output
  std::ifstream in(out / "report.json");
  ASSERT_TRUE(in) << "no report; soak output above";
  const auto r = nlohmann::json::parse(in);

  ASSERT_GE(r["faults"].size(), 10u);
  std::set<std::string> kinds;
  for (const auto& f : r["faults"]) {
    const std::string label = f["fault"];
    kinds.insert(f["kind"].get<std::string>());
    EXPECT_FALSE(f.contains("error")) << label << ": " << f.value("error", "");
    for (const auto& s : f["safe_states"]) {
      ASSERT_TRUE(s["after_s"].is_number()) << label << ": " << s["signal"] << " never seen";
      EXPECT_LE(s["after_s"].get<double>(), 1.0) << label << ": " << s["signal"];
    }
    EXPECT_TRUE(f["recovered_after_s"].is_number()) << label << ": not back to the scan";
    EXPECT_TRUE(f["rate_error_under_bar_after_s"].is_number()) << label << ": az rate error not back under the bar";
    if (f["kind"] == "rogue") {
      EXPECT_EQ(f["rogue"]["bad_accepted"].get<int>(), 0) << label << ": " << f["rogue"]["accepted_bad"];
      EXPECT_EQ(f["rogue"]["bad_unanswered"].get<int>(), 0) << label;
      EXPECT_GT(f["rogue"]["bad_refused"].get<int>(), 0) << label;
    }
  }
  EXPECT_EQ(kinds, (std::set<std::string>{"kill", "stop", "link_down", "packet_loss", "rogue"}));
  // Kill and stop faults take out every process of the deployment at least once each.
  for (const char* p : {"acs", "pcm", "monitor"}) {
    ASSERT_TRUE(r["processes"].contains(p)) << p;
    EXPECT_EQ(r["processes"][p]["ended_unstopped"], r["processes"][p]["killed_by_soak"]) << p;
    EXPECT_EQ(r["processes"][p]["killed_by_soak"].get<int>(), 1) << p;
  }
  EXPECT_EQ(r["reliable_lost_outside_windows"].get<int>(), 0) << r["reliable_losses_outside"].dump();
  EXPECT_TRUE(r["unexpected_events"].empty()) << r["unexpected_events"].dump(1);
  EXPECT_LT(r["worst_rss_growth"].get<double>(), 0.05) << r["memory"].dump(1);
  EXPECT_FALSE(r["memory"].empty()) << "no process lived long enough to measure its memory";
  EXPECT_TRUE(r["passed"].get<bool>()) << r["failures"].dump(1);
  EXPECT_EQ(rc, 0) << "soak exit status";
}

}  // namespace

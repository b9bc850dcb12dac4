// A short distributed soak: `gondola launch deploy/sim-distributed.xml` on real time, three OS
// processes over DDS (acs: plant + RW loop at 13 kHz; pcm: modes, pivot, elevation at 120 Hz;
// monitor), the canonical scan for about a minute, bounded and self-stopping. Asserts what was
// lost, not how fast this shared machine was: no process died, no reliable sample was lost,
// the best-effort loss is reported, the az rate error meets the paper's bar, and parameter sets
// sent from the ground while it runs are each answered by the process holding the component.
#include <gtest/gtest.h>

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>
#include <thread>

#include <nlohmann/json.hpp>

namespace {

namespace fs = std::filesystem;

TEST(DistributedSoak, TheCanonicalScanAcrossProcessesLosesNoReliableSampleAndMeetsTheBar) {
  const fs::path out = fs::temp_directory_path() / ("gondola-soak-" + std::to_string(::getpid()));
  fs::remove_all(out);
  const std::string cmd = std::string(GONDOLA_BIN) + " launch " + GONDOLA_SOURCE_DIR +
                          "/deploy/sim-distributed.xml --scenario sine-scan-short --duration 75 --domain 207 --out " +
                          out.string() + " --quiet > " + (out.string() + ".log") + " 2>&1";
  int rc = -1;
  std::thread launch([&] { rc = std::system(cmd.c_str()); });
  // Ground parameter sets to a component of each flight process, to the values in force (the scan
  // is unchanged): one write each, no retry, every one answered.
  std::this_thread::sleep_for(std::chrono::seconds(12));
  for (int i = 0; i < 6; ++i) {
    const std::string set = i % 2 ? "az gyro_stale_ms 2" : "modes max_accel_dps2 1";
    const fs::path log = out.string() + "-param.log";
    const std::string call = std::string(GONDOLA_BIN) + " param set " + set + " --timeout 5 --domain 207 > " +
                             log.string() + " 2>&1";
    const int status = std::system(call.c_str());
    std::ifstream said(log);
    EXPECT_EQ(status, 0) << set << ": " << std::string(std::istreambuf_iterator<char>(said), {});
  }
  launch.join();
  std::ifstream in(out / "report.json");
  ASSERT_TRUE(in) << "no report; launcher log: " << out.string() << ".log";
  const auto r = nlohmann::json::parse(in);

  EXPECT_EQ(rc, 0) << "launcher exit status";
  EXPECT_TRUE(r["all_processes_ok"].get<bool>());
  for (const char* p : {"acs", "pcm", "monitor"}) {
    const auto& proc = r["processes"][p];
    EXPECT_EQ(proc["restarts"].get<int>(), 0) << p;
    ASSERT_TRUE(proc["report"].is_object()) << p;
    uint64_t reliable_lost = 0, received = 0;
    for (const auto& t : proc["report"]["dds"]) {
      if (t["direction"] == "in") {
        received += t["samples"].get<uint64_t>();
        if (t["reliable"].get<bool>()) reliable_lost += t["lost"].get<uint64_t>();
        ASSERT_TRUE(t.contains("lost")) << p << " " << t["topic"];  // best-effort loss is a reported number
      }
    }
    EXPECT_EQ(reliable_lost, 0u) << p;
    EXPECT_GT(received, 0u) << p;
  }
  // What the run was like, for the record (measured, not asserted): the fast task's slips and why,
  // the machine's steal time, and the worst age of the 120 Hz links into acs.
  const auto& acs = r["processes"]["acs"]["report"];
  std::printf("soak: az rate error %.4f deg/s (true %.4f), scored %.0f, irregular %.0f | %s\n",
              r["az"].value("rate_err_rms_dps", -1.0), r["az"].value("rate_err_rms_true_dps", -1.0),
              r["az"].value("scored_frames", 0.0), r["az"].value("irregular_frames", 0.0),
              acs.value("timing_note", std::string("fast: no slip")).c_str());
  for (const auto& t : acs["dds"])
    if (t.contains("age_us"))
      std::printf("soak: link %s age p50 %.2f p99 %.2f max %.2f ms\n", t["topic"].get<std::string>().c_str(),
                  t["age_us"]["p50"].get<double>() * 1e-3, t["age_us"]["p99"].get<double>() * 1e-3,
                  t["age_us"]["max"].get<double>() * 1e-3);
  // The scan was scored across the processes, and met the bar.
  ASSERT_TRUE(r["az"].is_object());
  ASSERT_TRUE(r["az"]["rate_err_rms_dps"].is_number()) << r["az"].dump();
  EXPECT_GT(r["az"]["scored_frames"].get<double>(), 2000);
  EXPECT_LT(r["az"]["rate_err_rms_dps"].get<double>(), 0.02);
  EXPECT_NEAR(r["az"]["peak_rate_dps"].get<double>(), 6.0, 0.15);
}

}  // namespace

// What the soak concludes from its watchers' lines (soak/analysis.hpp), on lines written here:
// the time to a safe state and to recovery after a fault, and the gates that must fail when a
// safe state is late, a warning or a reliable loss comes outside the faults' windows, or a
// process ends that no fault killed.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>

#include "runtime/process/deployment_check.hpp"
#include "runtime/registry.hpp"
#include "soak/analysis.hpp"

namespace gondola::soak {
namespace {

using json = nlohmann::json;
using ::testing::HasSubstr;

const DeploymentSpec& soak_deployment() {
  static const DeploymentSpec spec =
      process::load_checked_deployment(std::string(GONDOLA_SOURCE_DIR) + "/deploy/soak.xml", all_components());
  return spec;
}

// A 100 s soak of deploy/soak.xml (acs alone on side 0; pcm and monitor on side 1) with pcm
// stopped for 2 s at 30 s; the ACS's request goes stale 60 ms later and comes back with pcm.
struct Soak {
  SoakInputs in;
  double t0 = 1000;

  Soak() {
    in.spec = &soak_deployment();
    in.t0 = t0;
    in.duration_s = 100;
    in.scan_period_s = 47;
    in.side_of_process = {{"acs", 0}, {"pcm", 1}, {"monitor", 1}};
    in.faults = json::array({{{"fault", "stop pcm 2 s"}, {"kind", "stop"}, {"process", "pcm"}, {"injected_s", 30.0},
                              {"ended_s", 32.0}}});
    for (int side = 0; side < 2; ++side) {
      in.watch[side] = json::array();
      for (const char* p : {"acs", "pcm", "monitor"})
        line(side, 1, "gondola/heartbeat", p, "change", {{"pid", 10}, {"components_safe", 0}, {"components_fault", 0}});
    }
    line(0, 1, "az/telemetry", "", "change", {{"request_status", 0}});
    line(1, 1, "tlm/pivot/telemetry", "", "change", {{"fault", 0}});
    line(1, 1, "el/status", "", "change", {{"state", 4}});
    line(1, 1, "modes/status", "", "change", {{"mode", 2}});
    // pcm's heartbeats stop: both sides see it lost 0.7 s after the stop, fresh 0.1 s after SIGCONT.
    for (int side = 0; side < 2; ++side) {
      line(side, 30.7, "gondola/heartbeat", "pcm", "stale");
      line(side, 32.1, "gondola/heartbeat", "pcm", "fresh");
    }
    line(0, 30.06, "az/telemetry", "", "change", {{"request_status", 2}});
    line(1, 30.3, "modes/status", "", "stale");
    line(1, 32.1, "modes/status", "", "fresh");
    line(0, 32.15, "az/telemetry", "", "change", {{"request_status", 0}});
    // The score, once a second: 0.01 deg/s RMS throughout, 120 scanning frames a second.
    for (int t = 1; t <= 100; ++t)
      line(0, t, "scorer/score", "", "periodic", {{"rate_err_rms_dps", 0.01}, {"scored_frames", 120 * t}, {"mode", 2}});
    in.launches["acs"] = launch({{"acs", 0}});
    in.launches["fc"] = launch({{"pcm", 0}});
    in.launches["ground"] = launch({{"monitor", 0}});
  }
  void line(int side, double t, const std::string& topic, const std::string& key, const std::string& what,
            json values = nullptr) {
    json l = {{"t", t0 + t}, {"topic", topic}, {"key", key}, {"what", what}};
    if (!values.is_null()) l["values"] = values;
    in.watch[side].push_back(l);
  }
  // A launcher's report where each process ended `unstopped` times before being stopped at the end.
  static json launch(std::map<std::string, int> unstopped) {
    json r = {{"processes", json::object()}};
    for (const auto& [p, n] : unstopped) {
      json exits = json::array();
      for (int i = 0; i < n; ++i) exits.push_back({{"status", "killed by SIGKILL"}, {"failed", true}, {"stopped", false}});
      exits.push_back({{"status", "exit 0"}, {"failed", false}, {"stopped", true}});
      r["processes"][p] = {{"restarts", n}, {"exits", exits}};
    }
    return r;
  }
};

TEST(SoakAnalysis, AStoppedFlightComputerIsSeenSafeLostAndRecoveredInTime) {
  Soak s;
  const json r = analyse(s.in);
  ASSERT_EQ(r["faults"].size(), 1u);
  const json& f = r["faults"][0];
  ASSERT_EQ(f["safe_states"].size(), 1u) << "stopping pcm triggers the ACS's 0 deg/s only";
  EXPECT_NEAR(f["safe_states"][0]["after_s"].get<double>(), 0.06, 1e-9);
  EXPECT_NEAR(f["lost_detected_after_s"]["pcm seen lost from side 0"].get<double>(), 0.7, 1e-9);
  EXPECT_NEAR(f["recovered_after_s"].get<double>(), 0.15, 1e-9);
  EXPECT_NEAR(f["rate_error_window_rms_dps"].get<double>(), 0.01, 1e-9);
  EXPECT_TRUE(r["passed"].get<bool>()) << r["failures"].dump();
}

TEST(SoakAnalysis, ASafeStateLaterThanASecondFailsTheGate) {
  Soak s;
  for (auto& l : s.in.watch[0])
    if (l.contains("values") && l["values"].value("request_status", 0) == 2) l["t"] = s.t0 + 31.2;
  const json r = analyse(s.in);
  EXPECT_FALSE(r["passed"].get<bool>());
  EXPECT_THAT(r["failures"].dump(), HasSubstr("az: rate request lost, 0 deg/s after 1.200 s"));
}

TEST(SoakAnalysis, AWarningOrAReliableLossOutsideTheWindowsFailsTheGates) {
  Soak s;
  s.line(1, 70, "gondola/events", "modes", "sample", {{"severity", 2}, {"key", "pointing_stale"}, {"text", "x"}, {"count", 1}});
  s.line(1, 31, "gondola/events", "pivot", "sample", {{"severity", 2}, {"key", "rw_state_stale"}, {"text", "y"}, {"count", 1}});
  s.line(0, 60, "gondola/links", "acs/modes/az_rate_request/1", "change", {{"reliable", true}, {"lost", 0}});
  s.line(0, 80, "gondola/links", "acs/modes/az_rate_request/1", "change", {{"reliable", true}, {"lost", 3}});
  const json r = analyse(s.in);
  EXPECT_EQ(r["unexpected_events"].size(), 1u) << "the one inside the stop's window is expected";
  EXPECT_EQ(r["reliable_lost_outside_windows"].get<int>(), 3);
  EXPECT_FALSE(r["passed"].get<bool>());
}

// A warning raised just after the machine itself stalled (the probe beside the processes woke
// 60 ms late then) is the host's: listed with that stall, not a gate failure; one without such a
// stall still fails.
TEST(SoakAnalysis, AWarningDuringAStallOfTheHostIsTheHostsAndOneWithoutStillFails) {
  Soak s;
  s.line(1, 70, "gondola/events", "modes", "sample", {{"severity", 2}, {"key", "pointing_stale"}, {"text", "x"}, {"count", 1}});
  s.in.host_stalls = json::array({{{"cpu", 0}, {"kind", "late wake-up"}, {"from_s", 69.9}, {"to_s", 69.96}, {"ms", 59.0}}});
  json r = analyse(s.in);
  EXPECT_EQ(r["unexpected_events"].size(), 0u);
  ASSERT_EQ(r["events_during_host_stalls"].size(), 1u);
  EXPECT_EQ(r["events_during_host_stalls"][0]["host_stall"]["ms"].get<double>(), 59.0);
  EXPECT_TRUE(r["passed"].get<bool>()) << r["failures"].dump();
  EXPECT_THAT(summary_text(r), HasSubstr("host stalls seen beside the processes 1 (longest 59 ms); events during them 1"));
  // The same stall 10 s earlier explains nothing.
  s.in.host_stalls[0]["from_s"] = 59.9;
  s.in.host_stalls[0]["to_s"] = 59.96;
  r = analyse(s.in);
  EXPECT_EQ(r["unexpected_events"].size(), 1u);
  EXPECT_FALSE(r["passed"].get<bool>());
}

TEST(SoakAnalysis, AProcessThatEndsWithoutBeingKilledFailsTheGate) {
  Soak s;
  s.in.launches["fc"] = Soak::launch({{"pcm", 1}});
  const json r = analyse(s.in);
  EXPECT_THAT(r["failures"].dump(), HasSubstr("pcm ended 1 times, the soak killed it 0 times"));
}

TEST(SoakAnalysis, AnErrorThatStaysAboveTheBarAfterRecoveryFailsTheGate) {
  Soak s;
  // From 33 s on the score's RMS grows as if every new frame erred by 0.05 deg/s.
  for (auto& l : s.in.watch[0]) {
    if (l["topic"] != "scorer/score") continue;
    const double t = l["t"].get<double>() - s.t0, n = l["values"]["scored_frames"].get<double>();
    if (t < 33) continue;
    const double n0 = 120 * 33, ss = 0.01 * 0.01 * n0 + 0.05 * 0.05 * (n - n0);
    l["values"]["rate_err_rms_dps"] = std::sqrt(ss / n);
  }
  const json r = analyse(s.in);
  EXPECT_TRUE(r["faults"][0]["rate_error_under_bar_after_s"].is_null());
  EXPECT_THAT(r["failures"].dump(), HasSubstr("az rate error not back under 0.020 deg/s RMS"));
}

TEST(SoakAnalysis, TheScanPeriodIsTheSineScansFromItsAmplitudeAndAcceleration) {
  closed_loop::Scenario sc;
  closed_loop::TimedCommand c;
  c.command.mode(2);
  c.command.amplitude_deg(45);
  c.command.accel_dps2(0.8);
  sc.commands.push_back(c);
  EXPECT_NEAR(scan_period_s(sc), 47.12, 0.01);  // 2 pi sqrt(45 / 0.8)
}

}  // namespace
}  // namespace gondola::soak

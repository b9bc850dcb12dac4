// The closed loop on simulated time (deploy/sim.xml, plant + all control components) reproduces
// docs/control-system.md §6: short runs of the three scenarios, asserting the paper's results, and
// determinism.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include <cmath>
#include <string>

#include "runtime/registry.hpp"
#include "runtime/process/runner.hpp"
#include "sim/closed_loop/closed_loop_run.hpp"

namespace gondola {
namespace {

const std::string kSource = GONDOLA_SOURCE_DIR;

nlohmann::json run(const std::string& scenario, double duration_s) {
  process::RunOptions o;
  o.deployment_file = kSource + "/deploy/sim.xml";
  o.duration_s = duration_s;
  o.quiet = true;
  return closed_loop::run_closed_loop(o, scenario, all_components());
}

// Scanning runs are shared by the tests that read them (each costs seconds of CPU). The sine-scan
// scenario steps the elevation at the four turn-arounds after t = 280 s.
constexpr double kSineScanS = 380;
const nlohmann::json& sine_scan() {
  static const nlohmann::json r = run("sine-scan", kSineScanS);
  return r;
}

TEST(SineScan, ReachesThePeakRateAndPeriodOfTheCanonicalScan) {
  const auto& az = sine_scan()["az"];
  // omega_pk = sqrt(0.8 * 45) = 6 deg/s; T = 2 pi sqrt(45 / 0.8) = 47.12 s.
  EXPECT_NEAR(az["peak_rate_dps"].get<double>(), 6.0, 0.1);
  EXPECT_NEAR(az["period_s"].get<double>(), 47.12, 0.5);
}

TEST(SineScan, RateErrorIsBelowTwoHundredthsOfADegreePerSecondRms) {
  const auto& az = sine_scan()["az"];
  ASSERT_GT(az["scored_frames"].get<double>(), 5000);  // three periods of scanning frames, turn-arounds out
  EXPECT_LT(az["rate_err_rms_dps"].get<double>(), 0.02);
  // Without the gyro's noise the loop itself does better.
  EXPECT_LT(az["rate_err_rms_true_dps"].get<double>(), az["rate_err_rms_dps"].get<double>());
  // The gyro noise at the frame rate is about half the bar, as in the paper.
  EXPECT_GT(az["gyro_noise_rms_dps"].get<double>(), 0.005);
  EXPECT_LT(az["gyro_noise_rms_dps"].get<double>(), 0.015);
}

TEST(SineScan, EveryTaskRanAllItsTicks) {
  const auto& tasks = sine_scan()["tasks"];
  EXPECT_EQ(tasks["fast"]["ticks"].get<uint64_t>(), static_cast<uint64_t>(13000 * kSineScanS));
  EXPECT_EQ(tasks["frame"]["ticks"].get<uint64_t>(), static_cast<uint64_t>(120 * kSineScanS));
}

TEST(SineScan, ElevationStepsLandInsideTheirTurnAround) {
  // docs/control-system.md §5: steps are timed to land inside the turn-around. The request changes
  // as the scan comes within 1 deg of an endpoint; it is back out of that 1 deg t_w later.
  const double period_s = 2 * M_PI * std::sqrt(45.0 / 0.8);
  const double window_s = period_s / M_PI * std::acos(1.0 - 1.0 / 45.0);  // 3.17 s
  const auto& el = sine_scan()["el"];
  ASSERT_GE(el["steps"].get<int>(), 4) << el.dump();  // four up, then the way back down
  for (const auto& step : el["step_list"]) {
    EXPECT_NEAR(std::abs(step["to_deg"].get<double>() - step["from_deg"].get<double>()), 0.25, 1e-9);
    ASSERT_TRUE(step["settle_time_s"].is_number()) << step.dump();
    EXPECT_LT(step["settle_time_s"].get<double>(), window_s) << step.dump();
    EXPECT_LT(step["settled_err_deg"].get<double>(), 0.02) << step.dump();
  }
}

TEST(StopAfterScan, TheWheelRingsDownAsE5Predicts) {
  const auto r = run("stop-after-scan", 300);
  const auto& osc = r["rw"]["stop_oscillation"];
  ASSERT_TRUE(osc["measured_period_s"].is_number()) << osc.dump();
  const double tp = osc["predicted_period_s"], tm = osc["measured_period_s"];
  const double zp = osc["predicted_damping"], zm = osc["measured_damping"];
  EXPECT_NEAR(tm / tp, 1.0, 0.10) << osc.dump();
  EXPECT_NEAR(zm / zp, 1.0, 0.10) << osc.dump();
}

TEST(ElevationSteps, EveryStepSettlesWithinFourEncoderCountsAndSlewsAtTheDriveLimit) {
  const auto r = run("el-steps", 240);  // the small steps and the long slew 45 -> 20 deg
  const auto& el = r["el"];
  ASSERT_GE(el["steps"].get<int>(), 4);
  EXPECT_EQ(el["steps_arrived"].get<int>(), el["steps"].get<int>());
  EXPECT_LT(el["settled_err_max_deg"].get<double>(), 0.02);
  // 10 kHz through the actuator geometry: about 0.2 deg/s over the range.
  EXPECT_NEAR(el["slew_rate_avg_dps"].get<double>(), 0.2, 0.02);
}

TEST(Goto, ArrivesAndComesBackWithoutRunningAway) {
  // 150 -> 198 deg, then back to 150 at t = 75 s: the wheel alone stops the gondola each time.
  const auto at_198 = run("goto", 74);
  EXPECT_NEAR(at_198["components"]["plant"]["final_az_deg"].get<double>(), 198.0, 0.1);
  const auto back = run("goto", 150);
  EXPECT_NEAR(back["components"]["plant"]["final_az_deg"].get<double>(), 150.0, 0.1);
  // The wheel kept the gondola's momentum within its back-EMF limit (~550 deg/s).
  EXPECT_LT(back["rw"]["speed_max_abs_dps"].get<double>(), 500.0);
}

// A busy host replayed on simulated time (sim/scenarios/sine-scan-busy-host.xml): the 13 kHz and
// the 120 Hz task held back 5 ms in every 40 ms, as this VM's host did to the distributed
// deployment (12.5 % of the fast releases lost), and the links between them up to 8 ms late. The
// loop rides through: the plant and the RW loop share a task, so a stall is a late tick for both,
// not a lost link, and the scan law projects late pointing. (When the inputs of one task aged in
// time, the plant switched the wheel drive off ~2000 times here, the request notched at the first
// turn-around and the score was 0.053 deg/s; 0.26 with 8 ms stalls.)
TEST(BusyHost, TheScanMeetsTheBarThroughStallsAndLateLinks) {
  const auto r = run("sine-scan-busy-host", 80);
  EXPECT_GT(r["tasks"]["fast"]["slips"].get<double>(), 0.1 * 13000 * 80);
  const auto& az = r["az"];
  ASSERT_GT(az["scored_frames"].get<double>(), 4000);
  EXPECT_LT(az["rate_err_rms_dps"].get<double>(), 0.02);
  EXPECT_LT(az["rate_err_rms_true_dps"].get<double>(), 0.01);
  // The wheel's command comes from its own task: never stale after the first tick.
  EXPECT_LE(r["stale_input_steps"]["plant.rw_command"].get<uint64_t>(), 1u);
  for (const auto& e : r["events"]) EXPECT_NE(e["text"].get<std::string>().rfind("rw_command stale", 0), 0u) << e.dump();
}

TEST(Determinism, TwoRunsGiveTheSameReportApartFromWallTime) {
  auto a = run("sine-scan", 40), b = run("sine-scan", 40);
  for (auto* r : {&a, &b}) {
    r->erase("wall_time_s");
    r->erase("realtime_factor");
  }
  EXPECT_EQ(a.dump(), b.dump());
}

}  // namespace
}  // namespace gondola

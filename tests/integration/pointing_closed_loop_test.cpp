// The pointing solution in closed loop (docs/pointing.md): the modes steer on it, built from the
// plant's gyros and star cameras, never on the plant's truth. Twenty minutes of the science scan
// on simulated time with wind: sub-arcminute pointing, the rate bar met, the yaw bias found; and
// the same scan with a sensor failing for ten minutes (the star cameras, the DGPS, all of them):
// the solution degrades as its own uncertainty says, the scan goes on, and the first fixes after
// the outage bring it back.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include <cmath>
#include <string>

#include "runtime/process/runner.hpp"
#include "runtime/registry.hpp"
#include "sim/closed_loop/closed_loop_run.hpp"

namespace gondola {
namespace {

const std::string kSource = GONDOLA_SOURCE_DIR;

nlohmann::json run(const std::string& scenario) {
  process::RunOptions o;
  o.deployment_file = kSource + "/deploy/sim.xml";
  o.quiet = true;
  return closed_loop::run_closed_loop(o, scenario, all_components());
}

TEST(PointingInClosedLoop, TwentyMinutesOfScienceScanInWindPointSubArcminuteOnTheSensors) {
  const nlohmann::json r = run("science-scan-wind");
  const auto& p = r["pointing"];
  ASSERT_GT(p["compared"].get<double>(), 120.0 * 1100) << "a solution every frame after its 30 s warm-up";
  EXPECT_LT(p["az_err_rms_arcmin"].get<double>(), 1.0);  // the paper's "sub-arcminute"
  EXPECT_LT(p["el_err_rms_arcmin"].get<double>(), 1.0);
  // Its own sigma is honest: the error in sigmas has an RMS near 1, and stays inside 3 sigma.
  EXPECT_LT(p["az_err_in_sigmas_rms"].get<double>(), 1.5);
  EXPECT_GT(p["az_within_3_sigma"].get<double>(), 0.99);
  // The yaw gyro's bias (1 deg/h, wandering) found within 10 % after 20 minutes; after 10 it is
  // not yet: the angle random walk bounds it to ~0.16 deg/h there (docs/pointing.md).
  EXPECT_NEAR(p["gyro_bias_yaw_estimate_dph"].get<double>(), p["gyro_bias_yaw_true_dph"].get<double>(),
              0.1 * std::abs(p["gyro_bias_yaw_true_dph"].get<double>()));
  EXPECT_LT(r["az"]["rate_err_rms_dps"].get<double>(), 0.02);
  EXPECT_LT(r["az"]["rate_err_rms_whole_periods_dps"].get<double>(), 0.02);
  const auto& estimator = r["components"]["pointing"];
  EXPECT_GT(estimator["fixes_accepted"].get<double>(), 5000.0) << "the DGPS at 5 Hz and the star cameras";
  EXPECT_EQ(estimator["resets"].get<double>(), 0.0);
}

// What every sensor failure must leave true: the solution inside its own 3 sigma, the scan going
// on (the rate bar met, no frame without a solution), no restart of the filter.
void expect_the_scan_went_on_honestly(const nlohmann::json& r) {
  EXPECT_GT(r["pointing"]["az_within_3_sigma"].get<double>(), 0.99);
  EXPECT_LT(r["az"]["rate_err_rms_dps"].get<double>(), 0.02);
  EXPECT_EQ(r["az"]["interrupted_frames"].get<double>(), 0.0);
  EXPECT_EQ(r["components"]["pointing"]["resets"].get<double>(), 0.0);
}

TEST(PointingInClosedLoop, WithoutStarCamerasForTenMinutesTheDgpsHoldsTheSolution) {
  const nlohmann::json r = run("star-cameras-out");
  const auto& p = r["pointing"];
  EXPECT_LT(p["az_err_rms_arcmin"].get<double>(), 1.0);
  EXPECT_LT(p["az_err_max_arcmin"].get<double>(), 3.0);
  EXPECT_LT(std::abs(p["az_err_last_arcmin"].get<double>()), 1.0);
  expect_the_scan_went_on_honestly(r);
}

TEST(PointingInClosedLoop, WithoutAnyAbsoluteSensorForTenMinutesItDegradesAsItsSigmaSaysAndRecovers) {
  const nlohmann::json r = run("absolute-sensors-out");
  const auto& p = r["pointing"];
  // Degraded: more than an arcminute off during the outage, its sigma grown to several.
  EXPECT_GT(p["az_err_max_arcmin"].get<double>(), 1.0);
  EXPECT_GT(p["az_sigma_max_arcmin"].get<double>(), 2.0);
  // Recovered by the end (300 s after the sensors came back).
  EXPECT_LT(std::abs(p["az_err_last_arcmin"].get<double>()), 1.0);
  expect_the_scan_went_on_honestly(r);
}

TEST(PointingInClosedLoop, ADgpsDropoutOfTenMinutesLeavesTheStarCamerasToCarryIt) {
  const nlohmann::json r = run("dgps-out");
  const auto& p = r["pointing"];
  EXPECT_LT(p["az_err_rms_arcmin"].get<double>(), 1.0);
  // Fewer fixes than with the DGPS all along: 10 minutes of 5 Hz are missing (3000).
  EXPECT_LT(r["components"]["pointing"]["fixes_accepted"].get<double>(), 6252.0 - 2500.0);
  expect_the_scan_went_on_honestly(r);
}

}  // namespace
}  // namespace gondola

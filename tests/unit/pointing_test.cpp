// The pointing solution (docs/pointing.md): the azimuth filter alone (bias estimation, late fixes,
// the gate, the wrap at 360), then the PointingEstimator component driven through its ports as a
// deployment connects them (gyro angles, star cameras, encoders).
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <map>
#include <random>

#include "components/pointing/azimuth_filter.hpp"
#include "components/pointing/pointing_estimator.hpp"
#include "runtime/harness.hpp"

namespace gondola::pointing {
namespace {

constexpr double kArwDegPerRtS = 0.067 / 60.0;

uint64_t total_of(const EventLog& log, const std::string& key) {
  for (std::size_t id = 0; id < log.kinds(); ++id)
    if (log.key(static_cast<EventLog::Id>(id)) == key) return log.total(static_cast<EventLog::Id>(id));
  return 0;
}

// A gondola at rest seen by a gyro with a constant bias and white rate noise, fixed by a star
// camera every `fix_every_s`: the bias estimate converges on the truth within its own sigma, and
// that sigma shrinks as ARW / sqrt(T) says (the angle random walk bounds what fixes can tell).
TEST(AzimuthFilter, EstimatesAConstantGyroBiasFromRepeatedFixes) {
  AzimuthFilter f;
  std::mt19937_64 rng(7);
  std::normal_distribution<double> unit(0.0, 1.0);
  const double bias_dps = 1.0 / 3600.0, dt = 1.0 / 120.0, fix_sigma_deg = 5.0 / 3600.0;
  const double true_az = 123.0;
  ASSERT_EQ(f.fix(true_az, fix_sigma_deg, 0.0, 0.0), FixOutcome::initialized);
  double worst_z = 0.0;
  for (int k = 1; k <= 120 * 600; ++k) {
    f.propagate((bias_dps + kArwDegPerRtS / std::sqrt(dt) * unit(rng)) * dt, dt);
    if (k % 120 == 0) {
      ASSERT_NE(f.fix(true_az + fix_sigma_deg * unit(rng), fix_sigma_deg, 0.0, 0.0), FixOutcome::refused);
      worst_z = std::max(worst_z, std::abs(f.az_deg() - true_az) / f.az_sigma_deg());
    }
  }
  EXPECT_NEAR(f.bias_dps(), bias_dps, 3.0 * f.bias_sigma_dps());
  // After 600 s the bias is known to about ARW / sqrt(600 s) (~0.16 deg/h), not better.
  EXPECT_NEAR(f.bias_sigma_dps() * 3600.0, kArwDegPerRtS / std::sqrt(600.0) * 3600.0, 0.1);
  EXPECT_LT(worst_z, 4.5);
}

// A fix of where the gondola was tau seconds ago, while it turned since, says the same as a fix of
// where it is now: with the estimate exactly right, its innovation is zero.
TEST(AzimuthFilter, ALateFixIsComparedWithTheEstimateProjectedBackThroughTheGyros) {
  AzimuthFilter f;
  f.fix(10.0, 0.001, 0.0, 0.0);
  const double rate_dps = 6.0, dt = 1.0 / 120.0;
  for (int k = 0; k < 12; ++k) f.propagate(rate_dps * dt, dt);  // 0.1 s at 6 deg/s: 10.6 deg now
  EXPECT_NEAR(f.az_deg(), 10.6, 1e-9);
  // Exposed 0.1 s ago at 10 deg; the gyros turned 0.6 deg since.
  EXPECT_EQ(f.fix(10.0, 0.001, 0.1, 0.6), FixOutcome::accepted);
  EXPECT_NEAR(f.last_innovation_deg(), 0.0, 1e-9);
  // Read as if it were current, the same fix would be 0.6 deg off and pull the estimate back.
  AzimuthFilter naive = f;
  naive.fix(10.0, 0.001, 0.0, 0.0);
  EXPECT_NEAR(naive.last_innovation_deg(), -0.6, 1e-6);
}

TEST(AzimuthFilter, AFixFarOutsideItsGateIsRefusedAndChangesNothing) {
  AzimuthFilter f;
  f.fix(200.0, 5.0 / 3600.0, 0.0, 0.0);
  f.propagate(0.0, 1.0);
  const double az = f.az_deg(), sigma = f.az_sigma_deg(), bias = f.bias_dps();
  EXPECT_EQ(f.fix(201.0, 5.0 / 3600.0, 0.0, 0.0), FixOutcome::refused);
  EXPECT_EQ(f.az_deg(), az);
  EXPECT_EQ(f.az_sigma_deg(), sigma);
  EXPECT_EQ(f.bias_dps(), bias);
  EXPECT_GT(std::abs(f.last_innovation_deg() / f.last_innovation_sigma_deg()), 5.0);
}

TEST(AzimuthFilter, AFixAcrossNorthIsASmallCorrectionNotAWholeTurn) {
  AzimuthFilter f;
  f.fix(359.99, 0.01, 0.0, 0.0);
  EXPECT_EQ(f.fix(0.01, 0.01, 0.0, 0.0), FixOutcome::accepted);
  EXPECT_NEAR(f.last_innovation_deg(), 0.02, 1e-9);
  EXPECT_TRUE(f.az_deg() > 359.99 || f.az_deg() < 0.01) << f.az_deg();
}

TEST(AzimuthFilter, WithoutFixesItsUncertaintyGrowsAsTheGyrosDrift) {
  AzimuthFilter f;
  f.fix(0.0, 1.0 / 3600.0, 0.0, 0.0);
  double previous = f.az_sigma_deg();
  for (int minute = 1; minute <= 10; ++minute) {
    for (int k = 0; k < 60 * 120; ++k) f.propagate(0.0, 1.0 / 120.0);
    EXPECT_GT(f.az_sigma_deg(), previous);
    previous = f.az_sigma_deg();
  }
  // Unknown bias (5 deg/h prior) over 600 s: 0.83 deg, and the ARW's 0.027 deg beside it.
  EXPECT_NEAR(f.az_sigma_deg(), std::hypot(5.0 / 3600.0 * 600.0, kArwDegPerRtS * std::sqrt(600.0)), 0.01);
}

double metric(const Component& c, const std::string& name) {
  struct Sink : MetricSink {
    std::map<std::string, double> values;
    void metric(const std::string& n, double v) override { values[n] = v; }
  } sink;
  c.report(sink);
  return sink.values.at(name);
}

// The component, driven through its ports at 120 Hz.
class Estimator : public ::testing::Test {
 protected:
  PointingEstimator pointing{"pointing"};
  hand::Harness h;
  Output<msg::GyroAngles>& gyro = h.drive(pointing.gyro);
  Output<msg::StarCameraSolution>& camera0 = h.drive(pointing.star_camera_0);
  Output<msg::ElevationEncoders>& encoders = h.drive(pointing.encoders);
  Output<msg::AzimuthFix>& dgps = h.drive(pointing.dgps);
  Input<msg::PointingSolution>& solution = h.watch(pointing.solution);
  std::vector<Tick> frames = hand::ticks(120, 120 * 30);
  size_t k = 0;
  // The gondola turns at rate_dps; the gyro reads it plus the Earth's rotation plus its bias.
  double rate_dps = 0.0, bias_dps = 2.0 / 3600.0, az0_deg = 100.0;
  bool gyro_alive = true;

  void SetUp() override {
    pointing.configure();
    pointing.start();
  }
  double true_az(double t_s) const { return az0_deg + rate_dps * t_s; }
  double earth_dps() const { return -15.04 / 3600.0 * std::sin(-77.85 * M_PI / 180.0); }

  // One frame; a camera fix (exact) when `fix`, exposed at the frame's start and delivered now.
  void frame(bool fix = false) {
    const Tick& t = frames[k++];
    h.at(t);
    const double t_s = t.time_s();
    if (gyro_alive) {
      msg::GyroAngles g;
      g.yaw_angle_deg((rate_dps + earth_dps() + bias_dps) * t_s);
      g.integrated_s(t_s);
      g.samples(k);
      g.valid(true);
      gyro.write(g);
    }
    msg::ElevationEncoders e;
    e.port_deg(40.0);
    e.starboard_deg(40.0);
    encoders.write(e);
    if (fix) {
      msg::StarCameraSolution c;
      c.az_deg(std::fmod(true_az(t_s), 360.0));
      c.el_deg(40.01);
      c.sigma_arcsec(5.0);
      c.latency_s(0.0);
      c.valid(true);
      camera0.write(c);
    }
    pointing.step(t);
  }
};

TEST_F(Estimator, IsInvalidUntilTheFirstStarCameraFixThenTracksTheGyros) {
  for (int i = 0; i < 60; ++i) frame();
  ASSERT_TRUE(solution.has_value());
  EXPECT_FALSE(solution->valid()) << "no absolute fix yet: the modes must not act on it";
  EXPECT_EQ(solution->sensors(), 1 | 8);  // gyros and encoders, no camera
  frame(true);
  EXPECT_TRUE(solution->valid());
  EXPECT_EQ(solution->sensors(), 1 | 2 | 8);
  rate_dps = 0.0;
  for (int i = 0; i < 120; ++i) frame();
  // Bias not yet estimated: 2 deg/h over one second is 2 arcsec of drift, within the sigma.
  EXPECT_NEAR(solution->az_deg(), az0_deg, 3.0 * solution->az_sigma_arcmin() / 60.0);
  EXPECT_NEAR(solution->el_deg(), 40.01, 1e-5) << "the encoders' offset comes from the camera's elevation";
}

TEST_F(Estimator, LearnsTheGyroBiasFromFixesAndTakesTheEarthsRotationOut) {
  frames = hand::ticks(120, 120 * 120);
  for (int s = 0; s < 120; ++s)
    for (int i = 0; i < 120; ++i) frame(i == 0);
  // Exact fixes once a second for two minutes: the bias is found within what the filter's own
  // gyro noise model lets it believe (it expects 0.067 deg/sqrt(h) of random walk between fixes).
  EXPECT_NEAR(solution->gyro_bias_yaw_dph(), 2.0, 0.05);
  EXPECT_LT(std::abs(solution->gyro_bias_yaw_dph() - 2.0), 3.0 * pointing.filter().bias_sigma_dps() * 3600.0);
  EXPECT_NEAR(solution->az_rate_dps() * 3600.0, 0.0, 0.05) << "the Earth's 14.7 deg/h and the bias taken out";
}

TEST_F(Estimator, StaleGyrosMakeTheSolutionInvalidAndAGyroThatRestartsNeedsAFixAgain) {
  frame(true);
  for (int i = 0; i < 10; ++i) frame();
  ASSERT_TRUE(solution->valid());
  gyro_alive = false;
  for (int i = 0; i < 20; ++i) frame();  // 167 ms without gyros: stale after 100 ms
  EXPECT_FALSE(solution->valid());
  gyro_alive = true;
  frame();
  EXPECT_TRUE(solution->valid()) << "the integrated angle covers the gap: nothing was lost";
  // The gyro counts from zero again (its process restarted).
  frames = hand::ticks(120, 120, k);
  k = 0;
  msg::GyroAngles g;
  g.integrated_s(0.01);
  g.samples(1);
  g.valid(true);
  h.at(frames[k]);
  gyro.write(g);
  pointing.step(frames[k++]);
  EXPECT_FALSE(solution->valid());
  EXPECT_EQ(total_of(pointing.events(), "gyro_restarted"), 1u);
}

TEST_F(Estimator, AFirstFixExposedBeforeTheFirstGyroAngleStartsTheSolutionWithAWiderSigma) {
  // The gyros' first angles were lost (a DDS link forming); the first fix was exposed 0.3 s
  // before the first that arrived.
  rate_dps = 0.5;
  gyro_alive = false;
  for (int i = 0; i < 36; ++i) frame();
  gyro_alive = true;
  frame();
  frame();
  h.at(frames[k]);
  msg::StarCameraSolution c;
  const double exposed_s = frames[k].time_s() - 0.3;
  c.az_deg(true_az(exposed_s));
  c.el_deg(40.0);
  c.sigma_arcsec(5.0);
  c.latency_s(0.3);
  c.valid(true);
  camera0.write(c);
  frame();
  ASSERT_TRUE(solution->valid());
  // 0.5 deg/s over the ~0.28 s gap: sigma widened to ~0.14 deg, which covers the error made.
  EXPECT_GT(solution->az_sigma_arcmin(), 5.0);
  EXPECT_LT(std::abs(solution->az_deg() - true_az(frames[k - 1].time_s())) * 60.0, 3.0 * solution->az_sigma_arcmin());
  // The same late fix once the solution runs is not used: it predates what the frame remembers.
  h.at(frames[k]);
  camera0.write(c);
  frame();
  EXPECT_EQ(metric(pointing, "fixes_too_late"), 1.0);
  EXPECT_EQ(metric(pointing, "fixes_accepted"), 1.0);
}

// A gyro reading 0.5 deg/s that the gondola does not turn (a gyro fault the filter cannot see):
// every fix is refused as an outlier until, after reset_after_refused in a row, the solution
// starts again from the next fix, and says so.
TEST_F(Estimator, FixesRefusedInARowRestartTheSolutionFromTheNextFix) {
  frame(true);
  bias_dps = 0.5;  // the gyro's error, unmodelled
  int refused_before_reset = 0;
  for (int s = 1; s <= 12 && metric(pointing, "resets") == 0.0; ++s) {
    for (int i = 0; i < 120; ++i) frame(i == 0);
    refused_before_reset = static_cast<int>(metric(pointing, "fixes_refused"));
  }
  EXPECT_EQ(metric(pointing, "resets"), 1.0);
  EXPECT_EQ(refused_before_reset, 6);
  EXPECT_EQ(total_of(pointing.events(), "pointing_reset"), 1u);
  frame(true);
  EXPECT_TRUE(solution->valid());
  EXPECT_NEAR(solution->az_deg(), az0_deg, 1e-3) << "started again from the camera";
}

TEST_F(Estimator, TheDgpsAloneGivesAnAzimuthToItsOwnSigmaAndNoElevationOffset) {
  for (int i = 0; i < 120 * 10; ++i) {
    if (i % 24 == 0) {  // 5 Hz, exact, said to be 0.1 deg
      h.at(frames[k]);
      msg::AzimuthFix d;
      d.az_deg(true_az(frames[k].time_s()));
      d.sigma_deg(0.1);
      d.latency_s(0.0);
      d.valid(true);
      dgps.write(d);
    }
    frame();
  }
  ASSERT_TRUE(solution->valid());
  EXPECT_EQ(solution->sensors(), 1 | 8 | 16);
  // Within its sigma of the truth (the gyro's 2 deg/h bias, still mostly unknown, drifts it).
  EXPECT_NEAR(solution->az_deg(), az0_deg, 3.0 * solution->az_sigma_arcmin() / 60.0);
  // 50 fixes of 6 arcmin against the gyros: well under the sigma of one.
  EXPECT_LT(solution->az_sigma_arcmin(), 6.0 / 3.0);
  EXPECT_NEAR(solution->el_deg(), 40.0, 1e-9) << "the DGPS says nothing of elevation";
  EXPECT_LT(solution->star_camera_age_s(), 0.0) << "no star camera fix yet";
}

TEST_F(Estimator, ABrokenGyroSampleIsNotIntegrated) {
  frame(true);
  frame();
  const double az = solution->az_deg();
  for (const double bad : {std::nan(""), std::numeric_limits<double>::infinity()}) {
    h.at(frames[k]);
    msg::GyroAngles g;
    g.yaw_angle_deg(bad);
    g.integrated_s(frames[k].time_s());
    g.samples(k);
    g.valid(true);
    gyro.write(g);
    pointing.step(frames[k++]);
    EXPECT_TRUE(std::isfinite(solution->az_deg()));
  }
  frame();
  EXPECT_TRUE(solution->valid());
  EXPECT_NEAR(solution->az_deg(), az, 1e-4) << "the next good sample carries on from the last good one";
}

// Found by tests/fuzz/pointing_fuzz.cpp: each of these once put an infinity or a NaN into a
// solution marked valid.
TEST_F(Estimator, AFixSaidToBeWorseThanTenDegreesIsNotUsed) {
  frame();
  h.at(frames[k]);
  msg::StarCameraSolution c;
  c.az_deg(100.0);
  c.el_deg(40.0);
  c.sigma_arcsec(1e308);  // its sigma would make the covariance infinite
  c.valid(true);
  camera0.write(c);
  frame();
  EXPECT_FALSE(solution->valid());
  frame(true);
  EXPECT_TRUE(solution->valid());
  EXPECT_TRUE(std::isfinite(solution->az_sigma_arcmin()));
}

TEST_F(Estimator, EncodersReadingBeyondATurnAreBrokenAndTheSolutionSaysSo) {
  frame(true);
  ASSERT_TRUE(solution->valid());
  h.at(frames[k]);
  msg::ElevationEncoders e;
  e.port_deg(1e300);
  e.starboard_deg(40.0);
  encoders.write(e);
  pointing.step(frames[k++]);
  EXPECT_FALSE(solution->valid());
  EXPECT_TRUE(std::isfinite(solution->el_rate_dps()));
}

TEST_F(Estimator, AGyroSampleFasterThanAnyGyroReadsIsSkipped) {
  frame(true);
  frame();
  const double az = solution->az_deg();
  h.at(frames[k]);
  msg::GyroAngles g;
  g.yaw_angle_deg(1e300);
  g.integrated_s(frames[k].time_s());
  g.samples(k);
  g.valid(true);
  gyro.write(g);
  pointing.step(frames[k++]);
  frame();
  EXPECT_TRUE(solution->valid());
  EXPECT_NEAR(solution->az_deg(), az, 1e-4);
  EXPECT_TRUE(std::isfinite(solution->az_rate_dps()));
}

TEST_F(Estimator, AGyroCountThatJumpsFurtherThanAnyGapRestartsTheSolution) {
  frame(true);
  ASSERT_TRUE(solution->valid());
  h.at(frames[k]);
  msg::GyroAngles g;
  g.integrated_s(1e6);
  g.samples(k + 1);
  g.valid(true);
  gyro.write(g);
  pointing.step(frames[k++]);
  EXPECT_FALSE(solution->valid());
  EXPECT_EQ(total_of(pointing.events(), "gyro_restarted"), 1u);
}

TEST_F(Estimator, ABrokenStarCameraSampleIsIgnored) {
  frame(true);
  const double az = solution->az_deg();
  h.at(frames[k]);
  msg::StarCameraSolution c;
  c.az_deg(std::nan(""));
  c.el_deg(40.0);
  c.sigma_arcsec(5.0);
  c.valid(true);
  camera0.write(c);
  frame();
  EXPECT_TRUE(solution->valid());
  EXPECT_TRUE(std::isfinite(solution->az_deg()));
  EXPECT_NEAR(solution->az_deg(), az, 1e-5) << "a frame of the unestimated bias's drift, no jump";
}

}  // namespace
}  // namespace gondola::pointing

#pragma once
// Three rate gyros on the gondola (forward-right-down axes: roll about the boresight's horizontal
// direction, pitch about the horizontal axis at az + 90 deg, yaw about the downward vertical, so
// +yaw = +az as in docs/signs.md). Each output sample is the mean true rate over the interval
// since the previous sample (the angle increment over the interval, as a rate-integrating gyro
// reports it), plus the Earth's rotation, a constant bias and white rate noise, then quantized.
// The output is held between samples. Each bias wanders as a random walk (bias instability) from
// its starting value; the output's angles are the samples integrated (rate times interval), as a
// rate-integrating gyro's angle counter reads.
//
// White rate noise of angle random walk N (deg/sqrt(s)) averaged over dt has sigma = N / sqrt(dt):
// 0.067 deg/sqrt(h) = 1.117e-3 deg/sqrt(s) gives 0.0353 deg/s RMS at 1 kHz and 0.0122 deg/s
// RMS once averaged to 120 Hz.
#include <cstdint>

#include "sim/rng.hpp"

namespace gondola::sim {

struct GyroConfig {
  double rate_hz = 1000.0;
  double arw_deg_per_rt_h = 0.067;
  double bias_yaw_dph = 1.0;
  double bias_pitch_dph = 1.0;
  double bias_roll_dph = 1.0;
  double bias_walk_dph_per_rt_h = 0.0;  // each bias's random walk: sigma after an hour, deg/h
  double quantum_dps = 0.0;  // 0: no quantization
  double earth_rate_dph = 15.04;
  double latitude_deg = -77.85;
  uint64_t seed = 1;
};

struct GyroOutput {
  double yaw_dps = 0.0;
  double pitch_dps = 0.0;
  double roll_dps = 0.0;
  uint64_t samples = 0;  // samples made so far
  // Integrated output since the first sample (that one covers no interval).
  double yaw_angle_deg = 0.0, pitch_angle_deg = 0.0, roll_angle_deg = 0.0;
  double integrated_s = 0.0;
  // The biases in the samples just made (deg/h), for scoring an estimate of them.
  double bias_yaw_dph = 0.0, bias_pitch_dph = 0.0, bias_roll_dph = 0.0;
};

class GyroModel {
 public:
  void configure(const GyroConfig& config);  // takes effect from the next sample; the seed at start()
  // The first sample, at t_ns, of the instantaneous rate (no previous interval to average over).
  void start(int64_t t_ns, double az_rad, double rate_rad_s);
  // After the physics reached t_ns: makes a sample if one was due. True when it did.
  bool update(int64_t t_ns, double az_rad);
  const GyroOutput& output() const { return out_; }
  int64_t last_sample_ns() const { return last_sample_ns_; }

  // The Earth's rotation seen by each axis at an azimuth (deg/s), e.g. yaw = -Omega sin(lat).
  double earth_yaw_dps() const;
  double earth_pitch_dps(double az_rad) const;
  double earth_roll_dps(double az_rad) const;

 private:
  void sample(double yaw_true_dps, double interval_s, double az_rad, bool integrate);
  double quantize(double rate_dps) const;
  int64_t due_ns(uint64_t n) const;

  GyroConfig config_;
  Random rng_;
  Random bias_rng_;  // its own stream: a walk of 0 leaves the rate noise as it was
  GyroOutput out_;
  int64_t start_ns_ = 0;
  int64_t last_sample_ns_ = 0;
  uint64_t next_index_ = 1;
  double last_az_rad_ = 0.0;
};

}  // namespace gondola::sim

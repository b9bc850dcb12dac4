#include "sim/gyro_model.hpp"

#include <cmath>
#include <numbers>

namespace gondola::sim {
namespace {
constexpr double kDegPerRad = 180.0 / std::numbers::pi;
}

void GyroModel::configure(const GyroConfig& config) {
  // A new starting bias moves the wandering one by the change, from the next sample.
  out_.bias_yaw_dph += config.bias_yaw_dph - config_.bias_yaw_dph;
  out_.bias_pitch_dph += config.bias_pitch_dph - config_.bias_pitch_dph;
  out_.bias_roll_dph += config.bias_roll_dph - config_.bias_roll_dph;
  config_ = config;
}

int64_t GyroModel::due_ns(uint64_t n) const {
  return start_ns_ + std::llround(static_cast<double>(n) * 1e9 / config_.rate_hz);
}

double GyroModel::earth_yaw_dps() const {
  // Omega points to the celestial pole: up-component Omega sin(lat), and +yaw points down.
  return -config_.earth_rate_dph / 3600.0 * std::sin(config_.latitude_deg / kDegPerRad);
}
double GyroModel::earth_roll_dps(double az_rad) const {
  return config_.earth_rate_dph / 3600.0 * std::cos(config_.latitude_deg / kDegPerRad) * std::cos(az_rad);
}
double GyroModel::earth_pitch_dps(double az_rad) const {
  return -config_.earth_rate_dph / 3600.0 * std::cos(config_.latitude_deg / kDegPerRad) * std::sin(az_rad);
}

double GyroModel::quantize(double rate_dps) const {
  return config_.quantum_dps > 0.0 ? config_.quantum_dps * std::nearbyint(rate_dps / config_.quantum_dps) : rate_dps;
}

void GyroModel::sample(double yaw_true_dps, double interval_s, double az_rad, bool integrate) {
  if (config_.bias_walk_dph_per_rt_h > 0.0) {
    const double step_dph = config_.bias_walk_dph_per_rt_h * std::sqrt(interval_s / 3600.0);
    out_.bias_yaw_dph += step_dph * bias_rng_.normal();
    out_.bias_pitch_dph += step_dph * bias_rng_.normal();
    out_.bias_roll_dph += step_dph * bias_rng_.normal();
  }
  const double sigma_dps = config_.arw_deg_per_rt_h / 60.0 / std::sqrt(interval_s);
  out_.yaw_dps = quantize(yaw_true_dps + earth_yaw_dps() + out_.bias_yaw_dph / 3600.0 + sigma_dps * rng_.normal());
  out_.pitch_dps = quantize(earth_pitch_dps(az_rad) + out_.bias_pitch_dph / 3600.0 + sigma_dps * rng_.normal());
  out_.roll_dps = quantize(earth_roll_dps(az_rad) + out_.bias_roll_dph / 3600.0 + sigma_dps * rng_.normal());
  ++out_.samples;
  if (integrate) {
    out_.yaw_angle_deg += out_.yaw_dps * interval_s;
    out_.pitch_angle_deg += out_.pitch_dps * interval_s;
    out_.roll_angle_deg += out_.roll_dps * interval_s;
    out_.integrated_s += interval_s;
  }
}

void GyroModel::start(int64_t t_ns, double az_rad, double rate_rad_s) {
  rng_.reseed(config_.seed);
  bias_rng_.reseed(config_.seed ^ 0x9e3779b97f4a7c15ULL);
  out_ = GyroOutput{};
  out_.bias_yaw_dph = config_.bias_yaw_dph;
  out_.bias_pitch_dph = config_.bias_pitch_dph;
  out_.bias_roll_dph = config_.bias_roll_dph;
  start_ns_ = last_sample_ns_ = t_ns;
  last_az_rad_ = az_rad;
  sample(rate_rad_s * kDegPerRad, 1.0 / config_.rate_hz, az_rad, false);
  next_index_ = 1;
}

bool GyroModel::update(int64_t t_ns, double az_rad) {
  if (t_ns < due_ns(next_index_) || t_ns <= last_sample_ns_) return false;
  const double interval_s = static_cast<double>(t_ns - last_sample_ns_) * 1e-9;
  sample((az_rad - last_az_rad_) / interval_s * kDegPerRad, interval_s, az_rad, true);
  last_sample_ns_ = t_ns;
  last_az_rad_ = az_rad;
  // Sample n is due at start + round(n / rate); a tick that covers several makes one of them.
  while (due_ns(next_index_) <= t_ns) ++next_index_;
  return true;
}

}  // namespace gondola::sim

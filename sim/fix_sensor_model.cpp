#include "sim/fix_sensor_model.hpp"

#include <algorithm>
#include <cmath>

#include "sky/angles.hpp"

namespace gondola::sim {

void FixSensorModel::start(int64_t t_ns) {
  rng_.reseed(config_.seed);
  next_exposure_ns_ = t_ns + std::llround(config_.phase_s * 1e9);
  pending_ = false;
  taken_ = delivered_ = FixReading{};
}

bool FixSensorModel::update(int64_t t_ns, double az_deg, double el_deg, double az_rate_dps) {
  bool delivered = false;
  if (pending_ && t_ns >= due_ns_) {
    delivered_ = taken_;
    pending_ = false;
    delivered = true;
  }
  if (t_ns >= next_exposure_ns_) {
    ++taken_.exposures;
    taken_.valid = config_.enabled && std::abs(az_rate_dps) <= config_.max_rate_dps;
    if (taken_.valid) {
      const double sigma_deg = config_.sigma_arcsec / 3600.0;
      const double cos_el = config_.sigma_on_sky ? std::max(std::cos(sky::rad_of(el_deg)), 1e-3) : 1.0;
      taken_.az_deg = sky::wrap_360(az_deg + sigma_deg / cos_el * rng_.normal());
      taken_.el_deg = el_deg + sigma_deg * rng_.normal();
    }
    due_ns_ = t_ns + std::llround(config_.latency_s * 1e9);
    pending_ = true;
    const int64_t period_ns = std::llround(1e9 / config_.rate_hz);
    while (next_exposure_ns_ <= t_ns) next_exposure_ns_ += period_ns;
  }
  return delivered;
}

}  // namespace gondola::sim

#include "sim/closed_loop/pointing_score.hpp"

#include <algorithm>
#include <cmath>

#include "sky/angles.hpp"

namespace gondola::closed_loop {

void PointingScore::start(std::size_t history_samples) {
  ring_.assign(std::max<std::size_t>(history_samples, 2), Truth{});
  next_ = size_ = 0;
  compared_ = unmatched_ = within_3_sigma_ = 0;
  az_sq_ = el_sq_ = az_max_ = el_max_ = normalized_sq_ = 0.0;
}

void PointingScore::add_truth(double time_s, double az_unwrapped_deg, double el_deg) {
  ring_[next_] = {time_s, az_unwrapped_deg, el_deg};
  next_ = (next_ + 1) % ring_.size();
  size_ = std::min(size_ + 1, ring_.size());
}

bool PointingScore::compare(double sensor_time_s, double az_deg, double el_deg, double az_sigma_arcmin, bool scored,
                            double& az_err_arcmin, double& el_err_arcmin) {
  const std::size_t n = ring_.size();
  // Newest first, to the first truth at or before the instant; interpolate towards the next.
  const Truth* newer = nullptr;
  const Truth* found = nullptr;
  for (std::size_t i = 1; i <= size_; ++i) {
    const Truth& t = ring_[(next_ + n - i) % n];
    if (t.time_s <= sensor_time_s) {
      found = &t;
      break;
    }
    newer = &t;
  }
  if (!found || !newer) {
    if (scored) ++unmatched_;
    return false;
  }
  const double f = (sensor_time_s - found->time_s) / (newer->time_s - found->time_s);
  const double true_az = found->az_deg + f * (newer->az_deg - found->az_deg);
  const double true_el = found->el_deg + f * (newer->el_deg - found->el_deg);
  az_err_arcmin = sky::wrap_180(az_deg - true_az) * 60.0;
  el_err_arcmin = (el_deg - true_el) * 60.0;
  if (!scored) return true;
  ++compared_;
  az_sq_ += az_err_arcmin * az_err_arcmin;
  el_sq_ += el_err_arcmin * el_err_arcmin;
  az_max_ = std::max(az_max_, std::abs(az_err_arcmin));
  el_max_ = std::max(el_max_, std::abs(el_err_arcmin));
  if (az_sigma_arcmin > 0.0) {
    const double z = az_err_arcmin / az_sigma_arcmin;
    normalized_sq_ += z * z;
    within_3_sigma_ += std::abs(z) <= 3.0;
  }
  return true;
}

PointingErrorStats PointingScore::stats() const {
  PointingErrorStats s;
  s.compared = compared_;
  s.unmatched = unmatched_;
  if (compared_ == 0) return s;
  const double n = static_cast<double>(compared_);
  s.az_rms_arcmin = std::sqrt(az_sq_ / n);
  s.el_rms_arcmin = std::sqrt(el_sq_ / n);
  s.az_max_arcmin = az_max_;
  s.el_max_arcmin = el_max_;
  s.az_normalized_rms = std::sqrt(normalized_sq_ / n);
  s.az_within_3_sigma = static_cast<double>(within_3_sigma_) / n;
  return s;
}

}  // namespace gondola::closed_loop

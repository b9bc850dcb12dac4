#include "components/modes/scan_tracker.hpp"

#include <algorithm>
#include <cmath>

#include "components/modes/angles.hpp"

namespace gondola::modes {

double turn_window_s(const ScanShape& shape, double window_deg) {
  const double a = shape.amplitude_deg;
  const double w = std::clamp(window_deg, 0.0, 2.0 * a);
  return 2.0 * std::sqrt(a / shape.accel_dps2) * std::acos(1.0 - w / a);
}

bool ScanTracker::in_window(double az_deg, double window_deg) const {
  return std::abs(wrap_180(az_deg - shape_.center_deg)) >= shape_.amplitude_deg - window_deg;
}

int ScanTracker::endpoint_side(double az_deg) const {
  return wrap_180(az_deg - shape_.center_deg) < 0.0 ? -1 : +1;
}

void ScanTracker::begin(const ScanShape& shape, double az_deg, double rate_dps, const ScanSettings& settings) {
  shape_ = shape;
  next_shape_pending_ = false;
  half_scans_ = 0;
  turn_arounds_ = 0;
  if (std::abs(rate_dps) > settings.direction_threshold_dps) {
    direction_ = rate_dps > 0.0 ? +1 : -1;
  } else {
    direction_ = wrap_180(az_deg - shape.center_deg) <= 0.0 ? +1 : -1;
  }
  was_in_window_ = in_window(az_deg, settings.el_window_deg);
  last_endpoint_ = was_in_window_ ? endpoint_side(az_deg) : 0;
}

void ScanTracker::set_next_shape(const ScanShape& next) {
  next_shape_ = next;
  next_shape_pending_ = true;
}

ScanStep ScanTracker::step(double az_deg, double rate_dps, const ScanSettings& settings) {
  ScanStep out;
  int measured = direction_;
  if (rate_dps > settings.direction_threshold_dps) measured = +1;
  if (rate_dps < -settings.direction_threshold_dps) measured = -1;
  if (measured != direction_) {
    direction_ = measured;
    ++half_scans_;
    out.half_scan_began = true;
    if (next_shape_pending_) {
      shape_ = next_shape_;
      next_shape_pending_ = false;
    }
  }
  const bool now_in_window = in_window(az_deg, settings.el_window_deg);
  if (now_in_window && !was_in_window_ && endpoint_side(az_deg) != last_endpoint_) {
    last_endpoint_ = endpoint_side(az_deg);
    ++turn_arounds_;
    out.turn_around_began = true;
  }
  was_in_window_ = now_in_window;
  out.request = sine_scan_law(shape_, settings.bands, az_deg, direction_);
  return out;
}

}  // namespace gondola::modes

#include "components/modes/command_check.hpp"

#include <cmath>

#include "components/modes/angles.hpp"
#include "components/modes/el_stepper.hpp"

namespace gondola::modes {

namespace {

constexpr double kAzCommandRange_deg = 360.0;  // commanded azimuths may be given as -360..360

bool check_az(const char* field, double az, Reason& r) {
  if (std::isfinite(az) && std::abs(az) <= kAzCommandRange_deg) return true;
  format_text(r, "%s %g: expected a finite azimuth in -360..360 deg", field, az);
  return false;
}

bool check_el(const char* field, double el, const ModeSettings& s, Reason& r) {
  if (std::isfinite(el) && el >= s.el_min_deg && el <= s.el_max_deg) return true;
  format_text(r, "%s %g: expected an elevation in the science range %g..%g deg", field, el, s.el_min_deg, s.el_max_deg);
  return false;
}

bool check_accel(double accel, const ModeSettings& s, Reason& r) {
  if (std::isfinite(accel) && accel > 0.0 && accel <= s.max_accel_dps2) return true;
  format_text(r, "accel_dps2 %g: expected 0 < accel <= max_accel_dps2 %g", accel, s.max_accel_dps2);
  return false;
}

bool check_el_steps(const msg::ModeCommand& c, const ScanShape& shape, const ModeSettings& s, Reason& r) {
  const double step = c.el_step_deg();
  const double span = s.el_max_deg - s.el_min_deg;
  if (!std::isfinite(step) || std::abs(step) > span) {
    format_text(r, "el_step_deg %g: expected a finite step of at most %g deg (the science range)", step, span);
    return false;
  }
  if (step == 0.0) return true;
  if (c.el_step_every() == 0) {
    format_text(r, "el_step_every 0: expected >= 1 (step at every n-th turn-around) when el_step_deg is %g", step);
    return false;
  }
  if (!(s.el_window_deg < shape.amplitude_deg)) {
    format_text(r, "el_window_deg %g must be below amplitude_deg %g for elevation steps", s.el_window_deg,
                shape.amplitude_deg);
    return false;
  }
  const double needed_s = el_step_duration_s(step, s.el_drive_rate_dps, s.el_step_settle_s);
  const double window_s = turn_window_s(shape, s.el_window_deg);
  if (needed_s > window_s) {
    format_text(r, "el_step_deg %g takes %.2f s (at %g deg/s + %g s); the %g deg turn-around lasts %.2f s", step,
                needed_s, s.el_drive_rate_dps, s.el_step_settle_s, s.el_window_deg, window_s);
    return false;
  }
  if (c.el_step_count() > 0) {
    const double far = c.el_deg() + c.el_step_count() * step;
    if (far < s.el_min_deg || far > s.el_max_deg) {
      format_text(r, "el_deg + el_step_count * el_step_deg = %g: outside the science range %g..%g deg", far,
                  s.el_min_deg, s.el_max_deg);
      return false;
    }
  }
  return true;
}

}  // namespace

double goto_accel_dps2(const msg::ModeCommand& c, const ModeSettings& s) {
  return c.accel_dps2() == 0.0 ? s.goto_accel_dps2 : c.accel_dps2();
}

ScanShape scan_shape(const msg::ModeCommand& c) { return {c.center_az_deg(), c.amplitude_deg(), c.accel_dps2()}; }

bool scan_meets_sun(const ScanShape& shape, double overshoot_deg, const SunZone& sun) {
  const double half_width = shape.amplitude_deg + overshoot_deg;
  return arc_in_zone_deg(sun, shape.center_deg - half_width, +1, 2.0 * half_width) > 0.0;
}

bool approach_meets_sun(const ScanShape& shape, double overshoot_deg, double az_deg, const SunZone& sun) {
  const double x = wrap_180(az_deg - shape.center_deg);
  const double band_edge = shape.amplitude_deg + overshoot_deg;
  if (std::abs(x) <= band_edge) return false;  // already in the scan's range (checked on its own)
  const int direction = x > 0.0 ? -1 : +1;     // sine_scan_law's way back
  return arc_in_zone_deg(sun, az_deg, direction, std::abs(x) - band_edge) > 0.0;
}

bool check_goto(const msg::ModeCommand& c, const ModeSettings& s, const SunZone* sun, Reason& r) {
  if (!check_az("az_deg", c.az_deg(), r) || !check_el("el_deg", c.el_deg(), s, r)) return false;
  const double accel = c.accel_dps2();
  if (accel != 0.0 && !(std::isfinite(accel) && accel > 0.0 && accel <= s.max_accel_dps2)) {
    format_text(r, "accel_dps2 %g: expected 0 (use goto_accel_dps2 %g) or 0 < accel <= max_accel_dps2 %g", accel,
                s.goto_accel_dps2, s.max_accel_dps2);
    return false;
  }
  if (sun && sun_forbids(*sun, c.az_deg())) {
    format_text(r, "az_deg %g is inside the sun zone %.1f..%.1f deg (sun az %.1f): refused", c.az_deg(),
                wrap_360(sun->first_deg()), wrap_360(sun->last_deg()), sun->sun_az_deg);
    return false;
  }
  return true;
}

bool check_sine_scan(const msg::ModeCommand& c, const ModeSettings& s, const SunZone* sun, Reason& r) {
  if (!check_az("center_az_deg", c.center_az_deg(), r)) return false;
  const double a = c.amplitude_deg();
  if (!(std::isfinite(a) && a > 0.0 && a <= s.max_amplitude_deg)) {
    format_text(r, "amplitude_deg %g: expected 0 < A <= max_amplitude_deg %g", a, s.max_amplitude_deg);
    return false;
  }
  if (!check_accel(c.accel_dps2(), s, r)) return false;
  const ScanShape shape = scan_shape(c);
  const double peak = shape.peak_rate_dps();
  if (peak > s.max_az_rate_dps) {
    format_text(r, "peak rate sqrt(accel_dps2 %g * amplitude_deg %g) = %.3g deg/s exceeds max_az_rate_dps %g",
                c.accel_dps2(), a, peak, s.max_az_rate_dps);
    return false;
  }
  if (!(peak > s.min_rate_dps)) {
    format_text(r, "peak rate sqrt(accel_dps2 %g * amplitude_deg %g) = %.3g deg/s must exceed min_rate_dps %g",
                c.accel_dps2(), a, peak, s.min_rate_dps);
    return false;
  }
  if (!check_el("el_deg", c.el_deg(), s, r) || !check_el_steps(c, shape, s, r)) return false;
  if (sun && scan_meets_sun(shape, s.overshoot_deg, *sun)) {
    format_text(r, "scan %.1f..%.1f deg crosses the sun zone %.1f..%.1f deg (sun az %.1f): refused",
                wrap_360(shape.left_deg()), wrap_360(shape.right_deg()), wrap_360(sun->first_deg()),
                wrap_360(sun->last_deg()), sun->sun_az_deg);
    return false;
  }
  return true;
}

double science_accel_dps2(const msg::ModeCommand& c, const ModeSettings& s) {
  return c.accel_dps2() == 0.0 ? s.science_accel_dps2 : c.accel_dps2();
}

uint32_t science_el_every(const msg::ModeCommand& c, const ModeSettings& s) {
  return c.el_step_every() == 0 ? static_cast<uint32_t>(s.science_el_every) : c.el_step_every();
}

bool check_science_scan(const msg::ModeCommand& c, const ModeSettings& s, Reason& r) {
  const double accel = c.accel_dps2();
  if (accel != 0.0 && !(std::isfinite(accel) && accel > 0.0 && accel <= s.max_accel_dps2)) {
    format_text(r, "accel_dps2 %g: expected 0 (use science_accel_dps2 %g) or 0 < accel <= max_accel_dps2 %g", accel,
                s.science_accel_dps2, s.max_accel_dps2);
    return false;
  }
  return true;
}

}  // namespace gondola::modes

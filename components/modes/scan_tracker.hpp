#pragma once
// What a scan needs besides the stateless law: the direction of motion (the sign of the measured
// rate, with a small hysteresis so gyro noise near zero does not flip it), the half-scan count
// (one per direction change), and the turn-arounds counted for elevation stepping.
//
// Elevation-step turn-arounds use a window wider than the law's turn-around zone (which is only
// ~0.002 deg for the canonical scan, passed in ~0.1 s): a turn-around begins when the azimuth
// comes within `el_window_deg` of an endpoint (or beyond it) and ends when it is back out of that
// distance. Its nominal duration is turn_window_s(). Turn-arounds alternate between the two
// endpoints: entering the window of the endpoint last counted again (pointing noise at the
// window's edge, where the gondola moves ~0.01 deg a frame) is not a new one.
//
// The science scan reuses this as is: set_next_shape() gives the shape (centre, amplitude) of the
// next half-scan, taken over at the next direction change.
#include <cstdint>

#include "components/modes/sine_scan.hpp"

namespace gondola::modes {

struct ScanSettings {
  ScanBands bands;
  double direction_threshold_dps = 0.02;  // |measured rate| above which its sign is the direction
  double el_window_deg = 1.0;             // elevation-step turn-around: this close to an endpoint
};

// How long the nominal sinusoid stays within `window_deg` of an endpoint, from entering to
// leaving: 2 sqrt(A/alpha_pk) acos(1 - w/A) (w clamped to 0..2A).
double turn_window_s(const ScanShape& shape, double window_deg);

struct ScanStep {
  ScanRequest request;
  bool half_scan_began = false;    // the direction changed on this step
  bool turn_around_began = false;  // entered an endpoint's elevation-step window on this step
};

class ScanTracker {
 public:
  // Starts a scan at the current azimuth and measured rate. A gondola at rest (|rate| below the
  // threshold) heads for the far side: +1 left of the centre, -1 right of it. A scan that starts
  // inside a turn-around window does not count that one.
  void begin(const ScanShape& shape, double az_deg, double rate_dps, const ScanSettings& settings);
  // The shape of the next half-scan (science scan: endpoints recomputed per half-scan).
  void set_next_shape(const ScanShape& next);
  ScanStep step(double az_deg, double rate_dps, const ScanSettings& settings);

  const ScanShape& shape() const { return shape_; }
  int direction() const { return direction_; }
  uint32_t half_scans() const { return half_scans_; }
  uint32_t turn_arounds() const { return turn_arounds_; }

 private:
  bool in_window(double az_deg, double window_deg) const;
  int endpoint_side(double az_deg) const;  // -1 left of the centre, +1 right

  ScanShape shape_;
  ScanShape next_shape_;
  bool next_shape_pending_ = false;
  int direction_ = +1;
  uint32_t half_scans_ = 0;
  uint32_t turn_arounds_ = 0;
  bool was_in_window_ = false;
  int last_endpoint_ = 0;  // side of the last counted turn-around (or the window begun in), 0: none
};

}  // namespace gondola::modes

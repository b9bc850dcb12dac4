#pragma once
// Validation of mode commands. A refusal names the field, the value and what would be right;
// the caller then leaves the running mode as it was.
#include <gondola/msg/modes.h>

#include "components/modes/mode_settings.hpp"
#include "components/modes/sine_scan.hpp"
#include "runtime/fixed_text.hpp"

namespace gondola::modes {

// `sun`: the current exclusion zone, or nullptr when no valid sky sample is at hand.
bool check_goto(const msg::ModeCommand& c, const ModeSettings& s, const SunZone* sun, Reason& reason);
bool check_sine_scan(const msg::ModeCommand& c, const ModeSettings& s, const SunZone* sun, Reason& reason);
// The science scan takes its box and track point from parameters; of the command it reads only
// accel_dps2 (alpha_pk; 0: science_accel_dps2) and el_step_every (n; 0: science_el_every).
bool check_science_scan(const msg::ModeCommand& c, const ModeSettings& s, Reason& reason);
double science_accel_dps2(const msg::ModeCommand& c, const ModeSettings& s);
uint32_t science_el_every(const msg::ModeCommand& c, const ModeSettings& s);

// The acceleration a goto uses: the command's, or goto_accel_dps2 when the command says 0.
double goto_accel_dps2(const msg::ModeCommand& c, const ModeSettings& s);
ScanShape scan_shape(const msg::ModeCommand& c);

// The azimuth a scan may sweep, overshoot band included, crosses the sun's zone.
bool scan_meets_sun(const ScanShape& shape, double overshoot_deg, const SunZone& sun);
// The way the scan law takes from `az_deg` to the scan's overshoot band (the short way round, not
// a sun-safe route) passes through the sun's zone, or starts inside it. False inside the band.
bool approach_meets_sun(const ScanShape& shape, double overshoot_deg, double az_deg, const SunZone& sun);

}  // namespace gondola::modes

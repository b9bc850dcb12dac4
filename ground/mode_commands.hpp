#pragma once
// The ground's vocabulary of commands, one table for `gondola cmd` and the dashboard's forms:
// ObservingMode codes (idl/modes.idl) with the members each mode takes and needs (a goto without
// an az would otherwise go to azimuth 0, the message's default), pivot modes, elevation actions.
#include <cstdint>
#include <map>
#include <set>
#include <string>

namespace gondola::ground {

struct ModeSpec {
  uint8_t code;
  std::set<std::string> members;   // ModeCommand members it takes ("az_deg", "accel_dps2")
  std::set<std::string> required;  // and those it needs
};
// "stop", "goto", "sine_scan", "science_scan" (the sky box and elevations of a science scan are
// ObservingModes parameters).
const std::map<std::string, ModeSpec>& mode_specs();

// PivotMode (idl/pivot.idl): "velocity" 0, "torque" 1.
const std::map<std::string, uint8_t>& pivot_modes();
// ElevationCommandAction (idl/elevation.idl): "clear_abort" 1.
const std::map<std::string, uint8_t>& elevation_actions();

}  // namespace gondola::ground

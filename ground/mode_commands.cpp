#include "ground/mode_commands.hpp"

namespace gondola::ground {

const std::map<std::string, ModeSpec>& mode_specs() {
  static const std::map<std::string, ModeSpec> specs = {
      {"stop", {0, {}, {}}},
      {"goto", {1, {"az_deg", "el_deg", "accel_dps2"}, {"az_deg", "el_deg"}}},
      {"sine_scan",
       {2, {"center_az_deg", "amplitude_deg", "accel_dps2", "el_deg", "el_step_deg", "el_step_every", "el_step_count"},
        {"center_az_deg", "amplitude_deg", "accel_dps2", "el_deg"}}},
      {"science_scan", {3, {"accel_dps2", "el_step_every"}, {}}},
  };
  return specs;
}

const std::map<std::string, uint8_t>& pivot_modes() {
  static const std::map<std::string, uint8_t> modes = {{"velocity", 0}, {"torque", 1}};
  return modes;
}

const std::map<std::string, uint8_t>& elevation_actions() {
  static const std::map<std::string, uint8_t> actions = {{"clear_abort", 1}};
  return actions;
}

}  // namespace gondola::ground

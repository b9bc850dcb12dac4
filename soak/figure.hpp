#pragma once
// The soak at a glance (DIR/soak.png): the az rate requested and measured, the az rate error's
// RMS over the last 10 s of scanning against the bar, and when each safe state showed, with
// every fault marked where it was injected.
#include <string>

#include "soak/analysis.hpp"

namespace gondola::soak {

void write_soak_figure(const SoakInputs& in, const nlohmann::json& report, const std::string& path);

}  // namespace gondola::soak

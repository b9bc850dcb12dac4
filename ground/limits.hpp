#pragma once
// Limits per telemetry channel (a limits file, deploy/limits.xml): yellow and red bands with
// hysteresis, so a value sitting on a bound does not flap between levels.
#include <map>
#include <optional>
#include <string>

namespace gondola::ground {

enum class Level { ok = 0, yellow = 1, red = 2 };
const char* level_name(Level level);

struct Limit {
  std::string channel;  // "topic:member", e.g. "tlm/az/telemetry:rate_error_dps"
  std::optional<double> yellow_low, yellow_high, red_low, red_high;
  double hysteresis = 0;  // a level is left only once the value is this far back inside its bound
  std::string unit;

  // The level of `value` given the level it had: it rises as soon as a bound is crossed and
  // falls only once the value is `hysteresis` inside. A non-finite value is red.
  Level level(double value, Level previous) const;
};

// Reads a limits file: <limits><limit channel="..." yellow_high="..." red_high="..." .../></limits>.
// Throws std::runtime_error naming the file, the line and what is wrong (an unknown attribute, a
// bound that is not a number, yellow outside red, a channel twice).
std::map<std::string, Limit> read_limits(const std::string& path);

}  // namespace gondola::ground

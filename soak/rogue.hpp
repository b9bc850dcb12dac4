#pragma once
// A rogue ground: a burst of malformed and out-of-range mode commands and parameter sets (NaN,
// infinities, huge values, text where a number goes, unknown names, modes that do not exist),
// each of which the flight side must refuse with its reason and none of which may change
// anything; among them, parameter sets to the values in force, which must be accepted.
#include <cstdint>

#include <nlohmann/json.hpp>

#include "runtime/deployment.hpp"
#include "runtime/dds/tools.hpp"

namespace gondola::soak {

// Sends `count` commands drawn (with `seed`) from the list; components the deployment does not
// have are left out. Returns {sent, bad_refused, bad_accepted, bad_unanswered, good_accepted,
// good_refused, accepted_bad: [...], refusals: [a few reasons]}.
nlohmann::json send_rogue_commands(dds::Commander& ground, const DeploymentSpec& spec, int count, uint64_t seed);

}  // namespace gondola::soak

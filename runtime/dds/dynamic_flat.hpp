#pragma once
// Any sample as a flat list of named numbers and texts (telemetry_feed.hpp's TopicLayout): what
// the ground station's model, archive and dashboard hold, one column per member.
#include <string>
#include <vector>

#include <fastrtps/types/DynamicData.h>
#include <fastrtps/types/DynamicTypePtr.h>

namespace gondola::dds {

namespace ftypes = eprosima::fastrtps::types;

// `type` with its aliases (typedefs) looked through.
ftypes::DynamicType_ptr resolved(ftypes::DynamicType_ptr type);

// The dotted paths of `type`'s members in IDL order: numbers (integers, booleans, octets, enums,
// floating point) and texts (char arrays, strings). Arrays are unrolled ("q[0]", "q[1]"), a char
// array is one text. Sequences have no fixed length, so they are left out (no telemetry topic
// carries one).
void flat_layout(const ftypes::DynamicType_ptr& type, std::vector<std::string>& numbers, std::vector<std::string>& texts);

// The values of `data` in flat_layout's order (the vectors are resized to fit).
void flat_values(ftypes::DynamicData& data, const ftypes::DynamicType_ptr& type, std::vector<double>& numbers,
                 std::vector<std::string>& texts);

}  // namespace gondola::dds

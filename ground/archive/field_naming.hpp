#pragma once
// How the archive names its getdata fields (README.md, "Field names"). getdata allows letters,
// digits and '_' here; '/' would name a subdirectory and '.' a representation suffix.
#include <string>

#include "runtime/dds/telemetry_feed.hpp"

namespace gondola::ground::archive {

// `text` with every character getdata does not allow in a field name replaced by '_'
// ("tlm/az/telemetry" -> "tlm_az_telemetry", "links[3]" -> "links_3_", trailing '_' dropped).
std::string legal_name(const std::string& text);

// The instance of a topic that carries several in one (one writer per process, or per task, or
// per link): the key's text, "" for a topic of one instance.
//   gondola/heartbeat  process_name                      "pcm"
//   gondola/timing     process_name, task_name           "pcm__frame"
//   gondola/links      process_name, topic, direction    "pcm__tlm_az_telemetry__out"
// Throws std::invalid_argument if the sample lacks a key member (a layout of another type).
std::string instance_of(const dds::FlatSample& sample);
// The key's members as the sample carries them (before legal_name: "a-b" and "a_b" are two
// instances, whose names instance_of makes alike and the recorder then makes unique); empty for
// a topic of one instance.
std::vector<std::string> instance_key(const dds::FlatSample& sample);

// A stream: one topic, or one instance of it: "tlm_az_telemetry", "gondola_heartbeat__pcm".
std::string stream_name(const std::string& topic, const std::string& instance);
// A member's field: "tlm_az_telemetry__rate_error_dps", "gondola_heartbeat__pcm__uptime_s".
std::string member_field(const std::string& stream, const std::string& member_path);
// The stream's time (UNIX seconds at arrival): "tlm_az_telemetry_time".
std::string time_field(const std::string& stream);

// The unit a member's name ends in ("rate_error_dps" -> "deg/s"), "" if it names none.
std::string unit_of(const std::string& member_path);

}  // namespace gondola::ground::archive

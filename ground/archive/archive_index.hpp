#pragma once
// What the dirfile alone cannot say (getdata 0.11 re-reads only RAW lines): which topic, type and
// instance each field belongs to. Written as DIR/index.json by the recorder whenever a stream
// appears, read by the reader; fields.tsv is the same for people (and units).
#include <string>
#include <vector>

#include "runtime/dds/telemetry_feed.hpp"

namespace gondola::ground::archive {

inline constexpr const char* kIndexFile = "index.json";
inline constexpr const char* kFieldsFile = "fields.tsv";
inline constexpr const char* kTextsFile = "texts.tsv";
inline constexpr const char* kEventsFile = "events.log";
inline constexpr const char* kCommandsFile = "commands.log";
inline constexpr const char* kFormatVersion = "gondola archive 1";

// One topic, or one instance of a topic that carries several (field_naming.hpp).
struct StreamEntry {
  std::string name;        // stream_name(topic, instance), made unique
  std::string topic;
  std::string instance;    // "" for a topic of one instance
  std::string time_field;  // UNIX seconds at arrival, FLOAT64
  std::vector<std::string> number_fields;  // one per layout.numbers, FLOAT64
};

struct ArchiveIndex {
  std::vector<dds::TopicLayout> topics;
  std::vector<StreamEntry> streams;
};

// Writes `index` to DIR/index.json through a temporary file, so a reader never sees half of it.
void write_index(const std::string& dir, const ArchiveIndex& index);
// Throws std::runtime_error naming the file and what is wrong with it.
ArchiveIndex read_index(const std::string& dir);

// DIR/fields.tsv: field, topic, instance, member, unit; one line per field, a header first.
void write_fields_table(const std::string& dir, const ArchiveIndex& index);
// The same as '#' comment lines for the end of the format file (getdata ignores them), starting
// with kFormatCommentsMarker.
inline constexpr const char* kFormatCommentsMarker = "\n# gondola archive:";
std::string format_comments(const ArchiveIndex& index);

}  // namespace gondola::ground::archive

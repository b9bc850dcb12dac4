#pragma once
// The archive's text files, one record a line, tab-separated: texts.tsv (a text member's new
// value), events.log (gondola/events, for people) and commands.log (JSON lines).
#include <cstdint>
#include <string>
#include <vector>

namespace gondola::ground::archive {

// Tabs, newlines and backslashes as \t, \n, \r and \\, so a text is one field of one line.
std::string escape_text(const std::string& text);
std::string unescape_text(const std::string& text);

// "2026-12-25T12:00:00.123456789Z"
std::string utc_text(int64_t utc_ns);

// A texts.tsv line: the stream's frame (sample index) it changed at, its arrival time (UNIX ns),
// the stream, the member ("@writer_process" for the writing process) and the new text.
struct TextChange {
  uint64_t frame = 0;
  int64_t utc_ns = 0;
  std::string stream;
  std::string member;
  std::string text;
};
inline constexpr const char* kWriterMember = "@writer_process";
inline constexpr const char* kTextsHeader = "# frame\tutc_ns\tstream\tmember\ttext\n";
std::string text_change_line(const TextChange& change);  // with its '\n'
// False for a comment, an empty line or one without its five fields.
bool parse_text_change(const std::string& line, TextChange& out);

// One line of events.log: time, process, component, severity, key, count and text.
std::string event_line(int64_t utc_ns, const std::string& process, const std::string& component, int severity,
                       const std::string& key, double count, const std::string& text);

// What the ground server sent and what it was answered (commands.log, one JSON object a line).
struct CommandRecord {
  int64_t utc_ns = 0;
  std::string who;     // the operator or client that sent it
  std::string what;    // the command as sent (its JSON body)
  std::string answer;  // accepted | refused: reason | timeout
};
std::string command_line(const CommandRecord& command);  // with its '\n'

}  // namespace gondola::ground::archive

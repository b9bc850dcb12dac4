#include "ground/archive/text_lines.hpp"

#include <cinttypes>
#include <cstdio>
#include <ctime>
#include <sstream>

#include <nlohmann/json.hpp>

namespace gondola::ground::archive {

std::string escape_text(const std::string& text) {
  std::string out;
  out.reserve(text.size());
  for (char c : text) {
    switch (c) {
      case '\\': out += "\\\\"; break;
      case '\t': out += "\\t"; break;
      case '\n': out += "\\n"; break;
      case '\r': out += "\\r"; break;
      default: out += c;
    }
  }
  return out;
}

std::string unescape_text(const std::string& text) {
  std::string out;
  out.reserve(text.size());
  for (std::size_t i = 0; i < text.size(); ++i) {
    if (text[i] != '\\' || i + 1 == text.size()) {
      out += text[i];
      continue;
    }
    const char c = text[++i];
    out += c == 't' ? '\t' : c == 'n' ? '\n' : c == 'r' ? '\r' : c;
  }
  return out;
}

std::string utc_text(int64_t utc_ns) {
  const time_t seconds = static_cast<time_t>(utc_ns / 1'000'000'000);
  std::tm tm{};
  gmtime_r(&seconds, &tm);
  char buf[48];
  const std::size_t n = std::strftime(buf, sizeof buf, "%Y-%m-%dT%H:%M:%S", &tm);
  std::snprintf(buf + n, sizeof buf - n, ".%09" PRId64 "Z", utc_ns % 1'000'000'000);
  return buf;
}

std::string text_change_line(const TextChange& c) {
  std::ostringstream out;
  out << c.frame << '\t' << c.utc_ns << '\t' << c.stream << '\t' << c.member << '\t' << escape_text(c.text) << '\n';
  return out.str();
}

bool parse_text_change(const std::string& line, TextChange& out) {
  if (line.empty() || line[0] == '#') return false;
  std::vector<std::string> parts;
  std::size_t start = 0;
  for (int i = 0; i < 4; ++i) {
    const std::size_t tab = line.find('\t', start);
    if (tab == std::string::npos) return false;
    parts.push_back(line.substr(start, tab - start));
    start = tab + 1;
  }
  parts.push_back(line.substr(start));
  try {
    std::size_t used = 0;
    out.frame = std::stoull(parts[0], &used);
    if (used != parts[0].size()) return false;
    out.utc_ns = std::stoll(parts[1], &used);
    if (used != parts[1].size()) return false;
  } catch (const std::exception&) {
    return false;
  }
  out.stream = parts[2];
  out.member = parts[3];
  out.text = unescape_text(parts[4]);
  return true;
}

std::string event_line(int64_t utc_ns, const std::string& process, const std::string& component, int severity,
                       const std::string& key, double count, const std::string& text) {
  static const char* const names[] = {"diagnostic", "info", "warning", "fatal"};  // runtime/events.hpp
  const std::string severity_text = severity >= 0 && severity < 4 ? names[severity] : std::to_string(severity);
  std::ostringstream out;
  out << utc_text(utc_ns) << '\t' << (process.empty() ? "?" : process) << '\t' << component << '\t' << severity_text
      << '\t' << key << '\t' << "count=" << static_cast<uint64_t>(count) << '\t' << escape_text(text) << '\n';
  return out.str();
}

std::string command_line(const CommandRecord& c) {
  const nlohmann::json j = {{"t", static_cast<double>(c.utc_ns) * 1e-9},
                            {"utc", utc_text(c.utc_ns)},
                            {"who", c.who},
                            {"what", c.what},
                            {"answer", c.answer}};
  return j.dump() + "\n";
}

}  // namespace gondola::ground::archive

#pragma once
// Tables of broken input files (tests/data/broken/, tests/data/broken-scenarios/): each file names
// on its first line the one problem it must be refused with, "<!-- expect: TEXT -->".
#include <algorithm>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

namespace gondola::testing {

inline std::string replace_all(std::string s, const std::string& from, const std::string& to) {
  for (auto at = s.find(from); at != std::string::npos; at = s.find(from, at + to.size())) s.replace(at, from.size(), to);
  return s;
}

// TEXT of the file's first line, or a line saying it has none (which then fails the comparison).
inline std::string expected_problem_line(const std::filesystem::path& file) {
  std::ifstream in(file);
  std::string line;
  std::getline(in, line);
  const std::string open = "<!-- expect: ", close = " -->";
  if (line.rfind(open, 0) != 0 || line.size() < open.size() + close.size() ||
      line.compare(line.size() - close.size(), close.size(), close) != 0)
    return "(no expectation on the first line of " + file.filename().string() + ")";
  return line.substr(open.size(), line.size() - open.size() - close.size());
}

// The .xml files of a folder, by name without the extension, sorted.
inline std::vector<std::string> xml_cases(const std::filesystem::path& dir) {
  std::vector<std::string> names;
  for (const auto& entry : std::filesystem::directory_iterator(dir))
    if (entry.is_regular_file() && entry.path().extension() == ".xml") names.push_back(entry.path().stem().string());
  std::sort(names.begin(), names.end());
  return names;
}

}  // namespace gondola::testing

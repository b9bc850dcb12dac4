#include "ground/archive/field_naming.hpp"

#include <array>
#include <stdexcept>
#include <utility>

namespace gondola::ground::archive {

std::string legal_name(const std::string& text) {
  std::string out;
  out.reserve(text.size());
  for (char c : text) {
    const bool ok = (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') || c == '_';
    out += ok ? c : '_';
  }
  while (!out.empty() && out.back() == '_') out.pop_back();
  return out;
}

namespace {

int index_of(const std::vector<std::string>& names, const std::string& name) {
  for (std::size_t i = 0; i < names.size(); ++i)
    if (names[i] == name) return static_cast<int>(i);
  return -1;
}

std::string text_member(const dds::FlatSample& s, const std::string& name) {
  const int i = index_of(s.layout->texts, name);
  if (i < 0 || static_cast<std::size_t>(i) >= s.texts.size())
    throw std::invalid_argument("topic " + s.layout->topic + " (" + s.layout->type + ") has no text member " + name +
                                ", which names its instance");
  return s.texts[i];
}

std::string direction_text(const dds::FlatSample& s) {
  const int i = index_of(s.layout->numbers, "direction");
  if (i < 0 || static_cast<std::size_t>(i) >= s.numbers.size())
    throw std::invalid_argument("topic " + s.layout->topic + " (" + s.layout->type +
                                ") has no member direction, which names its instance");
  // system.idl, TopicCounts: 0 out (written), 1 in (received).
  return s.numbers[i] == 0 ? "out" : "in";
}

}  // namespace

std::vector<std::string> instance_key(const dds::FlatSample& s) {
  const std::string& topic = s.layout->topic;
  if (topic == "gondola/heartbeat") return {text_member(s, "process_name")};
  if (topic == "gondola/timing") return {text_member(s, "process_name"), text_member(s, "task_name")};
  if (topic == "gondola/links") return {text_member(s, "process_name"), text_member(s, "topic"), direction_text(s)};
  return {};
}

std::string instance_of(const dds::FlatSample& s) {
  std::string out;
  for (const auto& part : instance_key(s)) {
    if (!out.empty()) out += "__";
    out += legal_name(part);
  }
  return out;
}

std::string stream_name(const std::string& topic, const std::string& instance) {
  return instance.empty() ? legal_name(topic) : legal_name(topic) + "__" + instance;
}

std::string member_field(const std::string& stream, const std::string& member_path) {
  return stream + "__" + legal_name(member_path);
}

std::string time_field(const std::string& stream) { return stream + "_time"; }

std::string unit_of(const std::string& member_path) {
  // Longest suffixes first: "_dps2" before "_dps", "_us" before "_s".
  static const std::array<std::pair<const char*, const char*>, 17> units = {{
      {"_dps2", "deg/s^2"}, {"_arcsec", "arcsec"}, {"_arcmin", "arcmin"}, {"_counts", "counts"},
      {"_rpm", "rpm"},      {"_dps", "deg/s"},     {"_deg", "deg"},       {"_rad", "rad"},
      {"_nm", "N m"},       {"_hz", "Hz"},         {"_us", "us"},         {"_ns", "ns"},
      {"_ms", "ms"},        {"_s", "s"},           {"_m", "m"},           {"_a", "A"},
      {"_v", "V"},
  }};
  for (const auto& [suffix, unit] : units) {
    const std::string s = suffix;
    if (member_path.size() > s.size() && member_path.compare(member_path.size() - s.size(), s.size(), s) == 0)
      return unit;
  }
  return "";
}

}  // namespace gondola::ground::archive

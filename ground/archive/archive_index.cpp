#include "ground/archive/archive_index.hpp"

#include <cstdio>
#include <fstream>
#include <sstream>
#include <stdexcept>

#include <nlohmann/json.hpp>

#include "ground/archive/field_naming.hpp"

namespace gondola::ground::archive {

using nlohmann::json;

namespace {

const dds::TopicLayout* layout_of(const ArchiveIndex& index, const std::string& topic) {
  for (const auto& t : index.topics)
    if (t.topic == topic) return &t;
  return nullptr;
}

void write_file_atomically(const std::string& path, const std::string& text) {
  const std::string tmp = path + ".tmp";
  {
    std::ofstream out(tmp, std::ios::trunc);
    out << text;
    if (!out.flush()) throw std::runtime_error("cannot write " + tmp);
  }
  if (std::rename(tmp.c_str(), path.c_str()) != 0) throw std::runtime_error("cannot rename " + tmp + " to " + path);
}

}  // namespace

void write_index(const std::string& dir, const ArchiveIndex& index) {
  json j;
  j["format"] = kFormatVersion;
  j["topics"] = json::array();
  for (const auto& t : index.topics)
    j["topics"].push_back(
        {{"topic", t.topic}, {"type", t.type}, {"reliable", t.reliable}, {"numbers", t.numbers}, {"texts", t.texts}});
  j["streams"] = json::array();
  for (const auto& s : index.streams)
    j["streams"].push_back({{"stream", s.name},
                            {"topic", s.topic},
                            {"instance", s.instance},
                            {"time_field", s.time_field},
                            {"number_fields", s.number_fields}});
  write_file_atomically(dir + "/" + kIndexFile, j.dump(1) + "\n");
}

ArchiveIndex read_index(const std::string& dir) {
  const std::string path = dir + "/" + kIndexFile;
  std::ifstream in(path);
  if (!in)
    throw std::runtime_error("no " + path + ": not an archive gondola record wrote (it writes " + kIndexFile +
                             " beside the dirfile's format)");
  ArchiveIndex index;
  try {
    const json j = json::parse(in);
    if (j.value("format", "") != kFormatVersion)
      throw std::runtime_error("format is \"" + j.value("format", "") + "\", expected \"" + kFormatVersion + "\"");
    for (const auto& t : j.at("topics")) {
      dds::TopicLayout layout;
      layout.topic = t.at("topic").get<std::string>();
      layout.type = t.at("type").get<std::string>();
      layout.reliable = t.at("reliable").get<bool>();
      layout.numbers = t.at("numbers").get<std::vector<std::string>>();
      layout.texts = t.at("texts").get<std::vector<std::string>>();
      index.topics.push_back(std::move(layout));
    }
    for (const auto& s : j.at("streams")) {
      StreamEntry e;
      e.name = s.at("stream").get<std::string>();
      e.topic = s.at("topic").get<std::string>();
      e.instance = s.at("instance").get<std::string>();
      e.time_field = s.at("time_field").get<std::string>();
      e.number_fields = s.at("number_fields").get<std::vector<std::string>>();
      const dds::TopicLayout* layout = layout_of(index, e.topic);
      if (!layout) throw std::runtime_error("stream " + e.name + " of topic " + e.topic + ", which is not in topics");
      if (layout->numbers.size() != e.number_fields.size())
        throw std::runtime_error("stream " + e.name + " has " + std::to_string(e.number_fields.size()) +
                                 " number fields, its topic's layout " + std::to_string(layout->numbers.size()));
      index.streams.push_back(std::move(e));
    }
  } catch (const json::exception& e) {
    throw std::runtime_error(path + ": " + e.what());
  } catch (const std::runtime_error& e) {
    throw std::runtime_error(path + ": " + e.what());
  }
  return index;
}

namespace {

template <class Line>
void for_each_field(const ArchiveIndex& index, Line line) {
  for (const auto& s : index.streams) {
    line(s.time_field, s, "(arrival time)", "s (UNIX, UTC)");
    const dds::TopicLayout* layout = layout_of(index, s.topic);
    for (std::size_t i = 0; i < s.number_fields.size(); ++i)
      line(s.number_fields[i], s, layout->numbers[i], unit_of(layout->numbers[i]));
  }
}

}  // namespace

void write_fields_table(const std::string& dir, const ArchiveIndex& index) {
  std::ostringstream out;
  out << "field\ttopic\tinstance\tmember\tunit\n";
  for_each_field(index, [&](const std::string& field, const StreamEntry& s, const std::string& member,
                            const std::string& unit) {
    out << field << '\t' << s.topic << '\t' << s.instance << '\t' << member << '\t' << unit << '\n';
  });
  write_file_atomically(dir + "/" + kFieldsFile, out.str());
}

std::string format_comments(const ArchiveIndex& index) {
  std::ostringstream out;
  out << kFormatCommentsMarker << " every field is FLOAT64, one sample per frame of its stream (topic or\n"
         "# instance); plot a field against its stream's _time field (UNIX seconds). Texts: texts.tsv.\n"
         "# field  topic  instance  member  [unit]\n";
  for_each_field(index, [&](const std::string& field, const StreamEntry& s, const std::string& member,
                            const std::string& unit) {
    out << "# " << field << "  " << s.topic << "  " << (s.instance.empty() ? "-" : s.instance) << "  " << member;
    if (!unit.empty()) out << "  [" << unit << "]";
    out << '\n';
  });
  return out.str();
}

}  // namespace gondola::ground::archive

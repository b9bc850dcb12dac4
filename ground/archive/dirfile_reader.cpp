#include "ground/archive/dirfile_reader.hpp"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <stdexcept>

#include <getdata/dirfile.h>

#include "ground/archive/text_lines.hpp"

namespace gondola::ground::archive {

namespace fs = std::filesystem;

namespace {

void check_is_dirfile(const std::string& dir) {
  std::error_code ec;
  if (!fs::exists(dir, ec)) throw std::runtime_error("archive " + dir + " does not exist");
  if (!fs::is_directory(dir, ec))
    throw std::runtime_error("archive " + dir + " is not a directory (a dirfile is a directory with a format file)");
  if (!fs::exists(fs::path(dir) / "format", ec))
    throw std::runtime_error("archive " + dir + " is not a dirfile: it has no format file (gondola record DIR makes one)");
}

std::vector<double> read_field(GetData::Dirfile& d, const std::string& dir, const std::string& field, std::size_t n) {
  std::vector<double> values(n);
  if (n == 0) return values;
  const std::size_t got = d.GetData(field.c_str(), 0, 0, 0, n, GetData::Float64, values.data());
  if (d.Error() || got != n)
    throw std::runtime_error("archive " + dir + ": cannot read " + std::to_string(n) + " samples of field " + field +
                             ": " + d.ErrorString());
  return values;
}

// The texts.tsv lines of each stream, in file order (frame order: the recorder writes in order).
std::map<std::string, std::vector<TextChange>> read_text_changes(const std::string& dir) {
  std::map<std::string, std::vector<TextChange>> by_stream;
  std::ifstream in(dir + "/" + kTextsFile);
  std::string line;
  TextChange c;
  while (std::getline(in, line))
    if (parse_text_change(line, c)) by_stream[c.stream].push_back(c);
  return by_stream;
}

}  // namespace

DirfileArchive::DirfileArchive(const std::string& dir) {
  check_is_dirfile(dir);
  const ArchiveIndex index = read_index(dir);
  GetData::Dirfile d(dir.c_str(), GD_RDONLY);
  if (d.Error()) throw std::runtime_error("archive " + dir + ": getdata cannot open it: " + d.ErrorString());
  for (const auto& t : index.topics) layouts_.push_back(std::make_unique<dds::TopicLayout>(t));
  const auto layout_of = [&](const std::string& topic) -> const dds::TopicLayout* {
    for (const auto& l : layouts_)
      if (l->topic == topic) return l.get();
    return nullptr;  // read_index checked every stream's topic
  };
  const auto changes = read_text_changes(dir);

  struct Row {
    int64_t utc_ns;
    std::size_t stream;
    std::size_t frame;
  };
  std::vector<Row> order;
  std::vector<std::vector<std::vector<double>>> columns;  // [stream][field][frame]
  std::vector<std::vector<std::vector<std::string>>> texts;  // [stream][frame][text]
  std::vector<std::vector<std::string>> writers;          // [stream][frame]
  for (const auto& e : index.streams) {
    ArchivedStream s;
    s.entry = e;
    s.layout = layout_of(e.topic);
    // Fields of one stream are written together; a recording cut short (killed between two
    // fields) may leave one longer: read what all of them hold.
    gd_off64_t n = d.EoF(e.time_field.c_str());
    if (d.Error()) throw std::runtime_error("archive " + dir + ": field " + e.time_field + ": " + d.ErrorString());
    for (const auto& f : e.number_fields) {
      const gd_off64_t m = d.EoF(f.c_str());
      if (d.Error()) throw std::runtime_error("archive " + dir + ": field " + f + ": " + d.ErrorString());
      n = std::min(n, m);
    }
    s.samples = static_cast<std::size_t>(std::max<gd_off64_t>(n, 0));
    std::vector<std::vector<double>> cols;
    const std::vector<double> times = read_field(d, dir, e.time_field, s.samples);
    for (const auto& f : e.number_fields) cols.push_back(read_field(d, dir, f, s.samples));

    std::vector<std::vector<std::string>> stream_texts(s.samples);
    std::vector<std::string> stream_writers(s.samples);
    std::vector<std::string> current(s.layout->texts.size());
    std::string writer;
    const auto it = changes.find(e.name);
    std::size_t next = 0;
    for (std::size_t frame = 0; frame < s.samples; ++frame) {
      while (it != changes.end() && next < it->second.size() && it->second[next].frame <= frame) {
        const TextChange& c = it->second[next++];
        if (c.member == kWriterMember) {
          writer = c.text;
          continue;
        }
        const auto m = std::find(s.layout->texts.begin(), s.layout->texts.end(), c.member);
        if (m != s.layout->texts.end()) current[m - s.layout->texts.begin()] = c.text;
      }
      stream_texts[frame] = current;
      stream_writers[frame] = writer;
      order.push_back({std::llround(times[frame] * 1e9), streams_.size(), frame});
    }
    columns.push_back(std::move(cols));
    texts.push_back(std::move(stream_texts));
    writers.push_back(std::move(stream_writers));
    streams_.push_back(std::move(s));
  }
  std::stable_sort(order.begin(), order.end(), [](const Row& a, const Row& b) { return a.utc_ns < b.utc_ns; });
  samples_.reserve(order.size());
  for (const Row& r : order) {
    dds::FlatSample f;
    f.layout = streams_[r.stream].layout;
    f.numbers.reserve(columns[r.stream].size());
    for (const auto& col : columns[r.stream]) f.numbers.push_back(col[r.frame]);
    f.texts = std::move(texts[r.stream][r.frame]);
    f.writer_process = writers[r.stream][r.frame];
    f.arrival_utc_ns = r.utc_ns;
    f.arrival_ns = r.utc_ns;
    samples_.push_back(std::move(f));
  }
}

std::vector<const dds::TopicLayout*> DirfileArchive::layouts() const {
  std::vector<const dds::TopicLayout*> out;
  for (const auto& l : layouts_) out.push_back(l.get());
  return out;
}

}  // namespace gondola::ground::archive

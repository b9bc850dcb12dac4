#include "ground/archive/dirfile_recorder.hpp"

#include <algorithm>
#include <chrono>
#include <filesystem>
#include <iterator>
#include <set>
#include <stdexcept>

#include <getdata/dirfile.h>

#include "ground/archive/field_naming.hpp"

namespace gondola::ground::archive {

namespace fs = std::filesystem;

namespace {

void create_empty_dir(const std::string& dir) {
  std::error_code ec;
  if (fs::exists(dir, ec)) {
    if (!fs::is_directory(dir, ec)) throw std::runtime_error("archive " + dir + " exists and is not a directory");
    if (!fs::is_empty(dir, ec))
      throw std::runtime_error("archive directory " + dir +
                               " is not empty; an archive is never overwritten: give a new (or empty) directory");
  } else if (!fs::create_directories(dir, ec)) {
    throw std::runtime_error("cannot create archive directory " + dir + ": " + ec.message());
  }
}

std::ofstream open_text(const std::string& path, const char* header) {
  std::ofstream out(path, std::ios::app);
  if (!out) throw std::runtime_error("cannot write " + path);
  out << header;
  return out;
}

bool same_members(const dds::TopicLayout& a, const dds::TopicLayout& b) {
  return a.type == b.type && a.numbers == b.numbers && a.texts == b.texts;
}

int index_of(const std::vector<std::string>& names, const char* name) {
  const auto it = std::find(names.begin(), names.end(), name);
  return it == names.end() ? -1 : static_cast<int>(it - names.begin());
}

}  // namespace

DirfileRecorder::DirfileRecorder(const std::string& dir, double flush_period_s) : dir_(dir) {
  create_empty_dir(dir_);
  dirfile_ = std::make_unique<GetData::Dirfile>(dir_.c_str(), GD_RDWR | GD_CREAT | GD_EXCL);
  if (dirfile_->Error()) throw std::runtime_error("cannot create dirfile " + dir_ + ": " + dirfile_->ErrorString());
  dirfile_->MetaFlush();  // the format file exists from the start: kst2 and checkdirfile open it at once
  write_index(dir_, index_);
  write_fields_table(dir_, index_);
  texts_ = open_text(dir_ + "/" + kTextsFile, kTextsHeader);
  events_ = open_text(dir_ + "/" + kEventsFile, "# utc\tprocess\tcomponent\tseverity\tkey\tcount\ttext\n");
  commands_ = open_text(dir_ + "/" + kCommandsFile, "");
  if (flush_period_s > 0) thread_ = std::thread([this, flush_period_s] { run(flush_period_s); });
}

DirfileRecorder::~DirfileRecorder() {
  try {
    close();
  } catch (...) {
    // A destructor cannot report; close() called by the owner does.
  }
}

void DirfileRecorder::record(const dds::FlatSample& sample) {
  if (!sample.layout) throw std::invalid_argument("a FlatSample without its layout");
  std::lock_guard lock(pending_mutex_);
  if (closed_) throw std::logic_error("record() on a closed archive " + dir_);
  auto& own = layouts_[sample.layout->topic];
  if (!own) {
    own = std::make_unique<dds::TopicLayout>(*sample.layout);
  } else if (own.get() != sample.layout && !same_members(*own, *sample.layout)) {
    ++refused_;  // a topic's type cannot change under one name (DDS refuses it); a layout that does is not ours
    return;
  }
  if (sample.numbers.size() != own->numbers.size() || sample.texts.size() != own->texts.size()) {
    ++refused_;
    return;
  }
  pending_.push_back({own.get(), sample.numbers, sample.texts, sample.writer_process, sample.arrival_utc_ns});
}

void DirfileRecorder::command_log(const CommandRecord& command) {
  std::lock_guard lock(commands_mutex_);
  commands_ << command_line(command);
  commands_.flush();
}

void DirfileRecorder::flush() {
  std::lock_guard lock(write_mutex_);
  if (dirfile_) write_pending();
}

void DirfileRecorder::close() {
  {
    std::lock_guard lock(wake_mutex_);
    stop_ = true;
  }
  wake_.notify_all();
  if (thread_.joinable()) thread_.join();
  std::lock_guard lock(write_mutex_);
  if (!dirfile_) return;
  write_pending();
  {
    std::lock_guard p(pending_mutex_);
    closed_ = true;
  }
  dirfile_->Flush();  // the end of a recording is on disk, not only in the page cache
  dirfile_->Close();
  dirfile_.reset();
  write_metadata();  // Close() may rewrite the format file without our comments
}

RecorderCounts DirfileRecorder::counts() const {
  RecorderCounts c;
  {
    std::lock_guard lock(counts_mutex_);
    c = counts_;
  }
  std::lock_guard lock(pending_mutex_);
  c.refused = refused_;
  return c;
}

void DirfileRecorder::run(double period_s) {
  const auto period = std::chrono::duration<double>(period_s);
  std::unique_lock lock(wake_mutex_);
  while (!stop_) {
    wake_.wait_for(lock, period, [this] { return stop_; });
    if (stop_) break;
    lock.unlock();
    try {
      flush();
    } catch (const std::exception& e) {
      std::lock_guard c(counts_mutex_);
      if (counts_.first_error.empty()) counts_.first_error = e.what();
    }
    lock.lock();
  }
}

void DirfileRecorder::write_pending() {
  std::vector<Pending> batch;
  {
    std::lock_guard lock(pending_mutex_);
    batch.swap(pending_);
  }
  uint64_t events = 0, changes = 0;
  for (const Pending& p : batch) {
    Stream& s = stream_for(p);
    const uint64_t frame = s.frames_written + s.times.size();
    s.times.push_back(static_cast<double>(p.utc_ns) * 1e-9);
    for (std::size_t i = 0; i < p.numbers.size(); ++i) s.columns[i].push_back(p.numbers[i]);
    changes += note_texts(s, p, frame);
    if (p.layout->topic == "gondola/events") {
      const auto text = [&](const char* name) {
        const int i = index_of(p.layout->texts, name);
        return i < 0 ? std::string() : p.texts[i];
      };
      const auto number = [&](const char* name) {
        const int i = index_of(p.layout->numbers, name);
        return i < 0 ? 0.0 : p.numbers[i];
      };
      events_ << event_line(p.utc_ns, p.writer_process, text("component_name"), static_cast<int>(number("severity")),
                            text("key"), number("count"), text("text"));
      ++events;
    }
  }
  if (metadata_changed_) {
    if (dirfile_->MetaFlush() != 0) throw std::runtime_error(std::string("getdata: ") + dirfile_->ErrorString());
  }
  write_columns();
  update_reference();
  if (metadata_changed_) {
    write_metadata();
    metadata_changed_ = false;
  }
  texts_.flush();
  events_.flush();
  std::lock_guard c(counts_mutex_);
  counts_.samples += batch.size();
  counts_.events += events;
  counts_.text_changes += changes;
  counts_.topics = index_.topics.size();
  counts_.streams = index_.streams.size();
  std::size_t fields = 0;
  for (const auto& s : index_.streams) fields += 1 + s.number_fields.size();
  counts_.fields = fields;
}

DirfileRecorder::Stream& DirfileRecorder::stream_for(const Pending& p) {
  dds::FlatSample view;
  view.layout = p.layout;
  view.numbers = p.numbers;
  view.texts = p.texts;
  std::string instance, raw_key;
  try {
    instance = instance_of(view);
    for (const auto& part : instance_key(view)) raw_key += part + '\n';
  } catch (const std::invalid_argument&) {
    instance = "";  // a topic of that name with another type: one stream, as any topic
  }
  const auto key = std::make_pair(p.layout->topic, raw_key);
  if (auto it = stream_by_key_.find(key); it != stream_by_key_.end()) return *it->second;

  if (std::none_of(index_.topics.begin(), index_.topics.end(),
                   [&](const dds::TopicLayout& t) { return t.topic == p.layout->topic; }))
    index_.topics.push_back(*p.layout);

  // Names are unique over the archive: a second stream or member that sanitizes to a name taken
  // gets _2, _3, ... (in the order they appeared; fields.tsv says which is which).
  std::set<std::string> taken = {"format", "INDEX"};  // a stream's directory beside DIR/format; getdata's own field
  for (const auto& s : index_.streams) {
    taken.insert(s.name);
    taken.insert(s.time_field);
    taken.insert(s.number_fields.begin(), s.number_fields.end());
  }
  const auto unique = [&](const std::string& name) {
    std::string candidate = name;
    for (int n = 2; taken.count(candidate); ++n) candidate = name + "_" + std::to_string(n);
    taken.insert(candidate);
    return candidate;
  };
  StreamEntry e;
  e.topic = p.layout->topic;
  e.instance = instance;
  e.name = unique(stream_name(e.topic, instance));
  e.time_field = unique(time_field(e.name));
  for (const auto& member : p.layout->numbers) e.number_fields.push_back(unique(member_field(e.name, member)));
  add_stream_fields(e);
  index_.streams.push_back(e);

  auto s = std::make_unique<Stream>();
  s->entry = std::move(e);
  s->layout = p.layout;
  s->columns.resize(p.layout->numbers.size());
  Stream* raw = s.get();
  streams_.push_back(std::move(s));
  stream_by_key_[key] = raw;
  metadata_changed_ = true;
  return *raw;
}

void DirfileRecorder::add_stream_fields(const StreamEntry& e) {
  // Each stream is a fragment in a directory of its own: a dirfile by itself, whose length is its
  // own (kst2 reads every field of a dirfile up to its reference field's length, and pads a
  // shorter one with its first samples), and included by DIR/format, so DIR holds every field.
  std::error_code ec;
  fs::create_directory(fs::path(dir_) / e.name, ec);
  if (ec) throw std::runtime_error("cannot create " + dir_ + "/" + e.name + ": " + ec.message());
  const int fragment = dirfile_->Include((e.name + "/format").c_str(), 0, GD_CREAT | GD_EXCL);
  if (fragment < 0 || dirfile_->Error())
    throw std::runtime_error("getdata cannot include " + e.name + "/format: " + dirfile_->ErrorString());
  const auto add = [&](const std::string& name) {
    GetData::RawEntry raw(name.c_str(), GetData::Float64, 1, fragment);
    if (dirfile_->Add(raw) != 0)
      throw std::runtime_error("getdata cannot add field " + name + ": " + dirfile_->ErrorString());
  };
  add(e.time_field);
  for (const auto& f : e.number_fields) add(f);
}

uint64_t DirfileRecorder::note_texts(Stream& s, const Pending& p, uint64_t frame) {
  uint64_t lines = 0;
  const auto change = [&](const std::string& member, const std::string& text) {
    texts_ << text_change_line({frame, p.utc_ns, s.entry.name, member, text});
    ++lines;
  };
  if (!s.texts_seen) s.last_texts.assign(p.texts.size(), std::string());
  for (std::size_t i = 0; i < p.texts.size(); ++i) {
    if (s.texts_seen && p.texts[i] == s.last_texts[i]) continue;
    change(p.layout->texts[i], p.texts[i]);
    s.last_texts[i] = p.texts[i];
  }
  if (!s.texts_seen || p.writer_process != s.last_writer) {
    change(kWriterMember, p.writer_process);
    s.last_writer = p.writer_process;
  }
  s.texts_seen = true;
  return lines;
}

void DirfileRecorder::write_columns() {
  uint64_t bytes = 0;
  for (auto& s : streams_) {
    const std::size_t n = s->times.size();
    if (n == 0) continue;
    const auto put = [&](const std::string& field, const std::vector<double>& values) {
      const std::size_t written = dirfile_->PutData(field.c_str(), 0, static_cast<gd_off64_t>(s->frames_written), 0, n,
                                                    GetData::Float64, values.data());
      if (written != n || dirfile_->Error())
        throw std::runtime_error("getdata cannot write field " + field + ": " + dirfile_->ErrorString());
      bytes += n * sizeof(double);
    };
    put(s->entry.time_field, s->times);
    for (std::size_t i = 0; i < s->columns.size(); ++i) {
      put(s->entry.number_fields[i], s->columns[i]);
      s->columns[i].clear();
    }
    s->times.clear();
    s->frames_written += n;
    // Closed at once, so the open files are one stream's at most, however many streams (links
    // and tasks multiply them) and whatever the process's file limit. Closed, not flushed:
    // Flush() would fsync every field every period (hundreds a second); the data are in the
    // page cache, which other processes (kst2) read, and the kernel writes them back.
    if (dirfile_->RawClose() != 0)
      throw std::runtime_error("getdata cannot close stream " + s->entry.name + ": " + dirfile_->ErrorString());
  }
  std::lock_guard c(counts_mutex_);
  counts_.bytes += bytes;
}

void DirfileRecorder::update_reference() {
  // kst2 reads every field up to the reference field's length only: the longest stream's time
  // is the reference, or a fast topic would show only as far as a slow one reached.
  const Stream* longest = nullptr;
  for (const auto& s : streams_)
    if (!longest || s->frames_written > longest->frames_written) longest = s.get();
  if (!longest || longest->entry.time_field == reference_) return;
  reference_ = longest->entry.time_field;
  std::unique_ptr<GetData::RawEntry>(dirfile_->Reference(reference_.c_str()));  // a copy we own
  if (dirfile_->MetaFlush() != 0) throw std::runtime_error(std::string("getdata: ") + dirfile_->ErrorString());
  metadata_changed_ = true;  // the format file was rewritten: its comments again
}

void DirfileRecorder::write_metadata() {
  write_index(dir_, index_);
  write_fields_table(dir_, index_);
  // Replaces the comments after getdata's own lines: MetaFlush() rewrites the file without them.
  const std::string path = dir_ + "/format";
  std::string text;
  {
    std::ifstream in(path);
    text.assign(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
  }
  if (const std::size_t ours = text.find(kFormatCommentsMarker); ours != std::string::npos) text.resize(ours);
  const std::string tmp = path + ".tmp";  // renamed over it: a reader never sees half a format file
  {
    std::ofstream out(tmp, std::ios::trunc);
    out << text << format_comments(index_);
    if (!out.flush()) throw std::runtime_error("cannot write " + tmp);
  }
  fs::rename(tmp, path);
}

}  // namespace gondola::ground::archive

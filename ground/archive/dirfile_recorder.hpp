#pragma once
// The ground's archive (README.md): every FlatSample the feed hands it, as a getdata dirfile that
// kst2 plots while it grows (DIR holds every field; DIR/<stream> is the dirfile of one stream). record() only copies the sample into memory; a thread of the
// recorder's own writes to disk every flush period, so a slow disk never holds up the feed.
#include <condition_variable>
#include <cstdint>
#include <fstream>
#include <map>
#include <memory>
#include <mutex>
#include <string>
#include <thread>
#include <vector>

#include "ground/archive/archive_index.hpp"
#include "ground/archive/text_lines.hpp"
#include "runtime/dds/telemetry_feed.hpp"

namespace GetData {
class Dirfile;
}

namespace gondola::ground::archive {

struct RecorderCounts {
  std::size_t topics = 0;
  std::size_t streams = 0;
  std::size_t fields = 0;
  uint64_t samples = 0;        // written to the dirfile
  uint64_t bytes = 0;          // of RAW data written
  uint64_t text_changes = 0;   // lines of texts.tsv
  uint64_t events = 0;         // lines of events.log
  uint64_t refused = 0;        // samples whose layout disagreed with their topic's first
  std::string first_error;     // the writer thread's first failure (disk full, ...), "" if none
};

class DirfileRecorder {
 public:
  // Creates the dirfile in `dir`, which must not exist or be empty (an archive is never
  // overwritten); throws std::runtime_error saying which. `flush_period_s` <= 0: no thread, the
  // caller calls flush().
  explicit DirfileRecorder(const std::string& dir, double flush_period_s = 0.25);
  ~DirfileRecorder();  // writes what is buffered
  DirfileRecorder(const DirfileRecorder&) = delete;
  DirfileRecorder& operator=(const DirfileRecorder&) = delete;

  // Copies `sample` (and, the first time its topic is seen, its layout) into memory.
  void record(const dds::FlatSample& sample);
  // A command the ground sent and its answer, appended to commands.log at once.
  void command_log(const CommandRecord& command);
  // Writes everything recorded so far into the dirfile's files (what the thread does each period):
  // visible to other readers at once, on disk when the kernel writes it back (close() syncs).
  void flush();
  // flush(), then stops the thread and closes the dirfile; record() after close() throws.
  void close();

  RecorderCounts counts() const;
  const std::string& dir() const { return dir_; }

 private:
  struct Pending {
    const dds::TopicLayout* layout;  // the recorder's copy
    std::vector<double> numbers;
    std::vector<std::string> texts;
    std::string writer_process;
    int64_t utc_ns;
  };
  struct Stream {
    StreamEntry entry;
    const dds::TopicLayout* layout;
    uint64_t frames_written = 0;
    std::vector<double> times;                  // pending, UNIX seconds
    std::vector<std::vector<double>> columns;   // pending, one per number
    std::vector<std::string> last_texts;        // as last written to texts.tsv
    std::string last_writer;
    bool texts_seen = false;
  };

  void run(double period_s);
  void write_pending();  // under write_mutex_
  Stream& stream_for(const Pending& p);
  void add_stream_fields(const StreamEntry& entry);
  uint64_t note_texts(Stream& s, const Pending& p, uint64_t frame);  // lines written
  void write_columns();
  void update_reference();
  void write_metadata();

  std::string dir_;
  std::unique_ptr<GetData::Dirfile> dirfile_;

  mutable std::mutex pending_mutex_;  // record() against the writer
  std::map<std::string, std::unique_ptr<dds::TopicLayout>> layouts_;
  std::vector<Pending> pending_;
  bool closed_ = false;
  uint64_t refused_ = 0;

  std::mutex write_mutex_;  // one write cycle at a time (the thread, flush(), close())
  ArchiveIndex index_;
  std::vector<std::unique_ptr<Stream>> streams_;
  std::map<std::pair<std::string, std::string>, Stream*> stream_by_key_;  // (topic, instance_key as sent)
  bool metadata_changed_ = false;
  std::string reference_;
  std::ofstream texts_, events_;
  std::mutex commands_mutex_;
  std::ofstream commands_;

  mutable std::mutex counts_mutex_;
  RecorderCounts counts_;

  std::mutex wake_mutex_;
  std::condition_variable wake_;
  bool stop_ = false;
  std::thread thread_;
};

}  // namespace gondola::ground::archive

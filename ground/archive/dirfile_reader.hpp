#pragma once
// An archive the recorder wrote, read back for a replay (or a test): its topics' layouts and
// every sample of every stream, merged into arrival order, with the texts of texts.tsv.
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "ground/archive/archive_index.hpp"
#include "runtime/dds/telemetry_feed.hpp"

namespace gondola::ground::archive {

struct ArchivedStream {
  StreamEntry entry;
  const dds::TopicLayout* layout = nullptr;
  std::size_t samples = 0;
};

class DirfileArchive {
 public:
  // Reads the whole archive into memory. Throws std::runtime_error naming `dir` and what is
  // wrong: missing, not a dirfile, no index.json, a field the index names but the dirfile lacks.
  explicit DirfileArchive(const std::string& dir);
  DirfileArchive(const DirfileArchive&) = delete;
  DirfileArchive& operator=(const DirfileArchive&) = delete;

  std::vector<const dds::TopicLayout*> layouts() const;
  const std::vector<ArchivedStream>& streams() const { return streams_; }
  // Every sample in arrival order (equal times: in stream order); layout points into this archive.
  // arrival_ns is arrival_utc_ns (the monotonic clock of the recording is not kept).
  const std::vector<dds::FlatSample>& samples() const { return samples_; }
  // The first and last arrival (UNIX ns); 0 for an archive without samples.
  int64_t first_utc_ns() const { return samples_.empty() ? 0 : samples_.front().arrival_utc_ns; }
  int64_t last_utc_ns() const { return samples_.empty() ? 0 : samples_.back().arrival_utc_ns; }

 private:
  std::vector<std::unique_ptr<dds::TopicLayout>> layouts_;
  std::vector<ArchivedStream> streams_;
  std::vector<dds::FlatSample> samples_;
};

}  // namespace gondola::ground::archive

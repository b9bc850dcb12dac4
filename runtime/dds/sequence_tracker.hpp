#pragma once
// Sequence bookkeeping per writer: every sample's header.seq counts its port's writes, so a gap is
// a number of lost samples, a step back to 1 is the writer's process restarting, and any other
// step back is a duplicate. Used by the bridge's inbound ports and by `gondola topic hz`.
#include <algorithm>
#include <array>
#include <cstdint>
#include <cstring>
#include <vector>

namespace gondola::dds {

class SequenceTracker {
 public:
  struct Step {
    uint64_t lost = 0;  // samples missing before this one
    bool duplicate = false;
    bool restart = false;
  };

  // `writer` identifies the writer (its DDS instance handle, up to 16 bytes). A topic normally has
  // one writer; a few are tolerated, each with its own sequence.
  Step observe(const void* writer, std::size_t size, uint64_t seq) {
    std::array<unsigned char, 16> key{};
    std::memcpy(key.data(), writer, std::min(size, key.size()));
    Writer* w = nullptr;
    for (auto& candidate : writers_)
      if (candidate.handle == key) w = &candidate;
    if (!w) {
      writers_.push_back(Writer{key, 0});
      w = &writers_.back();
    }
    Step s;
    if (w->last_seq == 0 || seq == w->last_seq + 1) {
      // first sample of this writer, or in order
    } else if (seq > w->last_seq + 1) {
      s.lost = seq - w->last_seq - 1;
    } else if (seq == 1) {
      s.restart = true;
    } else {
      s.duplicate = true;
      return s;  // an old sample: the writer's position stays at its newest, or the next would look lost
    }
    w->last_seq = seq;
    return s;
  }

  std::size_t writers() const { return writers_.size(); }

 private:
  struct Writer {
    std::array<unsigned char, 16> handle{};
    uint64_t last_seq = 0;
  };
  std::vector<Writer> writers_;
};

}  // namespace gondola::dds

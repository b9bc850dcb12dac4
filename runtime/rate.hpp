#pragma once
#include <cstdint>
#include <string>
#include <string_view>

namespace gondola {

// A task rate held as an exact fraction (e.g. "119.1" Hz = 1191/10), so that the k-th release is
// exactly round(k * 1e9 / rate) ns for any k: 13 kHz and 120 Hz never drift or share a divider.
class Rate {
 public:
  Rate() = default;
  Rate(int64_t numerator, int64_t denominator);

  // Parses a positive decimal ("13000", "119.1", "0.5"); throws std::invalid_argument naming the text.
  static Rate parse(std::string_view text);

  double hz() const { return static_cast<double>(num_) / static_cast<double>(den_); }
  int64_t release_ns(uint64_t k) const;  // round(k * 1e9 / rate)
  int64_t period_ns() const { return release_ns(1); }
  // The shortest time from any release to the n-th after it: floor(n * 1e9 / rate).
  int64_t shortest_span_ns(uint64_t n) const;
  // The last release index whose time is <= t_ns (t_ns >= 0).
  uint64_t last_release_at_or_before(int64_t t_ns) const;
  std::string str() const;

 private:
  int64_t num_ = 1;
  int64_t den_ = 1;
};

}  // namespace gondola

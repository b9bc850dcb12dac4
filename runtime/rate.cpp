#include "runtime/rate.hpp"

#include <cstdio>
#include <numeric>
#include <stdexcept>

namespace gondola {

Rate::Rate(int64_t numerator, int64_t denominator) {
  if (numerator <= 0 || denominator <= 0) throw std::invalid_argument("rate must be positive");
  const int64_t g = std::gcd(numerator, denominator);
  num_ = numerator / g;
  den_ = denominator / g;
}

Rate Rate::parse(std::string_view text) {
  const std::string shown(text);
  auto bad = [&](const char* why) {
    return std::invalid_argument("rate '" + shown + "' " + why +
                                 "; expected a positive decimal number of Hz such as 13000 or 119.1");
  };
  if (text.empty()) throw bad("is empty");
  int64_t num = 0, den = 1;
  bool seen_point = false, seen_digit = false;
  int decimals = 0;
  for (char c : text) {
    if (c == '.') {
      if (seen_point) throw bad("has two decimal points");
      seen_point = true;
    } else if (c >= '0' && c <= '9') {
      seen_digit = true;
      if (num > (INT64_MAX / 10) - 10) throw bad("is too large");
      num = num * 10 + (c - '0');
      if (seen_point) {
        if (++decimals > 9) throw bad("has more than 9 decimals");
        den *= 10;
      }
    } else {
      throw bad("is not a number");
    }
  }
  if (!seen_digit) throw bad("is not a number");
  if (num == 0) throw bad("is not positive");
  return Rate(num, den);
}

int64_t Rate::release_ns(uint64_t k) const {
  // round(k * 1e9 * den / num), exact in 128-bit integers.
  const __int128 n = static_cast<__int128>(k) * 1000000000 * den_;
  return static_cast<int64_t>((2 * n + num_) / (2 * static_cast<__int128>(num_)));
}

int64_t Rate::shortest_span_ns(uint64_t n) const {
  // Releases are rounded to the ns, so a span of n periods is floor(n * p) or one more.
  return static_cast<int64_t>(static_cast<__int128>(n) * 1000000000 * den_ / num_);
}

uint64_t Rate::last_release_at_or_before(int64_t t_ns) const {
  if (t_ns <= 0) return 0;
  // Estimate, then correct by the rounding of release_ns.
  const __int128 est = static_cast<__int128>(t_ns) * num_ / (static_cast<__int128>(1000000000) * den_);
  uint64_t k = static_cast<uint64_t>(est);
  while (k > 0 && release_ns(k) > t_ns) --k;
  while (release_ns(k + 1) <= t_ns) ++k;
  return k;
}

std::string Rate::str() const {
  if (den_ == 1) return std::to_string(num_);
  // den is a power of ten times a divisor of it; print with enough decimals.
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.9g", hz());
  return buf;
}

}  // namespace gondola

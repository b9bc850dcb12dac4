#pragma once
// Fixed-size text for the real-time side: reasons, event texts and names that travel in
// char arrays of the IDL types, formatted without allocation.
#include <array>
#include <cstdarg>
#include <cstddef>
#include <cstdio>
#include <cstring>
#include <string>
#include <string_view>

namespace gondola {

template <std::size_t N>
void copy_text(std::array<char, N>& dst, std::string_view src) {
  const std::size_t n = src.size() < N - 1 ? src.size() : N - 1;
  if (n > 0) std::memcpy(dst.data(), src.data(), n);  // an empty view's data() may be null
  dst[n] = '\0';
}

template <std::size_t N>
std::string_view text_of(const std::array<char, N>& src) {
  return std::string_view(src.data(), strnlen(src.data(), N));
}

template <std::size_t N>
__attribute__((format(printf, 2, 3))) void format_text(std::array<char, N>& dst, const char* fmt, ...) {
  va_list args;
  va_start(args, fmt);
  std::vsnprintf(dst.data(), N, fmt, args);
  va_end(args);
}

// Reason text of a refusal; empty means accepted.
using Reason = std::array<char, 120>;

// Levenshtein distance of short names (up to 63 characters; longer ones compare by length only),
// for "did you mean" hints. Allocation-free, so a refused command can use it.
std::size_t edit_distance(std::string_view a, std::string_view b);
// The candidate nearest to `name` if it is a plausible typo of it (a few edits, or `name` is the
// start of a longer candidate such as "amplitude" for "amplitude_deg"), else empty.
std::string_view nearest_name(std::string_view name, const auto& candidates) {
  std::string_view best;
  std::size_t best_d = std::string_view::npos;
  for (const auto& c : candidates) {
    const std::string_view cv(c);
    std::size_t d = edit_distance(name, cv);
    if (name.size() >= 3 && cv.size() > name.size() && cv.substr(0, name.size()) == name) d = std::min<std::size_t>(d, 1);
    if (d < best_d) {
      best_d = d;
      best = cv;
    }
  }
  const std::size_t limit = name.size() <= 4 ? 1 : (name.size() <= 8 ? 2 : 3);
  return best_d <= limit ? best : std::string_view();
}

}  // namespace gondola

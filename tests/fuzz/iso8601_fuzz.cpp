// libFuzzer: any text as an ISO 8601 UTC time. Refused with std::invalid_argument, or parsed into
// a calendar date and time in range that formats and parses back to the same value.
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <stdexcept>
#include <string_view>

#include "sky/iso8601.hpp"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, std::size_t size) {
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  gondola::sky::CivilUtc t;
  try {
    t = gondola::sky::parse_iso8601_utc(text);
  } catch (const std::invalid_argument&) {
    return 0;
  }
  if (t.month < 1 || t.month > 12 || t.day < 1 || t.day > 31 || t.hour < 0 || t.hour > 23 || t.minute < 0 ||
      t.minute > 59 || !(t.second >= 0 && t.second < 61))
    std::abort();
  const gondola::sky::CivilUtc back = gondola::sky::parse_iso8601_utc(gondola::sky::format_iso8601_utc(t, 9));
  if (back.year != t.year || back.month != t.month || back.day != t.day || back.hour != t.hour ||
      back.minute != t.minute || !(back.second - t.second < 1e-9 && t.second - back.second < 1e-9))
    std::abort();
  return 0;
}

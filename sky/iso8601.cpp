#include "sky/iso8601.hpp"

#include <cctype>
#include <cmath>
#include <cstdio>
#include <stdexcept>

namespace gondola::sky {
namespace {

[[noreturn]] void refuse(std::string_view text, const std::string& what) {
  throw std::invalid_argument("UTC '" + std::string(text) + "': " + what + "; expected the form " +
                              kIso8601Example + " (fractional seconds allowed)");
}

// `width` digits at `pos`.
int digits(std::string_view text, std::size_t pos, std::size_t width, const char* field) {
  if (pos + width > text.size()) refuse(text, std::string("too short, ") + field + " missing");
  int v = 0;
  for (std::size_t i = pos; i < pos + width; ++i) {
    if (!std::isdigit(static_cast<unsigned char>(text[i]))) refuse(text, std::string(field) + " is not a number");
    v = v * 10 + (text[i] - '0');
  }
  return v;
}

void expect(std::string_view text, std::size_t pos, char c) {
  if (pos >= text.size() || text[pos] != c)
    refuse(text, std::string("expected '") + c + "' at character " + std::to_string(pos + 1));
}

}  // namespace

CivilUtc parse_iso8601_utc(std::string_view text) {
  CivilUtc c;
  c.year = digits(text, 0, 4, "year");
  expect(text, 4, '-');
  c.month = digits(text, 5, 2, "month");
  expect(text, 7, '-');
  c.day = digits(text, 8, 2, "day");
  expect(text, 10, 'T');
  c.hour = digits(text, 11, 2, "hour");
  expect(text, 13, ':');
  c.minute = digits(text, 14, 2, "minute");
  expect(text, 16, ':');
  const int whole = digits(text, 17, 2, "second");
  std::size_t pos = 19;
  double fraction = 0.0, scale = 0.1;
  if (pos < text.size() && text[pos] == '.') {
    ++pos;
    const std::size_t first = pos;
    // Digits past the nanosecond are read and dropped: their sum could reach a whole second
    // (":60.9999…9Z" read as 61 s, which then formats as no valid time).
    for (; pos < text.size() && std::isdigit(static_cast<unsigned char>(text[pos])); ++pos, scale *= 0.1)
      if (pos - first < 9) fraction += (text[pos] - '0') * scale;
    if (pos == first) refuse(text, "no digits after the decimal point");
  }
  if (pos >= text.size() || text[pos] != 'Z') refuse(text, "the time must end in Z (UTC)");
  if (pos + 1 != text.size()) refuse(text, "unexpected text after the Z");
  c.second = whole + fraction;
  if (c.month < 1 || c.month > 12) refuse(text, "month " + std::to_string(c.month) + " is not 01..12");
  if (c.day < 1 || c.day > 31) refuse(text, "day " + std::to_string(c.day) + " is not 01..31");
  if (c.hour > 23) refuse(text, "hour " + std::to_string(c.hour) + " is not 00..23");
  if (c.minute > 59) refuse(text, "minute " + std::to_string(c.minute) + " is not 00..59");
  if (whole > 60) refuse(text, "second " + std::to_string(whole) + " is not 00..60");
  return c;
}

std::string format_iso8601_utc(const CivilUtc& c, int decimals) {
  decimals = decimals < 0 ? 0 : (decimals > 9 ? 9 : decimals);
  char buf[64];
  const int width = decimals > 0 ? decimals + 3 : 2;
  std::snprintf(buf, sizeof buf, "%04d-%02d-%02dT%02d:%02d:%0*.*fZ", c.year, c.month, c.day, c.hour, c.minute,
                width, decimals, c.second);
  return buf;
}

}  // namespace gondola::sky

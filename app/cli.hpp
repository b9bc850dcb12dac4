#pragma once
// A small command-line parser: `gondola SUB [positional...] [--flag] [--key value]`.
// Unknown options and malformed values are errors that say what was expected.
#include <map>
#include <optional>
#include <set>
#include <stdexcept>
#include <string>
#include <vector>

namespace gondola::cli {

struct UsageError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

// A finite decimal number (no hex, no blanks), the whole of `text`; false otherwise.
bool parse_finite(const std::string& text, double& x);

// `text`, the value of `option` (or a value's label, "--box DEC1"), as a finite number in lo..hi;
// otherwise a UsageError quoting the text as typed and the range expected.
double number_in_range(const std::string& option, const std::string& text, double lo, double hi);

// Creates the output directory `dir` (the value of `option`) before any work is done, so that a
// long run never ends on "cannot write"; a UsageError if it is empty or cannot be created or written.
// Returns the outermost directory it created ("" if `dir` existed), for remove_created_dir().
std::string make_output_dir(const std::string& option, const std::string& dir);
// Removes what make_output_dir() created, if it still holds nothing but directories: a command
// refused before it started leaves no trace.
void remove_created_dir(const std::string& created);

class Args {
 public:
  // `flags` take no value; `options` take one; `multi_options` take the given number of values,
  // each its own word (`--radec 10 -30`; a value may be a negative number): see values().
  // An option with values given twice is an error: which of the two was meant cannot be guessed.
  Args(const std::vector<std::string>& argv, std::set<std::string> flags, std::set<std::string> options,
       std::map<std::string, std::size_t> multi_options = {});

  const std::vector<std::string>& positional() const { return positional_; }
  bool flag(const std::string& name) const { return flags_seen_.count(name) > 0; }
  std::optional<std::string> get(const std::string& name) const;
  std::string get_or(const std::string& name, const std::string& fallback) const;
  double number(const std::string& name, double fallback) const;             // finite
  double number_in(const std::string& name, double fallback, double lo, double hi) const;
  long integer(const std::string& name, long fallback) const;
  // Checked before any narrowing, so that 4294967297 is refused rather than read as 1; the
  // fallback (when the option is absent) is returned as it is.
  long integer_in(const std::string& name, long fallback, long lo, long hi) const;
  // The values of a multi-value option, in order; empty if it was not given.
  std::vector<std::string> values(const std::string& name) const;

 private:
  std::vector<std::string> positional_;
  std::set<std::string> flags_seen_;
  std::map<std::string, std::string> values_;
  std::map<std::string, std::vector<std::string>> multi_values_;
};

}  // namespace gondola::cli

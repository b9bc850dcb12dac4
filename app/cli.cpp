#include "app/cli.hpp"

#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <sstream>
#include <system_error>
#include <unistd.h>

namespace gondola::cli {

namespace {

std::string range_text(double lo, double hi) {
  std::ostringstream m;
  m << lo << ".." << hi;
  return m.str();
}

}  // namespace

bool parse_finite(const std::string& text, double& x) {
  // Decimal only: strtod would also take " 5" and 0x10 (16), which no operator means.
  if (text.empty() || text.find_first_of("xX \t\n") != std::string::npos) return false;
  char* end = nullptr;
  x = std::strtod(text.c_str(), &end);
  return *end == '\0' && std::isfinite(x);
}

double number_in_range(const std::string& option, const std::string& text, double lo, double hi) {
  double x = 0.0;
  if (!parse_finite(text, x)) throw UsageError(option + " " + text + ": expected a finite number in " + range_text(lo, hi));
  if (x < lo || x > hi) throw UsageError(option + " " + text + ": expected a number in " + range_text(lo, hi));
  return x;
}

std::string make_output_dir(const std::string& option, const std::string& dir) {
  namespace fs = std::filesystem;
  if (dir.empty()) throw UsageError(option + " needs a directory name (it is created if missing)");
  std::error_code ec;
  fs::path outermost_new;
  for (fs::path p = fs::absolute(dir, ec).lexically_normal(); !p.empty() && !fs::exists(p, ec); p = p.parent_path()) {
    outermost_new = p;
    if (p == p.parent_path()) break;
  }
  fs::create_directories(dir, ec);
  if (ec) throw UsageError(option + " " + dir + ": cannot create the directory (" + ec.message() + ")");
  if (!std::filesystem::is_directory(dir, ec)) throw UsageError(option + " " + dir + ": exists and is not a directory");
  if (::access(dir.c_str(), W_OK | X_OK) != 0)
    throw UsageError(option + " " + dir + ": the directory is not writable; expected a directory you can write to");
  return outermost_new.string();
}

void remove_created_dir(const std::string& created) {
  namespace fs = std::filesystem;
  if (created.empty()) return;
  std::error_code ec;
  for (fs::recursive_directory_iterator it(created, ec), end; !ec && it != end; it.increment(ec))
    if (!it->is_directory(ec)) return;  // something was written there: keep it
  fs::remove_all(created, ec);
}

Args::Args(const std::vector<std::string>& argv, std::set<std::string> flags, std::set<std::string> options,
           std::map<std::string, std::size_t> multi_options) {
  for (std::size_t i = 0; i < argv.size(); ++i) {
    const std::string& a = argv[i];
    if (a.rfind("--", 0) != 0 || a == "--") {
      positional_.push_back(a);
      continue;
    }
    std::string key = a, value;
    bool inline_value = false;
    if (auto eq = a.find('='); eq != std::string::npos) {
      key = a.substr(0, eq);
      value = a.substr(eq + 1);
      inline_value = true;
    }
    if (flags.count(key)) {
      if (inline_value) throw UsageError(key + " takes no value");
      flags_seen_.insert(key);
    } else if (options.count(key)) {
      if (!inline_value) {
        if (i + 1 >= argv.size()) throw UsageError(key + " needs a value");
        value = argv[++i];
      }
      if (!values_.emplace(key, value).second)
        throw UsageError(key + " is given twice (" + values_[key] + " and " + value + "); give it once");
    } else if (auto m = multi_options.find(key); m != multi_options.end()) {
      if (inline_value) throw UsageError(key + " takes " + std::to_string(m->second) + " values, as separate words");
      std::vector<std::string> taken;
      for (std::size_t j = 0; j < m->second; ++j) {
        if (i + 1 >= argv.size() || argv[i + 1].rfind("--", 0) == 0)
          throw UsageError(key + " needs " + std::to_string(m->second) + " values");
        taken.push_back(argv[++i]);
      }
      if (!multi_values_.emplace(key, std::move(taken)).second) throw UsageError(key + " is given twice; give it once");
    } else {
      std::string known;
      for (const auto& f : flags) known += " " + f;
      for (const auto& o : options) known += " " + o + " V";
      for (const auto& [o, n] : multi_options) {
        known += " " + o;
        for (std::size_t j = 0; j < n; ++j) known += " V";
      }
      throw UsageError("unknown option " + key + "; this command takes:" + (known.empty() ? " no options" : known));
    }
  }
}

std::optional<std::string> Args::get(const std::string& name) const {
  auto it = values_.find(name);
  if (it == values_.end()) return std::nullopt;
  return it->second;
}

std::string Args::get_or(const std::string& name, const std::string& fallback) const {
  return get(name).value_or(fallback);
}

double Args::number(const std::string& name, double fallback) const {
  auto v = get(name);
  if (!v) return fallback;
  double x = 0.0;
  if (!parse_finite(*v, x)) throw UsageError(name + " " + *v + ": expected a finite number");
  return x;
}

double Args::number_in(const std::string& name, double fallback, double lo, double hi) const {
  auto v = get(name);
  return v ? number_in_range(name, *v, lo, hi) : fallback;
}

std::vector<std::string> Args::values(const std::string& name) const {
  auto it = multi_values_.find(name);
  return it == multi_values_.end() ? std::vector<std::string>{} : it->second;
}

long Args::integer(const std::string& name, long fallback) const {
  auto v = get(name);
  if (!v) return fallback;
  char* end = nullptr;
  errno = 0;
  const long x = std::strtol(v->c_str(), &end, 10);
  if (v->empty() || *end != '\0') throw UsageError(name + " " + *v + ": expected a whole number");
  if (errno == ERANGE) throw UsageError(name + " " + *v + ": too large a number");
  return x;
}

long Args::integer_in(const std::string& name, long fallback, long lo, long hi) const {
  if (!get(name)) return fallback;  // the caller's default, which may mean "none" (-1)
  const long x = integer(name, fallback);
  if (x < lo || x > hi)
    throw UsageError(name + " " + get_or(name, "") + ": expected a whole number in " + std::to_string(lo) + ".." +
                     std::to_string(hi));
  return x;
}

}  // namespace gondola::cli

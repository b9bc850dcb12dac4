#include "soak/watch.hpp"

#include <atomic>
#include <cstdio>
#include <map>
#include <mutex>
#include <stdexcept>
#include <thread>

#include <nlohmann/json.hpp>

#include "runtime/clock.hpp"
#include "runtime/dds/tools.hpp"
#include "runtime/process/runner.hpp"

namespace gondola::soak {
namespace {

const nlohmann::json* field(const nlohmann::json& j, const std::string& path) {
  const nlohmann::json* at = &j;
  std::size_t from = 0;
  while (true) {
    const std::size_t dot = path.find('.', from);
    const std::string part = path.substr(from, dot == std::string::npos ? std::string::npos : dot - from);
    if (!at->is_object() || !at->contains(part)) return nullptr;
    at = &(*at)[part];
    if (dot == std::string::npos) return at;
    from = dot + 1;
  }
}

class LineWriter {
 public:
  explicit LineWriter(const std::string& path) : file_(std::fopen(path.c_str(), "w")) {
    if (!file_) throw std::runtime_error("cannot write " + path);
  }
  ~LineWriter() { std::fclose(file_); }
  void write(const nlohmann::json& line) {
    const std::string text = line.dump();
    std::lock_guard<std::mutex> lock(mutex_);
    std::fprintf(file_, "%s\n", text.c_str());
    std::fflush(file_);  // the soak may read it while it is written, and a kill leaves it whole
    ++lines_;
  }
  long lines() const { return lines_; }

 private:
  std::FILE* file_;
  std::mutex mutex_;
  long lines_ = 0;
};

struct KeyState {
  nlohmann::json values;
  double last_s = 0, periodic_s = 0;
  bool stale = false;
};

void watch_topic(const WatchOptions& o, const WatchedTopic& w, LineWriter& out, int64_t end_ns) {
  const auto line = [&](double t, const std::string& key, const char* what) {
    return nlohmann::json{{"t", t}, {"topic", w.topic}, {"key", key}, {"what", what}};
  };
  std::unique_ptr<dds::TopicSubscription> sub;
  try {
    sub = std::make_unique<dds::TopicSubscription>(o.domain, w.topic, o.discovery_s);
  } catch (const dds::TopicNotFound&) {
    out.write(line(static_cast<double>(monotonic_ns()) * 1e-9, "", "missing"));
    return;
  }
  std::map<std::string, KeyState> keys;
  dds::TopicSample s;
  while (!process::stop_requested() && monotonic_ns() < end_ns) {
    const bool got = sub->next(s, 0.02);
    const double now_s = static_cast<double>(monotonic_ns()) * 1e-9;
    if (got) {
      const nlohmann::json j = nlohmann::json::parse(s.json, nullptr, false);
      if (j.is_discarded()) continue;
      std::string key;
      for (const auto& k : w.key_fields)
        if (const auto* v = field(j, k)) {
          if (!key.empty()) key += '/';
          key += v->is_string() ? v->get<std::string>() : v->dump();
        }
      nlohmann::json values = nlohmann::json::object();
      for (const auto& f : w.fields)
        if (const auto* v = field(j, f)) values[f] = *v;
      const double t = static_cast<double>(s.arrival_ns) * 1e-9;
      auto [it, first] = keys.try_emplace(key);
      KeyState& k = it->second;
      if (k.stale) {
        out.write(line(t, key, "fresh"));
        k.stale = false;
      }
      k.last_s = t;
      bool log = false;
      const char* what = "change";
      if (w.every_sample) {
        const auto* sev = w.min_severity_field.empty() ? nullptr : field(j, w.min_severity_field);
        log = !sev || (sev->is_number() && sev->get<int>() >= 2);
        what = "sample";
      } else if (w.on_change && (first || values != k.values)) {
        log = true;
      } else if (w.every_s > 0 && (first || t - k.periodic_s >= w.every_s)) {
        log = true;
        what = "periodic";
      }
      if (log) {
        auto l = line(t, key, what);
        l["values"] = values;
        out.write(l);
        k.periodic_s = t;
      }
      k.values = std::move(values);
    }
    if (w.stale_after_s > 0)
      for (auto& [key, k] : keys)
        if (!k.stale && now_s - k.last_s > w.stale_after_s) {
          k.stale = true;
          out.write(line(now_s, key, "stale"));
        }
  }
}

}  // namespace

long run_watch(const WatchOptions& o) {
  LineWriter out(o.out_file);
  process::install_stop_handlers();
  const int64_t end_ns = monotonic_ns() + static_cast<int64_t>(o.duration_s * 1e9);
  std::vector<std::thread> threads;
  for (const WatchedTopic& w : o.topics) threads.emplace_back([&, w] { watch_topic(o, w, out, end_ns); });
  for (auto& t : threads) t.join();
  return out.lines();
}

}  // namespace gondola::soak

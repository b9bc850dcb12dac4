#include "soak/analysis.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numbers>
#include <set>

#include "soak/signals.hpp"

namespace gondola::soak {

double scan_period_s(const closed_loop::Scenario& scenario) {
  for (auto it = scenario.commands.rbegin(); it != scenario.commands.rend(); ++it) {
    const auto& c = it->command;
    if (c.mode() == 2 && c.accel_dps2() > 0 && c.amplitude_deg() > 0)
      return 2 * std::numbers::pi * std::sqrt(c.amplitude_deg() / c.accel_dps2());
  }
  return 60;
}

std::vector<ScoreSum> score_sums(const nlohmann::json& watch_lines, double t0) {
  std::vector<ScoreSum> out;
  double base_n = 0, base_ss = 0, last_n = 0, last_ss = 0;
  for (const auto& l : watch_lines) {
    if (l.value("topic", "") != kScoreTopic || !l.contains("values") || !l["values"].contains("scored_frames")) continue;
    const auto& v = l["values"];
    const double n = v["scored_frames"].get<double>();
    const double rms = v.value("rate_err_rms_dps", 0.0);
    const double ss = std::isfinite(rms) ? rms * rms * n : 0;
    if (n < last_n) {
      base_n += last_n;
      base_ss += last_ss;
    }
    last_n = n;
    last_ss = ss;
    out.push_back({l["t"].get<double>() - t0, base_n + n, base_ss + ss});
  }
  return out;
}

double window_rms(const std::vector<ScoreSum>& sums, std::size_t k) {
  std::size_t j = k;
  while (j > 0 && sums[j - 1].t_s >= sums[k].t_s - kRateWindowS) --j;
  const double n = sums[k].frames - sums[j].frames;
  if (n < 240) return NAN;
  return std::sqrt(std::max(0.0, sums[k].sum_sq - sums[j].sum_sq) / n);
}

namespace {

using json = nlohmann::json;

struct Line {
  double t;  // from the soak's start
  int side;
  std::string topic, key, what;
  json values;
};

class Timeline {
 public:
  explicit Timeline(const SoakInputs& in) {
    for (int side = 0; side < 2; ++side)
      for (const json& j : in.watch[side])
        lines_.push_back({j.value("t", 0.0) - in.t0, side, j.value("topic", ""), j.value("key", ""), j.value("what", ""),
                          j.value("values", json::object())});
    std::stable_sort(lines_.begin(), lines_.end(), [](const Line& a, const Line& b) { return a.t < b.t; });
  }
  // Lines of `topic` (and `key`, if not null) seen on `side`, in time order.
  std::vector<const Line*> of(const std::string& topic, int side, const char* key = nullptr) const {
    std::vector<const Line*> out;
    for (const Line& l : lines_)
      if (l.side == side && l.topic == topic && (!key || l.key == key)) out.push_back(&l);
    return out;
  }

 private:
  std::vector<Line> lines_;
};

bool in_values(const json& v, const std::vector<int>& values) {
  return v.is_number() && std::find(values.begin(), values.end(), v.get<int>()) != values.end();
}

struct Context {
  const SoakInputs& in;
  Timeline timeline;
  std::map<std::string, std::string> process_of;  // component -> process
  int scan_mode = 2;

  int side_of(const std::string& process) const {
    auto it = in.side_of_process.find(process);
    return it == in.side_of_process.end() ? 1 : it->second;
  }
  int side_of_component(const std::string& c) const {
    auto it = process_of.find(c);
    return it == process_of.end() ? 1 : side_of(it->second);
  }

  // Is the deployment back to scanning at t: every process's heartbeat fresh on its own side with
  // nothing in safe or fault, no safe signal showing, the mode status fresh and in the scan?
  struct State {
    std::map<std::string, bool> heartbeat_fresh;
    std::map<std::string, bool> held;  // components_safe or components_fault > 0
    std::map<std::string, json> signal;
    bool mode_fresh = false;
    int mode = -1;
  };
  bool nominal(const State& s) const {
    for (const auto& p : in.spec->processes) {
      auto f = s.heartbeat_fresh.find(p.name);
      if (f == s.heartbeat_fresh.end() || !f->second) return false;
      auto h = s.held.find(p.name);
      if (h != s.held.end() && h->second) return false;
    }
    for (const SafeSignal& sig : safe_signals()) {
      auto v = s.signal.find(sig.topic);
      if (v != s.signal.end() && in_values(v->second, sig.safe_values)) return false;
    }
    return s.mode_fresh && s.mode == scan_mode;
  }

  // The first time at or after `from` at which the deployment is nominal (before `until`), or NaN.
  double recovered_at(double from, double until) const {
    std::vector<const Line*> lines;
    for (const auto& p : in.spec->processes)
      for (const Line* l : timeline.of(kHeartbeatTopic, side_of(p.name), p.name.c_str())) lines.push_back(l);
    for (const SafeSignal& sig : safe_signals())
      for (const Line* l : timeline.of(sig.topic, side_of_component(sig.component))) lines.push_back(l);
    const std::string modes_process = process_of.count(kModes) ? process_of.at(kModes) : "";
    for (const Line* l : timeline.of(kModeStatusTopic, side_of(modes_process))) lines.push_back(l);
    std::stable_sort(lines.begin(), lines.end(), [](const Line* a, const Line* b) { return a->t < b->t; });
    State s;
    bool checked_at_from = false;
    for (const Line* l : lines) {
      if (l->t > until) break;
      if (!checked_at_from && l->t > from) {  // the state as it stood when the fault ended
        checked_at_from = true;
        if (nominal(s)) return from;
      }
      if (l->topic == kHeartbeatTopic) {
        s.heartbeat_fresh[l->key] = l->what != "stale";
        if (l->values.contains("components_safe"))
          s.held[l->key] = l->values.value("components_safe", 0) + l->values.value("components_fault", 0) > 0;
      } else if (l->topic == kModeStatusTopic) {
        s.mode_fresh = l->what != "stale";
        if (l->values.contains("mode")) s.mode = l->values["mode"].get<int>();
      } else {
        for (const SafeSignal& sig : safe_signals())
          if (sig.topic == l->topic && l->values.contains(sig.field)) s.signal[sig.topic] = l->values[sig.field];
      }
      if (l->t >= from && nominal(s)) return l->t;
    }
    return !checked_at_from && nominal(s) ? from : NAN;
  }
};

std::string fmt(const char* f, double x) {
  char b[64];
  std::snprintf(b, sizeof b, f, x);
  return b;
}

}  // namespace

json analyse(const SoakInputs& in) {
  Context cx{in, Timeline(in), {}};
  for (const auto& p : in.spec->processes)
    for (const auto& t : p.tasks)
      for (const auto& c : t.components) cx.process_of[c.name] = p.name;
  const auto sums = score_sums(in.watch[cx.side_of_component(kScorer)], in.t0);
  const double bar_within_s = 2 * in.scan_period_s;

  json faults = json::array();
  std::vector<std::pair<double, double>> windows = {{-1e9, kStartupS}};
  std::map<std::string, int> kills;
  std::vector<double> recovered;  // per fault, when it was back to the scan (NaN: not before the next)
  double worst_safe = 0, worst_recovery = 0;
  std::vector<std::string> failures;
  for (std::size_t i = 0; i < in.faults.size(); ++i) {
    const json& rec = in.faults[i];
    json f = rec;
    const double ti = rec.value("injected_s", 0.0);
    const double te = rec.value("ended_s", ti);
    const double next = i + 1 < in.faults.size() ? in.faults[i + 1].value("injected_s", in.duration_s) : in.duration_s;
    const std::string kind = rec.value("kind", "");
    const std::string victim = rec.value("process", "");
    if (kind == "kill") ++kills[victim];
    if (rec.contains("error")) failures.push_back(rec["fault"].get<std::string>() + ": " + rec["error"].get<std::string>());

    // Each safe state this fault must trigger: its cause's process killed, stopped or cut off.
    json safe = json::array();
    for (const SafeSignal& sig : safe_signals()) {
      const std::string cause = cx.process_of.count(sig.triggered_by) ? cx.process_of.at(sig.triggered_by) : "";
      const std::string writer = cx.process_of.count(sig.component) ? cx.process_of.at(sig.component) : "";
      const bool triggered = ((kind == "kill" || kind == "stop") && victim == cause && victim != writer) ||
                             (kind == "link_down" && cx.side_of(cause) != cx.side_of(writer));
      if (!triggered) continue;
      double at = NAN;
      for (const Line* l : cx.timeline.of(sig.topic, cx.side_of(writer)))
        if (l->t >= ti && l->t < next && l->values.contains(sig.field) && in_values(l->values[sig.field], sig.safe_values)) {
          at = l->t;
          break;
        }
      json s = {{"signal", sig.name}};
      if (std::isfinite(at)) {
        s["after_s"] = at - ti;
        worst_safe = std::max(worst_safe, at - ti);
        if (at - ti > kSafeWithinS)
          failures.push_back(rec["fault"].get<std::string>() + ": " + sig.name + " after " + fmt("%.3f s", at - ti));
      } else {
        s["after_s"] = nullptr;
        failures.push_back(rec["fault"].get<std::string>() + ": " + sig.name + " never seen");
      }
      safe.push_back(s);
    }
    f["safe_states"] = safe;

    // Each side's view of a process lost: its heartbeats stopped.
    json lost = json::object();
    std::vector<std::string> gone;
    if (kind == "kill" || kind == "stop") gone.push_back(victim);
    if (kind == "link_down")
      for (const auto& p : in.spec->processes) gone.push_back(p.name);
    for (const std::string& p : gone)
      for (int side = 0; side < 2; ++side) {
        if (kind == "link_down" && cx.side_of(p) == side) continue;  // a side still sees its own
        double at = NAN;
        for (const Line* l : cx.timeline.of(kHeartbeatTopic, side, p.c_str()))
          if (l->t >= ti && l->t < next && l->what == "stale") {
            at = l->t;
            break;
          }
        lost[p + " seen lost from side " + std::to_string(side)] = std::isfinite(at) ? json(at - ti) : json(nullptr);
      }
    f["lost_detected_after_s"] = lost;

    const double rec_at = cx.recovered_at(te, next);
    f["recovered_after_s"] = std::isfinite(rec_at) ? json(rec_at - te) : json(nullptr);
    if (std::isfinite(rec_at)) {
      worst_recovery = std::max(worst_recovery, rec_at - te);
    } else {
      failures.push_back(rec["fault"].get<std::string>() + ": not back to the scan before the next fault");
    }
    windows.push_back({ti - 0.5, (std::isfinite(rec_at) ? rec_at : next) + kWindowAfterS});

    recovered.push_back(rec_at);
    if (kind == "rogue" && rec.contains("rogue") && rec["rogue"].value("bad_accepted", 0) > 0)
      failures.push_back(rec["fault"].get<std::string>() + ": a malformed command was accepted");
    faults.push_back(f);
  }

  // The az rate error over the scanning frames of the last kRateWindowS, back under the bar within
  // two scan periods of each recovery; windows that overlap another fault's are not counted.
  // Only the windows of faults that cut the loop (those that must trigger a safe state) are left
  // out: a fault the loop should not notice (a rogue ground, a lost console, some packet loss)
  // counts against the error of the fault before it.
  const auto overlaps_other = [&](double a, double b, std::size_t own) {
    for (std::size_t w = 1; w < windows.size(); ++w)
      if (w != own + 1 && !faults[w - 1]["safe_states"].empty() && a <= windows[w].second && b >= windows[w].first)
        return true;
    return false;
  };
  for (std::size_t i = 0; i < faults.size(); ++i) {
    json& f = faults[i];
    const double rec_at = recovered[i];
    const std::string label = f["fault"].get<std::string>();
    // ... and before the next fault that cuts the loop: what it does is its own.
    double next_cut = in.duration_s;
    for (std::size_t j = i + 1; j < faults.size(); ++j)
      if (!faults[j]["safe_states"].empty()) {
        next_cut = faults[j].value("injected_s", in.duration_s) - 0.5;
        break;
      }
    double under_at = NAN, under_rms = NAN;
    if (std::isfinite(rec_at))
      for (std::size_t k = 0; k < sums.size(); ++k) {
        const double t = sums[k].t_s;
        if (t < rec_at + kRateWindowS) continue;
        if (t > rec_at + bar_within_s || t > next_cut) break;
        if (overlaps_other(t - kRateWindowS, t, i)) continue;
        const double rms = window_rms(sums, k);
        if (rms < kRateBarDps) {  // false for NaN: too few frames
          under_at = t;
          under_rms = rms;
          break;
        }
      }
    if (std::isfinite(under_at)) {
      f["rate_error_under_bar_after_s"] = under_at - rec_at;
      f["rate_error_window_rms_dps"] = under_rms;
    } else {
      f["rate_error_under_bar_after_s"] = nullptr;
      if (std::isfinite(rec_at))
        failures.push_back(label + ": az rate error not back under " + fmt("%.3f", kRateBarDps) +
                           " deg/s RMS (scanning frames of " + fmt("%.0f s", kRateWindowS) + ") within " +
                           fmt("%.0f s", bar_within_s) + " of its recovery and before the next fault that cuts the loop");
    }
  }
  windows.push_back({in.duration_s - 1, 1e9});  // the end: the launchers stop their processes one host after another
  const auto outside = [&](double t) {
    for (const auto& [a, b] : windows)
      if (t >= a && t <= b) return false;
    return true;
  };

  // Reliable samples lost, from the link counts (once a second, so a loss shows within 1.5 s).
  json lost_outside = json::array();
  uint64_t lost_outside_n = 0, lost_inside_n = 0;
  for (int side = 0; side < 2; ++side) {
    std::map<std::string, double> last;
    for (const Line* l : cx.timeline.of(kLinksTopic, side)) {
      const std::string process = l->key.substr(0, l->key.find('/'));
      if (cx.side_of(process) != side || !l->values.value("reliable", false)) continue;
      if (!l->key.ends_with("/1")) continue;  // inbound only
      const double lost = l->values.value("lost", 0.0);
      double& prev = last[l->key];
      const double delta = lost >= prev ? lost - prev : lost;
      prev = lost;
      if (delta <= 0) continue;
      if (outside(l->t) && outside(l->t - 1.5)) {
        lost_outside_n += static_cast<uint64_t>(delta);
        lost_outside.push_back({{"t_s", l->t}, {"link", l->key}, {"lost", delta}});
      } else {
        lost_inside_n += static_cast<uint64_t>(delta);
      }
    }
  }
  if (lost_outside_n > 0) failures.push_back(std::to_string(lost_outside_n) + " reliable samples lost outside the faults' windows");

  // Warnings and fatal events outside the windows.
  json unexpected = json::array(), during_host_stalls = json::array();
  std::size_t events_inside = 0;
  for (int side = 0; side < 2; ++side)
    for (const Line* l : cx.timeline.of(kEventsTopic, side)) {
      if (cx.side_of_component(l->key) != side) continue;
      if (outside(l->t)) {
        json e = l->values;
        e["t_s"] = l->t;
        e["component"] = l->key;
        // The machine stalled every process at that moment (the probe beside them saw it): the
        // host's doing, reported apart with the stall, not the software's.
        const json* stall = nullptr;
        for (const auto& h : in.host_stalls)
          if (l->t >= h["from_s"].get<double>() - kHostStallBeforeS && l->t <= h["to_s"].get<double>() + kHostStallAfterS)
            stall = &h;
        if (stall) {
          e["host_stall"] = *stall;
          during_host_stalls.push_back(e);
        } else {
          unexpected.push_back(e);
        }
      } else {
        ++events_inside;
      }
    }
  if (!unexpected.empty()) failures.push_back(std::to_string(unexpected.size()) + " warning or fatal events outside the faults' windows");

  // Exits: each process may end only when a kill fault killed it, or at the end.
  json processes = json::object();
  for (const auto& [host, launch] : in.launches) {
    if (!launch.is_object()) {
      failures.push_back("no launcher report from host " + host);
      continue;
    }
    for (const auto& [name, p] : launch["processes"].items()) {
      int died = 0;
      for (const auto& e : p["exits"]) died += e.value("stopped", false) ? 0 : 1;
      const int killed = kills.count(name) ? kills[name] : 0;
      processes[name] = {{"host", host}, {"restarts", p.value("restarts", 0)}, {"ended_unstopped", died}, {"killed_by_soak", killed},
                         {"exits", p["exits"]}};
      if (died != killed)
        failures.push_back(name + " ended " + std::to_string(died) + " times, the soak killed it " + std::to_string(killed) + " times");
    }
  }

  // Memory: each incarnation (pid) that lived 2 minutes, from 30 s after its start to its end.
  json memory = json::array();
  double worst_growth = 0;
  std::map<long, std::vector<std::pair<double, double>>> by_pid;
  std::map<long, std::string> name_of_pid;
  for (const auto& s : in.rss) {
    by_pid[s["pid"].get<long>()].push_back({s["t_s"].get<double>(), s["rss_kib"].get<double>()});
    name_of_pid[s["pid"].get<long>()] = s["process"].get<std::string>();
  }
  for (const auto& [pid, samples] : by_pid) {
    const double start = samples.front().first, end = samples.back().first;
    if (end - start < 120) continue;
    double base = 0;
    for (const auto& [t, kib] : samples)
      if (t >= start + 30) {
        base = kib;
        break;
      }
    const double growth = base > 0 ? (samples.back().second - base) / base : 0;
    worst_growth = std::max(worst_growth, growth);
    memory.push_back({{"process", name_of_pid[pid]}, {"pid", pid}, {"from_s", start + 30}, {"to_s", end},
                      {"rss_kib_start", base}, {"rss_kib_end", samples.back().second}, {"growth", growth}});
    if (growth >= kRssGrowthMax)
      failures.push_back(name_of_pid[pid] + " grew " + fmt("%.1f %%", growth * 100) + " in resident memory");
  }

  std::map<std::string, int> per_kind;
  for (const auto& f : in.faults) ++per_kind[f.value("kind", "")];
  json report = {{"faults", faults},
                 {"faults_per_kind", per_kind},
                 {"worst_time_to_safe_s", worst_safe},
                 {"worst_time_to_recovery_s", worst_recovery},
                 {"reliable_lost_outside_windows", lost_outside_n},
                 {"reliable_lost_inside_windows", lost_inside_n},
                 {"reliable_losses_outside", lost_outside},
                 {"unexpected_events", unexpected},
                 {"host_stalls", in.host_stalls},
                 {"events_during_host_stalls", during_host_stalls},
                 {"events_inside_windows", events_inside},
                 {"processes", processes},
                 {"memory", memory},
                 {"worst_rss_growth", worst_growth},
                 {"scan_period_s", in.scan_period_s},
                 {"gates", {{"safe_within_s", kSafeWithinS}, {"rate_bar_dps", kRateBarDps},
                            {"rate_back_within_s", bar_within_s}, {"rss_growth_max", kRssGrowthMax}}},
                 {"failures", failures},
                 {"passed", failures.empty()}};
  if (!sums.empty() && sums.back().frames > 0)
    report["rate_err_rms_dps_whole_run"] = std::sqrt(sums.back().sum_sq / sums.back().frames);
  return report;
}

std::string summary_text(const json& r) {
  std::string out;
  char line[512];
  std::snprintf(line, sizeof line, "%-26s %8s %10s %-26s %10s %12s\n", "fault", "at s", "safe in s", "seen lost (s, per side)",
                "recover s", "under bar s");
  out += line;
  for (const auto& f : r["faults"]) {
    double worst = -1;
    bool missing = false;
    for (const auto& s : f["safe_states"]) {
      if (s["after_s"].is_null()) missing = true; else worst = std::max(worst, s["after_s"].get<double>());
    }
    std::string safe = missing ? "never" : worst < 0 ? "-" : fmt("%.3f", worst);
    std::string lost;
    for (const auto& [k, v] : f["lost_detected_after_s"].items()) {
      if (!lost.empty()) lost += ' ';
      lost += v.is_null() ? std::string("never") : fmt("%.2f", v.get<double>());
    }
    if (lost.empty()) lost = "-";
    const auto num = [](const json& v, const char* f) { return v.is_null() ? std::string("never") : fmt(f, v.get<double>()); };
    std::snprintf(line, sizeof line, "%-26s %8.1f %10s %-26s %10s %12s\n", f["fault"].get<std::string>().c_str(),
                  f["injected_s"].get<double>(), safe.c_str(), lost.substr(0, 26).c_str(),
                  num(f["recovered_after_s"], "%.2f").c_str(), num(f["rate_error_under_bar_after_s"], "%.1f").c_str());
    out += line;
  }
  std::snprintf(line, sizeof line,
                "worst time to safe %.3f s, worst recovery %.2f s, reliable lost outside windows %llu (inside %llu), "
                "unexpected events %zu, worst RSS growth %.2f %%\n",
                r["worst_time_to_safe_s"].get<double>(), r["worst_time_to_recovery_s"].get<double>(),
                r["reliable_lost_outside_windows"].get<unsigned long long>(),
                r["reliable_lost_inside_windows"].get<unsigned long long>(), r["unexpected_events"].size(),
                r["worst_rss_growth"].get<double>() * 100);
  out += line;
  if (r.contains("host_stalls")) {
    double longest_ms = 0;
    for (const auto& h : r["host_stalls"]) longest_ms = std::max(longest_ms, h["ms"].get<double>());
    std::snprintf(line, sizeof line,
                  "host stalls seen beside the processes %zu (longest %.0f ms); events during them %zu (the host's, "
                  "not counted above)\n",
                  r["host_stalls"].size(), longest_ms, r.value("events_during_host_stalls", json::array()).size());
    out += line;
  }
  for (const auto& f : r["failures"]) out += "FAILED: " + f.get<std::string>() + "\n";
  out += r["passed"].get<bool>() ? "soak: every gate held\n" : "soak: a gate failed\n";
  return out;
}

}  // namespace gondola::soak

#include "soak/figure.hpp"

#include <cmath>
#include <limits>

#include "report/plot.hpp"
#include "soak/signals.hpp"

namespace gondola::soak {

void write_soak_figure(const SoakInputs& in, const nlohmann::json& report, const std::string& path) {
  const auto side_of_component = [&](const std::string& component) {
    for (const auto& p : in.spec->processes)
      for (const auto& t : p.tasks)
        for (const auto& c : t.components)
          if (c.name == component) return in.side_of_process.count(p.name) ? in.side_of_process.at(p.name) : 1;
    return 1;
  };
  constexpr double nan = std::numeric_limits<double>::quiet_NaN();
  // The score, once a second: rates, and the windowed RMS from its cumulative sums.
  const nlohmann::json& score_side = in.watch[side_of_component(kScorer)];
  std::vector<double> t, requested, measured, rms;
  for (const auto& l : score_side) {
    if (l.value("topic", "") != kScoreTopic || !l.contains("values") || !l["values"].contains("scored_frames")) continue;
    t.push_back(l["t"].get<double>() - in.t0);
    requested.push_back(l["values"].value("rate_request_dps", nan));
    measured.push_back(l["values"].value("rate_measured_dps", nan));
  }
  const auto sums = score_sums(score_side, in.t0);
  for (std::size_t k = 0; k < sums.size(); ++k) rms.push_back(window_rms(sums, k));
  plot::Figure fig(3, 1, "Soak: " + std::to_string(report["faults"].size()) + " faults, " +
                             (report.value("passed", false) ? "every gate held" : "a gate failed"),
                   1400, 1100);
  auto& rates = fig.axes(0);
  rates.title = "az rate (scorer, 1 Hz)";
  rates.ylabel = "deg/s";
  rates.line("requested", t, requested);
  rates.line("measured (gyro)", t, measured);
  auto& err = fig.axes(1);
  err.title = "az rate error, RMS over the scanning frames of the last 10 s";
  err.ylabel = "deg/s";
  err.log_y = true;
  err.line("RMS 10 s", t, rms).color = plot::Color::red();
  err.hline(kRateBarDps, "bar 0.02");
  auto& safe = fig.axes(2);
  safe.title = "safe states shown (each on its own level)";
  safe.xlabel = "time from the soak's start [s]";
  safe.ylim = std::make_pair(-0.5, static_cast<double>(safe_signals().size()) * 1.5);
  int level = 0;
  for (const SafeSignal& sig : safe_signals()) {
    std::vector<double> x, y;
    const double base = 1.5 * level++;
    for (const auto& l : in.watch[side_of_component(sig.component)]) {
      if (l.value("topic", "") != sig.topic || !l.contains("values") || !l["values"].contains(sig.field)) continue;
      const auto& v = l["values"][sig.field];
      const bool is_safe = v.is_number() && std::find(sig.safe_values.begin(), sig.safe_values.end(), v.get<int>()) != sig.safe_values.end();
      x.push_back(l["t"].get<double>() - in.t0);
      y.push_back(base + (is_safe ? 1.0 : 0.0));
    }
    if (!x.empty()) {
      x.push_back(in.duration_s);
      y.push_back(y.back());
    }
    safe.steps(sig.name, x, y);
  }
  for (const auto& f : report["faults"]) {
    const double at = f.value("injected_s", 0.0);
    for (auto* a : {&rates, &err, &safe}) a->vline(at, a == &rates ? f.value("fault", "") : "", plot::Color::hex(0x888888));
  }
  fig.save_png(path);
}

}  // namespace gondola::soak

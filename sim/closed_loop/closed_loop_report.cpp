#include "sim/closed_loop/closed_loop_report.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <limits>
#include <numbers>

#include "sim/closed_loop/science_report.hpp"
#include "components/pivot/drive_scaling.hpp"
#include "components/pivot/e5.hpp"
#include "report/plot.hpp"
#include "sim/closed_loop/closed_loop_scorer.hpp"
#include "sim/closed_loop/oscillation_fit.hpp"

namespace gondola::closed_loop {

namespace {

using closed_loop::ClosedLoopScorer;
using closed_loop::TraceFrame;
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr double kInf = std::numeric_limits<double>::infinity();

double median(std::vector<double> v) {
  if (v.empty()) return kNaN;
  std::sort(v.begin(), v.end());
  const std::size_t m = v.size() / 2;
  return v.size() % 2 ? v[m] : 0.5 * (v[m - 1] + v[m]);
}

nlohmann::json number_or_null(double x) { return std::isfinite(x) ? nlohmann::json(x) : nlohmann::json(nullptr); }

// The first component of this process whose deployment type is `type`.
const Component* first_of_type(const Assembly& a, const std::string& type) {
  for (const Component* c : a.components())
    if (const ComponentSpec* cs = a.spec().find_component(c->name()); cs && cs->type == type) return c;
  return nullptr;
}

// The scan period from the times of direction changes (after the scorer's warm-up).
double scan_period_s(const std::vector<double>& half_scan_times) {
  if (half_scan_times.size() < 4) return kNaN;
  std::vector<double> d;
  for (std::size_t i = 2; i < half_scan_times.size(); ++i) d.push_back(half_scan_times[i] - half_scan_times[i - 1]);
  return 2.0 * median(d);
}

nlohmann::json stop_oscillation(const Assembly& a, const ClosedLoopScorer& scorer) {
  nlohmann::json j;
  // E5 with this run's own k, I_RW and gains.
  const Component* pivot = first_of_type(a, "PivotLoop");
  const Component* plant = first_of_type(a, "GondolaPlant");
  if (pivot && plant) {
    pivot::DacScale dac{pivot->parameters().get("dac_full_scale_counts"), pivot->parameters().get("dac_full_scale_v")};
    pivot::E5Scalings sc{pivot::pivot_dps_per_count(dac, plant->parameters().get("pivot_rpm_per_volt")),
                         pivot::torque_nm_per_count(dac, plant->parameters().get("rw_amps_per_volt"),
                                                    plant->parameters().get("rw_kt_nm_per_a"))};
    try {
      const auto p = pivot::predict_stop_oscillation(pivot->parameters().get("g_1"), pivot->parameters().get("g_2"),
                                                     plant->parameters().get("train_stiffness_nm_per_deg"),
                                                     plant->parameters().get("rw_inertia_kgm2"), sc);
      j["predicted_period_s"] = number_or_null(p.period_s);
      j["predicted_damping"] = p.damping;
    } catch (const std::exception& e) {
      j["prediction_error"] = e.what();
    }
  }
  // E5 assumes the gondola held still and the wheel unsaturated. After the stop command the wheel
  // first takes the gondola's momentum at full torque (straight ramps); the fit starts at the
  // first extremum of the wheel speed once the gondola has stayed below 0.1 deg/s for 5 s, and
  // runs over a few predicted periods, before friction and gyro noise dominate the residual.
  const auto& t_all = scorer.stop_t_s();
  const auto& w_all = scorer.stop_rw_speed_dps();
  const auto& rate_all = scorer.stop_gondola_rate_dps();
  std::size_t from = t_all.size();
  for (std::size_t i = 0, still_since = 0; i < t_all.size(); ++i) {
    if (std::abs(rate_all[i]) >= 0.1) still_since = i + 1;
    if (still_since < t_all.size() && t_all[i] - t_all[still_since] >= 5.0) {
      from = still_since;
      break;
    }
  }
  while (from + 1 < t_all.size() && (w_all[from + 1] - w_all[from]) * (w_all[from] - (from ? w_all[from - 1] : w_all[from])) > 0)
    ++from;  // on to the next extremum
  const double window_s = j.contains("predicted_period_s") && j["predicted_period_s"].is_number()
                              ? 4.0 * j["predicted_period_s"].get<double>()
                              : 300.0;
  std::vector<double> t, w;
  for (std::size_t i = from; i < t_all.size() && t_all[i] - t_all[from] <= window_s; ++i) {
    t.push_back(t_all[i]);
    w.push_back(w_all[i]);
  }
  j["samples"] = t.size();
  j["fit_window_s"] = t.empty() ? 0.0 : t.back() - t.front();
  if (!t.empty()) {
    if (auto fit = closed_loop::fit_damped_oscillation(t, w)) {
      j["measured_period_s"] = fit->period_s;
      j["measured_damping"] = fit->damping;
      j["fit_offset_dps"] = fit->offset;
      j["fit_rms_residual_dps"] = fit->rms_residual;
      j["zero_crossings"] = fit->zero_crossings;
    } else {
      j["measured_period_s"] = nullptr;
      j["measured_damping"] = nullptr;
      j["fit_error"] = "no oscillation in the RW speed after stop (fewer than 2 zero crossings)";
    }
    if (j.contains("predicted_period_s") && j["measured_period_s"].is_number() && j["predicted_period_s"].is_number()) {
      j["period_error_fraction"] = j["measured_period_s"].get<double>() / j["predicted_period_s"].get<double>() - 1.0;
      j["damping_error_fraction"] = j["measured_damping"].get<double>() / j["predicted_damping"].get<double>() - 1.0;
    }
  }
  return j;
}

nlohmann::json elevation(const ClosedLoopScorer& scorer) {
  nlohmann::json j;
  double settled_max = 0, slew_sum = 0, settle_time_max = 0;
  int slews = 0, arrived = 0;
  bool unfinished = false;
  nlohmann::json steps = nlohmann::json::array();
  const auto& all = scorer.el_steps();
  for (std::size_t i = 0; i < all.size(); ++i) {
    const auto& s = all[i];
    // A last step still moving when the run ended has no settled error yet; any other step
    // that never arrived counts with the error it was left at.
    if (i + 1 == all.size() && !std::isfinite(s.arrived_s)) {
      unfinished = true;
    } else {
      settled_max = std::max(settled_max, s.settled_err_deg);
      settle_time_max = std::max(settle_time_max, std::isfinite(s.settle_time_s) ? s.settle_time_s : kInf);
    }
    if (std::isfinite(s.slew_rate_dps) && std::abs(s.to_deg - s.from_deg) >= 5.0) {
      slew_sum += s.slew_rate_dps;
      ++slews;
    }
    if (std::isfinite(s.arrived_s)) ++arrived;
    steps.push_back({{"t_s", s.t_s}, {"from_deg", s.from_deg}, {"to_deg", s.to_deg},
                     {"arrived_after_s", number_or_null(s.arrived_s - s.t_s)},
                     {"settled_err_deg", s.settled_err_deg}, {"settle_time_s", number_or_null(s.settle_time_s)},
                     {"slew_rate_dps", number_or_null(s.slew_rate_dps)}});
  }
  j["steps"] = scorer.el_steps().size();
  j["steps_arrived"] = arrived;
  j["last_step_unfinished"] = unfinished;
  const bool any_finished = all.size() > (unfinished ? 1u : 0u);
  j["settled_err_max_deg"] = any_finished ? nlohmann::json(settled_max) : nlohmann::json(nullptr);
  // From the request to within 0.02 deg for good (null: a finished step never got there).
  j["settle_time_max_s"] = any_finished ? number_or_null(settle_time_max) : nlohmann::json(nullptr);
  // Slews of 5 deg or more, from first motion to within the tolerance: the drive's speed.
  j["slew_rate_avg_dps"] = slews ? nlohmann::json(slew_sum / slews) : nlohmann::json(nullptr);
  j["step_list"] = steps;
  return j;
}

template <class F>
std::vector<double> column(const std::vector<TraceFrame>& trace, F f) {
  std::vector<double> out;
  out.reserve(trace.size());
  for (const auto& fr : trace) out.push_back(f(fr));
  return out;
}

std::vector<std::string> draw_figures(const ClosedLoopScorer& scorer, const nlohmann::json& report,
                                      const std::string& dir) {
  namespace fs = std::filesystem;
  std::vector<std::string> written;
  const auto& tr = scorer.trace();
  if (tr.empty()) return written;
  const auto t = column(tr, [](const TraceFrame& f) { return f.t_s; });
  const auto req = column(tr, [](const TraceFrame& f) { return f.rate_request_dps; });
  const auto gyro = column(tr, [](const TraceFrame& f) { return f.rate_gyro_dps; });
  const auto err = column(tr, [](const TraceFrame& f) { return f.scored ? f.rate_gyro_dps - f.rate_request_dps : kNaN; });
  const auto err_true =
      column(tr, [](const TraceFrame& f) { return f.scored ? f.rate_true_dps - f.rate_request_dps : kNaN; });

  // 1. The paper's velocity figure: requested and measured az rate, the error below.
  {
    plot::Figure fig(2, 1, "Azimuth rate: requested vs measured (gyro, frame averages)", 1400, 800);
    auto& top = fig.axes(0);
    top.ylabel = "az rate [deg/s]";
    top.line("requested", t, req).color = plot::Color::blue();
    top.line("measured (gyro)", t, gyro).color = plot::Color::orange();
    auto& bottom = fig.axes(1);
    bottom.xlabel = "time [s]";
    bottom.ylabel = "error [deg/s]";
    bottom.title = "gyro - request while scanning (turn-arounds excluded)";
    bottom.line("gyro - request", t, err).color = plot::Color::red();
    bottom.line("true - request", t, err_true).color = plot::Color::black();
    bottom.hline(0.02, "+0.02", plot::Color::gray());
    bottom.hline(-0.02, "-0.02", plot::Color::gray());
    const std::string path = (fs::path(dir) / "az_rate.png").string();
    fig.save_png(path);
    written.push_back(path);
  }
  // 2. Requested rate against azimuth: the ellipse of the paper's profile figure, drawn around the
  //    scan's centre (the middle of the scanned range, found around the frames' circular mean), so
  //    that a scan across 0/360 stays in one piece.
  {
    double sum_cos = 0, sum_sin = 0;
    for (const auto& f : tr)
      if (f.mode == 2 || f.mode == 3) {
        sum_cos += std::cos(f.az_deg * std::numbers::pi / 180);
        sum_sin += std::sin(f.az_deg * std::numbers::pi / 180);
      }
    const double mean_deg = std::atan2(sum_sin, sum_cos) * 180 / std::numbers::pi;
    double lo = 0, hi = 0;
    for (const auto& f : tr)
      if (f.mode == 2 || f.mode == 3) {
        const double d = std::remainder(f.az_deg - mean_deg, 360.0);
        lo = std::min(lo, d);
        hi = std::max(hi, d);
      }
    const double centre_deg = std::fmod(mean_deg + 0.5 * (lo + hi) + 720, 360);
    plot::Figure fig(1, 1, "Azimuth rate against azimuth", 1000, 700);
    auto& ax = fig.axes(0);
    char xlabel[64];
    std::snprintf(xlabel, sizeof xlabel, "az - scan centre (%.1f deg) [deg]", centre_deg);
    ax.xlabel = xlabel;
    ax.ylabel = "az rate [deg/s]";
    std::vector<double> az, rq, ms;
    for (const auto& f : tr) {
      if (f.mode != 2 && f.mode != 3) continue;
      az.push_back(std::remainder(f.az_deg - centre_deg, 360.0));
      rq.push_back(f.rate_request_dps);
      ms.push_back(f.rate_gyro_dps);
    }
    ax.points("measured (gyro)", az, ms).color = plot::Color::hex(0xff7f0e, 0.4);
    ax.points("requested", az, rq).color = plot::Color::blue();
    const std::string path = (fs::path(dir) / "rate_vs_az.png").string();
    fig.save_png(path);
    written.push_back(path);
  }
  // 3. RW speed, and (in a run with a scan -> stop) its ring-down against E5.
  {
    const auto& st = scorer.stop_t_s();
    plot::Figure fig(st.empty() ? 1 : 2, 1, "Reaction-wheel speed", 1400, st.empty() ? 500 : 800);
    auto& all = fig.axes(0);
    all.ylabel = "RW speed [deg/s]";
    all.line("RW speed", t, column(tr, [](const TraceFrame& f) { return f.rw_speed_dps; }));
    if (st.empty()) {
      all.xlabel = "time [s]";
    } else {
      auto& stop = fig.axes(1);
      stop.xlabel = "time [s]";
      stop.ylabel = "RW speed [deg/s]";
      stop.title = "after scan -> stop (E5: damped oscillation)";
      stop.line("RW speed after stop", st, scorer.stop_rw_speed_dps());
      const auto& osc = report["rw"]["stop_oscillation"];
      if (osc.contains("predicted_period_s") && osc["predicted_period_s"].is_number())
        stop.annotate(st.front(), 0,
                      "E5 predicts T = " + std::to_string(osc["predicted_period_s"].get<double>()).substr(0, 6) +
                          " s, zeta = " + std::to_string(osc["predicted_damping"].get<double>()).substr(0, 5));
    }
    const std::string path = (fs::path(dir) / "rw_speed.png").string();
    fig.save_png(path);
    written.push_back(path);
  }
  // 4. Elevation: request and truth, and the error.
  {
    plot::Figure fig(2, 1, "Elevation", 1400, 800);
    auto& top = fig.axes(0);
    top.ylabel = "elevation [deg]";
    top.steps("requested", t, column(tr, [](const TraceFrame& f) { return f.el_request_deg; })).color =
        plot::Color::blue();
    top.line("true", t, column(tr, [](const TraceFrame& f) { return f.el_deg; })).color = plot::Color::orange();
    auto& bottom = fig.axes(1);
    bottom.xlabel = "time [s]";
    bottom.ylabel = "true - requested [deg]";
    bottom.line("error", t, column(tr, [](const TraceFrame& f) { return f.el_deg - f.el_request_deg; }));
    bottom.hline(0.02, "+0.02");
    bottom.hline(-0.02, "-0.02");
    bottom.ylim = std::pair{-0.1, 0.1};
    const std::string path = (fs::path(dir) / "elevation.png").string();
    fig.save_png(path);
    written.push_back(path);
  }
  // 5. The pointing solution against truth: its az error with its own 3-sigma, and the yaw gyro
  //    bias it estimates against the plant's (docs/pointing.md).
  if (std::any_of(tr.begin(), tr.end(), [](const TraceFrame& f) { return std::isfinite(f.pointing_az_err_arcmin); })) {
    plot::Figure fig(2, 1, "Pointing solution (gyros, star cameras, DGPS) against truth", 1400, 800);
    auto& top = fig.axes(0);
    top.ylabel = "az error [arcmin]";
    top.line("solution - truth", t, column(tr, [](const TraceFrame& f) { return f.pointing_az_err_arcmin; }))
        .color = plot::Color::red();
    top.line("+3 sigma (its own)", t, column(tr, [](const TraceFrame& f) { return 3 * f.pointing_az_sigma_arcmin; }))
        .color = plot::Color::gray();
    top.line("-3 sigma", t, column(tr, [](const TraceFrame& f) { return -3 * f.pointing_az_sigma_arcmin; }))
        .color = plot::Color::gray();
    top.hline(1.0, "1 arcmin", plot::Color::black());
    top.hline(-1.0, "", plot::Color::black());
    auto& bottom = fig.axes(1);
    bottom.xlabel = "time [s]";
    bottom.ylabel = "yaw gyro bias [deg/h]";
    bottom.line("estimated", t, column(tr, [](const TraceFrame& f) { return f.bias_estimate_dph; })).color =
        plot::Color::blue();
    bottom.line("true", t, column(tr, [](const TraceFrame& f) { return f.bias_true_dph; })).color =
        plot::Color::black();
    const std::string path = (fs::path(dir) / "pointing.png").string();
    fig.save_png(path);
    written.push_back(path);
  }
  return written;
}

}  // namespace

void add_closed_loop_report(const Assembly& assembly, nlohmann::json& report, const std::string& out_dir) {
  const ClosedLoopScorer* scorer = nullptr;
  for (const Component* c : assembly.components())
    if (auto* s = dynamic_cast<const ClosedLoopScorer*>(c)) scorer = s;
  if (!scorer) return;
  const nlohmann::json& m = report["components"][scorer->name()];
  auto metric = [&](const char* k) { return m.contains(k) ? m[k] : nlohmann::json(nullptr); };
  report["az"] = {{"rate_err_rms_dps", metric("rate_err_rms_dps")},
                  {"rate_err_rms_true_dps", metric("rate_err_rms_true_dps")},
                  {"gyro_noise_rms_dps", metric("gyro_noise_rms_dps")},
                  {"rate_err_rms_between_turns_dps", metric("rate_err_rms_between_turns_dps")},
                  {"rate_err_rms_whole_periods_dps", metric("rate_err_rms_whole_periods_dps")},
                  {"scoring_from_s", metric("scoring_from_s")},
                  {"scored_frames", metric("scored_frames")},
                  {"interrupted_frames", metric("interrupted_frames")},
                  {"irregular_frames", metric("irregular_frames")},
                  {"peak_rate_dps", metric("peak_rate_dps")},
                  {"period_s", number_or_null(scan_period_s(scorer->half_scan_times_s()))}};
  if (metric("pointing_compared") != nlohmann::json(nullptr) && metric("pointing_compared").get<double>() > 0)
    report["pointing"] = {{"compared", metric("pointing_compared")},
                          {"az_err_rms_arcmin", metric("pointing_az_err_rms_arcmin")},
                          {"az_err_max_arcmin", metric("pointing_az_err_max_arcmin")},
                          {"el_err_rms_arcmin", metric("pointing_el_err_rms_arcmin")},
                          {"el_err_max_arcmin", metric("pointing_el_err_max_arcmin")},
                          {"az_err_in_sigmas_rms", metric("pointing_az_err_in_sigmas_rms")},
                          {"az_within_3_sigma", metric("pointing_az_within_3_sigma")},
                          {"az_sigma_max_arcmin", metric("pointing_az_sigma_max_arcmin")},
                          {"az_err_last_arcmin", metric("pointing_az_err_last_arcmin")},
                          {"gyro_bias_yaw_estimate_dph", metric("gyro_bias_yaw_estimate_dph")},
                          {"gyro_bias_yaw_true_dph", metric("gyro_bias_yaw_true_dph")}};
  report["rw"] = {{"speed_max_abs_dps", metric("rw_speed_max_abs_dps")},
                  {"stop_oscillation", stop_oscillation(assembly, *scorer)}};
  report["el"] = elevation(*scorer);
  if (!out_dir.empty()) {
    nlohmann::json figs = nlohmann::json::array();
    for (const auto& p : draw_figures(*scorer, report, out_dir)) figs.push_back(p);
    for (const auto& p : add_science_report(assembly, *scorer, report, out_dir)) figs.push_back(p);
    report["figures"] = figs;
  } else {
    add_science_report(assembly, *scorer, report, out_dir);
  }
}

}  // namespace gondola::closed_loop

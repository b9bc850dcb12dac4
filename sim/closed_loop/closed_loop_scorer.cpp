#include "sim/closed_loop/closed_loop_scorer.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include "runtime/registry.hpp"


namespace gondola::closed_loop {

namespace {
constexpr uint8_t kStop = 0, kSineScan = 2, kScienceScan = 3;
constexpr uint8_t kBeyondLeft = 1, kInsideRight = 3, kInsideLeft = 4, kBeyondRight = 6;
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
bool is_scan(uint8_t mode) { return mode == kSineScan || mode == kScienceScan; }
}  // namespace

ClosedLoopScorer::ClosedLoopScorer(std::string name) : Component(std::move(name)) {
  param(warmup_half_scans_, {.name = "warmup_half_scans", .unit = "", .min = 0, .max = 100, .default_value = 2,
                             .commandable = Commandable::no,
                             .description =
             "half periods (T/2) after the approach before a scan's frames are scored (its start-up transient)"});
  param(max_trace_s_, {.name = "max_trace_s", .unit = "s", .min = 1, .max = 86400 * 2, .default_value = 1200,
                       .commandable = Commandable::no, .description = "length of the frame trace kept for figures"});
  param(frame_rate_hz_, {.name = "frame_rate_hz", .unit = "Hz", .min = 1, .max = 1000, .default_value = 120,
                         .commandable = Commandable::no,
                         .description =
             "scoring frames: gyro, true rate and request averaged over each 1/frame_rate_hz (the modes' rate)"});
  param(score_rate_hz_, {.name = "score_rate_hz", .unit = "Hz", .min = 0.1, .max = 120, .default_value = 1,
                         .commandable = Commandable::no, .description = "rate of the live score output"});
  param(stop_window_s_, {.name = "stop_window_s", .unit = "s", .min = 10, .max = 86400, .default_value = 600,
                         .commandable = Commandable::no,
                         .description = "RW speed kept after scan -> stop for the E5 fit"});
  param(settle_tolerance_deg_, {.name = "settle_tolerance_deg", .unit = "deg", .min = 0.001, .max = 5,
                                .default_value = 0.1, .commandable = Commandable::no,
                                .description = "an elevation slew ends when within this of the request (slew-rate "
                                               "measurement)"});
  param(pointing_warmup_s_, {.name = "pointing_warmup_s", .unit = "s", .min = 0, .max = 86400, .default_value = 30,
                             .commandable = Commandable::no,
                             .description = "the pointing solution is scored from this long after its first valid "
                                            "solution (its bias estimate settling)"});
}

void ClosedLoopScorer::on_start() {
  trace_.reserve(static_cast<std::size_t>(max_trace_s_ * 121.0) + 16);
  stop_t_.reserve(static_cast<std::size_t>(stop_window_s_ * 121.0) + 16);
  stop_rw_.reserve(stop_t_.capacity());
  stop_rate_.reserve(stop_t_.capacity());
  half_scan_times_.reserve(static_cast<std::size_t>(max_trace_s_) + 64);
  steps_.reserve(4096);
  pointing_score_.start(4096);  // 0.3 s of truth at 13 kHz: solutions arrive a frame or a DDS hop late
  first_valid_solution_s_ = -1.0;
  pointing_err_known_ = false;
  pointing_az_sigma_max_arcmin_ = 0.0;
}

void ClosedLoopScorer::track_pointing(const Tick& tick) {
  if (truth.updated()) {
    pointing_score_.add_truth(truth->time_s(), truth->az_unwrapped_deg(), truth->el_deg());
    bias_true_dph_ = truth->gyro_bias_yaw_dph();
  }
  if (!pointing.updated()) return;
  const msg::PointingSolution& p = pointing.value();
  if (!p.valid()) {
    pointing_err_known_ = false;
    return;
  }
  if (first_valid_solution_s_ < 0) first_valid_solution_s_ = tick.time_s();
  const bool scored = tick.time_s() >= first_valid_solution_s_ + pointing_warmup_s_;
  double el_err = 0.0;
  pointing_err_known_ = pointing_score_.compare(p.sensor_time_s(), p.az_deg(), p.el_deg(), p.az_sigma_arcmin(),
                                                scored, pointing_az_err_arcmin_, el_err);
  bias_estimate_dph_ = p.gyro_bias_yaw_dph();
  pointing_az_sigma_arcmin_ = p.az_sigma_arcmin();
  if (scored) pointing_az_sigma_max_arcmin_ = std::max(pointing_az_sigma_max_arcmin_, p.az_sigma_arcmin());
}

// Frames are periods of this task's own clock (k / frame_rate_hz), and the gyro, the true rate
// and the request in force are averaged over the same ticks: the paper's "at the frame rate".
// Not delimited by the requests' arrivals: across DDS they come bunched (the bridge is not a
// real-time thread), and a frame of 30 or 180 gyro samples has not the frame rate's noise.
void ClosedLoopScorer::on_step(const Tick& tick) {
  track_pointing(tick);
  const int64_t frame_ns = std::llround(1e9 / frame_rate_hz_);
  if (in_frame_ && tick.time_ns >= frame_end_ns_) {
    close_frame(tick);
    frame_end_ns_ = (tick.time_ns / frame_ns + 1) * frame_ns;
    frame_gyro_sum_ = frame_true_sum_ = frame_request_sum_ = 0;
    frame_n_ = 0;
  }
  if (!az_request.has_value() || !gyro.has_value() || !truth.has_value()) return;
  if (!in_frame_) {
    in_frame_ = true;
    frame_end_ns_ = (tick.time_ns / frame_ns + 1) * frame_ns;
  }
  const uint8_t region = az_request->region();
  if (frame_n_ == 0) {
    frame_region_ = region;
    frame_mixed_ = false;
  } else if (region != frame_region_) {
    frame_mixed_ = true;
  }
  frame_gyro_sum_ += gyro->yaw_rate_dps();
  frame_true_sum_ += truth->gyro_true_yaw_rate_dps();
  frame_request_sum_ += az_request->rate_dps();
  ++frame_n_;
}

void ClosedLoopScorer::close_frame(const Tick& tick) {
  if (frame_n_ == 0 || !truth.has_value()) return;
  const double t_s = tick.time_s();
  const double gyro_mean = frame_gyro_sum_ / static_cast<double>(frame_n_);
  const double true_mean = frame_true_sum_ / static_cast<double>(frame_n_);
  frame_request_ = frame_request_sum_ / static_cast<double>(frame_n_);
  const msg::PlantTruth& tr = truth.value();
  // A stale status (the modes' process dead or held) is no scan: its frames are not scored.
  const bool status_live = mode_status.has_value() && !mode_status.stale();
  const uint8_t mode = status_live ? mode_status->mode() : kStop;
  // The region travels with the request: a frame in which the modes could not scan (e.g. no
  // pointing solution: rate held at 0) has none, and is counted as interrupted, not scored.
  const uint8_t region = frame_region_;
  const bool turn_around = status_live && mode_status->is_turn_around();
  const uint32_t half_scans = status_live ? mode_status->half_scans() : 0;
  ++frames_;

  // Scan bookkeeping: entering a scan mode restarts the warm-up, which ends warmup_half_scans
  // half periods after the approach (the first frame inside the scan's range), fixed then.
  if (is_scan(mode) && !scanning_) {
    approach_end_s_ = score_from_s_ = -1;
    turns_scored_ = 0;
  }
  if (is_scan(mode) && approach_end_s_ < 0 && region != 0 && region != kBeyondLeft && region != kBeyondRight &&
      mode_status.has_value() && mode_status->peak_rate_dps() > 0) {
    approach_end_s_ = t_s;
    const double period_s = 2.0 * std::numbers::pi * mode_status->amplitude_deg() / mode_status->peak_rate_dps();
    score_from_s_ = t_s + warmup_half_scans_ * 0.5 * period_s;
  }
  if (is_scan(mode) && half_scans != last_half_scans_) {
    if (half_scan_times_.size() < half_scan_times_.capacity()) half_scan_times_.push_back(t_s);
    // Whole periods: the score as it stood at every second turn-around since scoring began, so
    // that no part of the period (turn-arounds, the fast middle) weighs more than it should.
    if (scored_ > 0 && ++turns_scored_ % 2 == 0) {
      whole_periods_err_sq_ = err_sq_;
      whole_periods_n_ = scored_;
    }
  }
  if (is_scan(last_mode_) && mode == kStop && !stop_recording_ && !stop_done_) {
    stop_recording_ = true;
    stop_start_s_ = t_s;
  }
  scanning_ = is_scan(mode);
  last_mode_ = mode;
  last_half_scans_ = half_scans;

  const bool warm = scanning_ && score_from_s_ >= 0 && t_s >= score_from_s_;
  // A frame whose ticks slipped (real time) holds fewer gyro samples than a period's: counted,
  // not scored. A frame in which the modes had no pointing solution (no region) is counted too.
  const double expected_n = 1e9 / frame_rate_hz_ / static_cast<double>(tick.period_ns);
  const double n = static_cast<double>(frame_n_);
  const bool whole_frame = n >= 0.75 * expected_n && n <= 1.25 * expected_n;
  const bool in_scan = warm && region != 0;
  const bool scored = in_scan && whole_frame;
  if (in_scan && !whole_frame) ++irregular_;
  if (warm && region == 0) ++interrupted_;
  if (scored) {
    const double e = gyro_mean - frame_request_, e_true = true_mean - frame_request_, noise = gyro_mean - true_mean;
    err_sq_ += e * e;
    err_true_sq_ += e_true * e_true;
    noise_sq_ += noise * noise;
    ++scored_;
    if (!turn_around && !frame_mixed_ && (region == kInsideRight || region == kInsideLeft)) {
      between_turns_err_sq_ += e * e;
      ++between_turns_;
    }
  }
  if (warm) peak_rate_ = std::max(peak_rate_, std::abs(true_mean));
  rw_max_abs_ = std::max(rw_max_abs_, std::abs(tr.rw_speed_dps()));

  if (stop_recording_) {
    if (t_s - stop_start_s_ <= stop_window_s_ && stop_t_.size() < stop_t_.capacity()) {
      stop_t_.push_back(t_s);
      stop_rw_.push_back(tr.rw_speed_dps());
      stop_rate_.push_back(true_mean);
    } else {
      stop_recording_ = false;
      stop_done_ = true;
    }
    if (mode != kStop) {
      stop_recording_ = false;
      stop_done_ = true;
    }
  }
  track_elevation(t_s);

  if (trace_.size() < trace_.capacity()) {
    TraceFrame f{};
    f.t_s = static_cast<float>(t_s);
    f.rate_request_dps = static_cast<float>(frame_request_);
    f.rate_gyro_dps = static_cast<float>(gyro_mean);
    f.rate_true_dps = static_cast<float>(true_mean);
    f.az_deg = static_cast<float>(tr.az_deg());
    f.rw_speed_dps = static_cast<float>(tr.rw_speed_dps());
    f.el_request_deg = static_cast<float>(el_known_ ? el_req_ : kNaN);
    f.el_deg = static_cast<float>(tr.el_deg());
    f.mode = mode;
    f.region = region;
    f.turn_around = turn_around;
    f.scored = scored;
    f.pointing_az_err_arcmin = static_cast<float>(pointing_err_known_ ? pointing_az_err_arcmin_ : kNaN);
    f.pointing_az_sigma_arcmin = static_cast<float>(pointing_err_known_ ? pointing_az_sigma_arcmin_ : kNaN);
    f.bias_estimate_dph = static_cast<float>(first_valid_solution_s_ >= 0 ? bias_estimate_dph_ : kNaN);
    f.bias_true_dph = static_cast<float>(bias_true_dph_);
    trace_.push_back(f);
  }

  if (frames_ >= next_score_frame_) {
    next_score_frame_ = frames_ + static_cast<uint64_t>(std::max(1.0, 120.0 / score_rate_hz_));
    score_out_.sim_time_s(t_s);
    score_out_.mode(mode);
    score_out_.region(region);
    score_out_.az_deg(tr.az_deg());
    score_out_.rate_request_dps(frame_request_);
    score_out_.rate_measured_dps(gyro_mean);
    score_out_.rate_err_rms_dps(scored_ ? std::sqrt(err_sq_ / static_cast<double>(scored_)) : 0.0);
    score_out_.rate_err_rms_true_dps(scored_ ? std::sqrt(err_true_sq_ / static_cast<double>(scored_)) : 0.0);
    score_out_.scored_frames(scored_);
    score_out_.rw_speed_dps(tr.rw_speed_dps());
    score_out_.el_deg(tr.el_deg());
    score_out_.el_request_deg(el_known_ ? el_req_ : kNaN);
    score_out_.half_scans(half_scans);
    score.write(score_out_);
  }
}

void ClosedLoopScorer::track_elevation(double t_s) {
  if (!el_request.has_value() || !truth.has_value()) return;
  const double req = el_request->angle_deg();
  const double el = truth->el_deg();
  if (!el_known_ || std::abs(req - el_req_) > 1e-9) {
    // A request that moves by less than kSmallestElStepDeg is not a step: a goto or a stop
    // holding the elevation the pointing solution reports moves it by that solution's error.
    if (el_known_ && std::abs(req - el_req_) >= kSmallestElStepDeg) {
      if (steps_.size() < steps_.capacity()) steps_.push_back(ElStep{t_s, el_req_, req, kNaN, kNaN, kNaN, kNaN});
      moving_seen_ = false;
    }
    el_known_ = true;
    el_req_ = req;
  }
  if (steps_.empty()) return;
  ElStep& s = steps_.back();
  s.settled_err_deg = std::abs(el - req);  // the last value before the next step is the settled one
  if (s.settled_err_deg > kElStepLandedDeg)
    s.settle_time_s = kNaN;
  else if (std::isnan(s.settle_time_s))
    s.settle_time_s = t_s - s.t_s;
  if (std::isnan(s.arrived_s) && el_status.has_value() && el_status->arrived()) s.arrived_s = t_s;
  if (!moving_seen_ && std::abs(truth->el_rate_dps()) > 1e-3) {
    moving_seen_ = true;
    motion_start_s_ = t_s;
  }
  if (moving_seen_ && std::isnan(s.slew_rate_dps) && std::abs(el - req) <= settle_tolerance_deg_ &&
      t_s > motion_start_s_) {
    const double moved = std::abs(s.to_deg - s.from_deg) - settle_tolerance_deg_;
    if (moved > 0) s.slew_rate_dps = moved / (t_s - motion_start_s_);
  }
}

void ClosedLoopScorer::report(MetricSink& sink) const {
  const double n = static_cast<double>(scored_);
  sink.metric("scored_frames", n);
  sink.metric("interrupted_frames", static_cast<double>(interrupted_));
  sink.metric("irregular_frames", static_cast<double>(irregular_));
  sink.metric("rate_err_rms_dps", scored_ ? std::sqrt(err_sq_ / n) : kNaN);
  sink.metric("rate_err_rms_true_dps", scored_ ? std::sqrt(err_true_sq_ / n) : kNaN);
  sink.metric("gyro_noise_rms_dps", scored_ ? std::sqrt(noise_sq_ / n) : kNaN);
  sink.metric("rate_err_rms_between_turns_dps",
              between_turns_ ? std::sqrt(between_turns_err_sq_ / static_cast<double>(between_turns_)) : kNaN);
  sink.metric("rate_err_rms_whole_periods_dps",
              whole_periods_n_ ? std::sqrt(whole_periods_err_sq_ / static_cast<double>(whole_periods_n_)) : kNaN);
  sink.metric("scoring_from_s", score_from_s_ >= 0 ? score_from_s_ : kNaN);
  sink.metric("peak_rate_dps", peak_rate_);
  sink.metric("rw_speed_max_abs_dps", rw_max_abs_);
  sink.metric("el_steps", static_cast<double>(steps_.size()));
  sink.metric("frames", static_cast<double>(frames_));
  const PointingErrorStats p = pointing_score_.stats();
  sink.metric("pointing_compared", static_cast<double>(p.compared));
  sink.metric("pointing_az_err_rms_arcmin", p.compared ? p.az_rms_arcmin : kNaN);
  sink.metric("pointing_az_err_max_arcmin", p.compared ? p.az_max_arcmin : kNaN);
  sink.metric("pointing_el_err_rms_arcmin", p.compared ? p.el_rms_arcmin : kNaN);
  sink.metric("pointing_el_err_max_arcmin", p.compared ? p.el_max_arcmin : kNaN);
  sink.metric("pointing_az_err_in_sigmas_rms", p.compared ? p.az_normalized_rms : kNaN);
  sink.metric("pointing_az_within_3_sigma", p.compared ? p.az_within_3_sigma : kNaN);
  sink.metric("pointing_az_sigma_max_arcmin", p.compared ? pointing_az_sigma_max_arcmin_ : kNaN);
  sink.metric("pointing_az_err_last_arcmin", pointing_err_known_ ? pointing_az_err_arcmin_ : kNaN);
  sink.metric("gyro_bias_yaw_estimate_dph", bias_estimate_dph_);
  sink.metric("gyro_bias_yaw_true_dph", bias_true_dph_);
}

GONDOLA_COMPONENT(ClosedLoopScorer, "scores a closed-loop run (rate error, el steps, RW ring-down)");

}  // namespace gondola::closed_loop

#include "components/pointing/pointing_estimator.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "runtime/registry.hpp"
#include "sky/angles.hpp"

namespace gondola::pointing {
namespace {
constexpr int64_t kNsPerS = 1'000'000'000;
constexpr uint8_t kUsesGyros = 1, kUsesEncoders = 8;
constexpr uint8_t kSourceBits[] = {2, 4, 16};  // star camera 0, star camera 1, DGPS
constexpr const char* kSourceNames[] = {"star camera 0", "star camera 1", "DGPS"};
constexpr double kNoElevation = std::numeric_limits<double>::quiet_NaN();
}  // namespace

PointingEstimator::PointingEstimator(std::string name) : Component(std::move(name)) {
  param(arw_deg_per_rt_h_, {.name = "gyro_arw_deg_per_rt_h", .unit = "deg/sqrt(h)", .min = 1e-4, .max = 10,
                            .default_value = 0.067,
                            .description = "the filter's model of the yaw gyro's angle random walk (its datasheet value)"});
  param(bias_walk_dph_per_rt_h_, {.name = "gyro_bias_walk_dph_per_rt_h", .unit = "deg/h/sqrt(h)", .min = 0,
                                  .max = 100, .default_value = 0.05,
                                  .description = "the filter's model of the yaw bias instability (random walk)"});
  param(initial_bias_sigma_dph_, {.name = "initial_bias_sigma_dph", .unit = "deg/h", .min = 1e-3, .max = 1000,
                                  .default_value = 5,
                                  .description = "prior 1-sigma of the yaw bias at the first fix"});
  param(gate_sigma_, {.name = "gate_sigma", .unit = "sigma", .min = 1, .max = 1000, .default_value = 5,
                      .description = "a star camera fix further from the estimate than this many sigma is refused"});
  param(earth_rate_dph_, {.name = "earth_rate_dph", .unit = "deg/h", .min = 0, .max = 20, .default_value = 15.04,
                          .commandable = Commandable::no,
                          .description = "the Earth's sidereal rotation, taken out of the yaw gyro"});
  param(latitude_deg_, {.name = "latitude_deg", .unit = "deg", .min = -90, .max = 90, .default_value = -77.85,
                        .description = "latitude for the Earth's rotation seen by the yaw gyro (-Omega sin(lat))"});
  param(el_offset_sigma_deg_, {.name = "el_offset_sigma_deg", .unit = "deg", .min = 1e-4, .max = 10,
                               .default_value = 0.1,
                               .description = "prior 1-sigma of the encoders' elevation offset, which the star "
                                              "cameras estimate"});
  param(el_offset_walk_deg_per_rt_h_, {.name = "el_offset_walk_deg_per_rt_h", .unit = "deg/sqrt(h)", .min = 0,
                                       .max = 10, .default_value = 0.01,
                                       .description = "how fast the encoders' offset may wander (flexure, "
                                                      "temperature)"});
  param(reset_after_refused_, {.name = "reset_after_refused", .unit = "fixes", .min = 2, .max = 1000,
                               .default_value = 6,
                               .description = "star camera fixes refused in a row after which the solution starts "
                                              "again from the next fix (the estimate, not the cameras, went wrong)"});
  param(fix_stale_s_, {.name = "fix_in_use_s", .unit = "s", .min = 0.1, .max = 3600, .default_value = 5,
                       .description = "a star camera or the DGPS counts as in use for this long after its last "
                                      "accepted fix"});
  ev_outlier_ = events().declare("star_camera_outlier", Severity::warning, 10 * kNsPerS);
  ev_gyro_restart_ = events().declare("gyro_restarted", Severity::warning);
  ev_no_gyro_ = events().declare("gyros_stale", Severity::warning, 10 * kNsPerS);
  ev_no_fix_ = events().declare("no_star_camera_fix", Severity::warning, 60 * kNsPerS);
  ev_reset_ = events().declare("pointing_reset", Severity::warning);
  on_parameters_changed();
}

void PointingEstimator::on_parameters_changed() {
  AzimuthFilterModel m;
  m.gyro_arw_deg_per_rt_s = arw_deg_per_rt_h_ / 60.0;
  m.bias_walk_dps_per_rt_s = bias_walk_dph_per_rt_h_ / 3600.0 / 60.0;
  m.initial_bias_sigma_dps = initial_bias_sigma_dph_ / 3600.0;
  m.gate_sigma = gate_sigma_;
  az_.set_model(m);
  earth_yaw_dps_ = -earth_rate_dph_ / 3600.0 * std::sin(sky::rad_of(latitude_deg_));
}

void PointingEstimator::on_start() {
  az_.reset();
  gyro_seen_ = false;
  turned_deg_ = rate_dps_ = 0.0;
  encoders_fresh_ = false;
  el_time_ns_ = 0;
  el_offset_deg_ = el_rate_dps_ = 0.0;
  el_offset_var_ = el_offset_sigma_deg_ * el_offset_sigma_deg_;
  for (bool& seen : fix_seen_) seen = false;
  history_size_ = history_next_ = 0;
  fixes_accepted_ = fixes_refused_ = fixes_too_late_ = invalid_frames_ = gyro_restarts_ = resets_ = 0;
  refused_in_a_row_ = 0;
  worst_innovation_sigma_ = 0.0;
}

void PointingEstimator::read_gyro() {
  if (!gyro.updated() || !gyro->valid()) return;
  const msg::GyroAngles& g = gyro.value();
  // A broken sample is not integrated (a non-finite angle would poison the estimate for good).
  if (!std::isfinite(g.yaw_angle_deg()) || !std::isfinite(g.integrated_s()) || !(g.sample_age_s() >= 0.0) ||
      !(g.sample_age_s() <= kLongestSampleAgeS))
    return;
  // The instant the integrated angle is for: its last sample, before the readout reached us.
  const int64_t t_ns = now_ns() - gyro.age_ns() - static_cast<int64_t>(std::llround(g.sample_age_s() * 1e9));
  // A gyro that counts from zero again (its process restarted), or whose count jumps by more than
  // any gap it could have bridged, breaks the chain of increments: what the filter knew of where
  // it points no longer follows from the gyro.
  if (gyro_seen_ && (g.integrated_s() < last_integrated_s_ || g.samples() < last_samples_ ||
                     g.integrated_s() - last_integrated_s_ > kLongestGyroGapS)) {
    events().raise(ev_gyro_restart_, "gyro angles restarted (%.3f s after %.3f s): waiting for a star camera or DGPS fix",
                   g.integrated_s(), last_integrated_s_);
    ++gyro_restarts_;
    az_.reset();
    history_size_ = history_next_ = 0;
    gyro_seen_ = false;
  }
  if (gyro_seen_) {
    const double dt_s = g.integrated_s() - last_integrated_s_;
    if (dt_s > 0.0) {
      const double turned = (g.yaw_angle_deg() - last_angle_deg_) - earth_yaw_dps_ * dt_s;
      // Faster than any gyro reads: a broken sample, skipped; the next good one covers its interval.
      if (!(std::abs(turned) <= kFastestGyroRateDps * dt_s)) return;
      az_.propagate(turned, dt_s);
      turned_deg_ += turned;
      rate_dps_ = turned / dt_s - az_.bias_dps();
    }
  }
  gyro_seen_ = true;
  last_angle_deg_ = g.yaw_angle_deg();
  last_integrated_s_ = g.integrated_s();
  last_samples_ = g.samples();
  gyro_time_ns_ = t_ns;
  gyro_clock_s_ = g.integrated_s();
  Past& p = history_[history_next_];
  p = {t_ns, turned_deg_, el_encoders_deg_};
  history_next_ = (history_next_ + 1) % kHistory;
  history_size_ = std::min(history_size_ + 1, kHistory);
}

void PointingEstimator::read_encoders() {
  // An angle no encoder can read (beyond a turn, or not a number) is a broken sample.
  encoders_fresh_ = encoders.has_value() && !encoders.stale() && std::abs(encoders->port_deg()) <= 360.0 &&
                    std::abs(encoders->starboard_deg()) <= 360.0;
  if (!encoders_fresh_ || !encoders.updated()) return;
  const double el = 0.5 * (encoders->port_deg() + encoders->starboard_deg());
  const int64_t t_ns = now_ns() - encoders.age_ns();
  if (t_ns > el_time_ns_ && el_time_ns_ != 0)
    el_rate_dps_ = (el - el_encoders_deg_) / (static_cast<double>(t_ns - el_time_ns_) * 1e-9);
  el_encoders_deg_ = el;
  el_time_ns_ = t_ns;
}

bool PointingEstimator::past_at(int64_t t_ns, Past& out) const {
  if (history_size_ == 0) return false;
  // Newest first: entries are in time order around the ring.
  const Past* newer = nullptr;
  for (size_t i = 1; i <= history_size_; ++i) {
    const Past& p = history_[(history_next_ + kHistory - i) % kHistory];
    if (p.t_ns <= t_ns) {
      if (!newer) {
        out = p;  // after the newest entry: nothing turned since it that the frame knows of
        out.t_ns = t_ns;
        return true;
      }
      const double f = static_cast<double>(t_ns - p.t_ns) / static_cast<double>(newer->t_ns - p.t_ns);
      out.t_ns = t_ns;
      out.turned_deg = p.turned_deg + f * (newer->turned_deg - p.turned_deg);
      out.el_encoders_deg = p.el_encoders_deg + f * (newer->el_encoders_deg - p.el_encoders_deg);
      return true;
    }
    newer = &p;
  }
  return false;  // older than the history
}

const PointingEstimator::Past& PointingEstimator::oldest() const {
  return history_[(history_next_ + kHistory - history_size_) % kHistory];
}

void PointingEstimator::use_camera(const Input<msg::StarCameraSolution>& camera, int index) {
  if (!camera.updated() || !camera->valid()) return;
  const msg::StarCameraSolution& c = camera.value();
  if (!std::isfinite(c.az_deg()) || !std::isfinite(c.el_deg()) || !(c.sigma_arcsec() >= 0.0)) return;
  // A fix no better than an arcsecond is not believed to be better (the filter's floor).
  const double sky_sigma_deg = std::max(c.sigma_arcsec(), 1.0) / 3600.0;
  use_fix({c.az_deg(), sky_sigma_deg / std::max(std::cos(sky::rad_of(c.el_deg())), 1e-3), c.el_deg(), sky_sigma_deg,
           c.latency_s(), camera.age_ns(), index});
}

void PointingEstimator::use_dgps() {
  if (!dgps.updated() || !dgps->valid()) return;
  const msg::AzimuthFix& d = dgps.value();
  if (!std::isfinite(d.az_deg()) || !(d.sigma_deg() >= 0.0)) return;
  use_fix({d.az_deg(), std::max(d.sigma_deg(), 1.0 / 3600.0), kNoElevation, 0.0, d.latency_s(), dgps.age_ns(), kDgps});
}

void PointingEstimator::use_fix(const Fix& f) {
  // A latency beyond the history could not be used anyway (and would overflow the arithmetic); a
  // fix said to be worse than kWorstUsefulSigmaDeg tells nothing (and an infinite one would
  // poison the covariance).
  if (!gyro_seen_ || !(f.latency_s >= 0.0) || !(f.latency_s <= kLongestSampleAgeS)) return;
  if (!(f.az_sigma_deg <= kWorstUsefulSigmaDeg) || !(f.el_sigma_deg <= kWorstUsefulSigmaDeg)) return;
  const int64_t exposure_ns = now_ns() - f.age_ns - static_cast<int64_t>(std::llround(f.latency_s * 1e9));
  double az_sigma_deg = f.az_sigma_deg;
  Past then;
  if (!past_at(exposure_ns, then)) {
    // Measured before the first gyro angle reached us (the sensors and the gyros start together,
    // and the first samples over DDS can be lost while the link forms): the first fix still
    // starts the filter, its sigma widened by how far the gondola may have turned in the gap.
    const double gap_s = history_size_ ? static_cast<double>(oldest().t_ns - exposure_ns) * 1e-9 : 1e9;
    if (az_.initialized() || gap_s > kLongestGapBeforeHistoryS) {
      ++fixes_too_late_;
      return;
    }
    then = oldest();
    az_sigma_deg = std::hypot(az_sigma_deg, (std::abs(rate_dps_) + kRestRateDps) * gap_s);
  }
  const double tau_s = static_cast<double>(gyro_time_ns_ - exposure_ns) * 1e-9;
  const FixOutcome outcome = az_.fix(f.az_deg, az_sigma_deg, tau_s, turned_deg_ - then.turned_deg);
  if (outcome == FixOutcome::refused) {
    ++fixes_refused_;
    events().raise(ev_outlier_, "%s fix refused: %.4f deg from the estimate, %.1f sigma", kSourceNames[f.source],
                   az_.last_innovation_deg(), az_.last_innovation_deg() / az_.last_innovation_sigma_deg());
    // One sensor's outlier alternates with the others' good fixes; refusals in a row from all of
    // them mean the estimate, not the sensors, went wrong (a gyro fault): start again from the next fix.
    if (++refused_in_a_row_ >= reset_after_refused_) {
      events().raise(ev_reset_, "%d fixes in a row refused: the solution starts again from the next",
                     refused_in_a_row_);
      ++resets_;
      refused_in_a_row_ = 0;
      az_.reset();
    }
    return;
  }
  refused_in_a_row_ = 0;
  ++fixes_accepted_;
  if (outcome == FixOutcome::accepted && az_.last_innovation_sigma_deg() > 0.0)
    worst_innovation_sigma_ =
        std::max(worst_innovation_sigma_, std::abs(az_.last_innovation_deg()) / az_.last_innovation_sigma_deg());
  last_fix_ns_[f.source] = exposure_ns;
  fix_seen_[f.source] = true;
  // The encoders' offset (prior 0, el_offset_sigma_deg): a scalar Kalman update on the star
  // camera's el minus the encoders' el at the exposure.
  if (!encoders_fresh_ || !std::isfinite(f.el_deg)) return;
  const double r = f.el_sigma_deg * f.el_sigma_deg;
  const double k = el_offset_var_ / (el_offset_var_ + r);
  el_offset_deg_ += k * (f.el_deg - then.el_encoders_deg - el_offset_deg_);
  el_offset_var_ *= 1.0 - k;
}

void PointingEstimator::publish() {
  const bool gyro_fresh = gyro.has_value() && !gyro.stale() && gyro->valid();
  if (!gyro_fresh && gyro_seen_) events().raise(ev_no_gyro_, "gyros stale: the pointing solution is invalid");
  uint8_t sensors = 0;
  if (gyro_fresh) sensors |= kUsesGyros;
  if (encoders_fresh_) sensors |= kUsesEncoders;
  int64_t newest_fix_ns = 0;
  bool any_fix = false;
  for (int i = 0; i < kSources; ++i) {
    if (!fix_seen_[i]) continue;
    if (static_cast<double>(now_ns() - last_fix_ns_[i]) * 1e-9 <= fix_stale_s_) sensors |= kSourceBits[i];
    if (i == kDgps) continue;  // the age reported is the star cameras'
    if (!any_fix || last_fix_ns_[i] > newest_fix_ns) newest_fix_ns = last_fix_ns_[i];
    any_fix = true;
  }
  const double fix_age_s = any_fix ? static_cast<double>(now_ns() - newest_fix_ns) * 1e-9 : -1.0;
  if (fix_age_s > 60.0)
    events().raise(ev_no_fix_, "no star camera fix for %.0f s: az uncertainty %.2f arcmin", fix_age_s,
                   az_.az_sigma_deg() * 60.0);

  const bool valid = gyro_fresh && encoders_fresh_ && az_.initialized();
  if (!valid) ++invalid_frames_;
  // Projected from the gyros' last sample to now, the instant the frame acts on.
  const double since_gyro_s = static_cast<double>(now_ns() - gyro_time_ns_) * 1e-9;
  out_.az_deg(sky::wrap_360(az_.az_deg() + rate_dps_ * since_gyro_s));
  out_.sensor_time_s(gyro_clock_s_ + since_gyro_s);
  out_.el_deg(el_encoders_deg_ + el_offset_deg_);
  out_.az_rate_dps(rate_dps_);
  out_.el_rate_dps(el_rate_dps_);
  out_.valid(valid);
  out_.az_sigma_arcmin(az_.az_sigma_deg() * 60.0);
  out_.el_sigma_arcmin(std::sqrt(el_offset_var_) * 60.0);
  out_.gyro_bias_yaw_dph(az_.bias_dps() * 3600.0);
  out_.star_camera_age_s(fix_age_s);
  out_.sensors(sensors);
  solution.write(out_);
}

void PointingEstimator::on_step(const Tick& tick) {
  read_encoders();
  read_gyro();
  use_camera(star_camera_0, 0);
  use_camera(star_camera_1, 1);
  use_dgps();
  el_offset_var_ += el_offset_walk_deg_per_rt_h_ * el_offset_walk_deg_per_rt_h_ / 3600.0 * static_cast<double>(tick.period_ns) * 1e-9;
  publish();
}

void PointingEstimator::report(MetricSink& sink) const {
  sink.metric("fixes_accepted", static_cast<double>(fixes_accepted_));
  sink.metric("fixes_refused", static_cast<double>(fixes_refused_));
  sink.metric("fixes_too_late", static_cast<double>(fixes_too_late_));
  sink.metric("invalid_frames", static_cast<double>(invalid_frames_));
  sink.metric("gyro_restarts", static_cast<double>(gyro_restarts_));
  sink.metric("resets", static_cast<double>(resets_));
  sink.metric("worst_innovation_sigma", worst_innovation_sigma_);
  sink.metric("final_gyro_bias_yaw_dph", az_.bias_dps() * 3600.0);
  sink.metric("final_az_sigma_arcmin", az_.az_sigma_deg() * 60.0);
}

GONDOLA_COMPONENT(PointingEstimator,
                  "120 Hz pointing solution: gyros integrated, az and yaw bias from star camera fixes (Kalman), el "
                  "from encoders");

}  // namespace gondola::pointing

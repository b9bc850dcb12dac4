#pragma once
// PointingEstimator: the flight computer's pointing solution (docs/pointing.md). Each 120 Hz frame
// it integrates the gyros' angle increments, corrects azimuth and the yaw gyro's bias with every
// star camera and DGPS fix (a Kalman filter, AzimuthFilter), takes elevation from the encoders with an
// offset the star cameras estimate, and publishes az/el, rates, uncertainties, the bias and the
// sensors in use. Fixes are gated (an outlier is refused and counted); a stale sensor is not used;
// without fresh gyros or encoders the solution says it is invalid, so the modes hold.
#include <gondola/msg/elevation.h>
#include <gondola/msg/modes.h>
#include <gondola/msg/pointing.h>

#include <array>
#include <cstdint>

#include "components/pointing/azimuth_filter.hpp"
#include "runtime/component.hpp"

namespace gondola::pointing {

class PointingEstimator final : public Component {
 public:
  explicit PointingEstimator(std::string name);

  Input<msg::GyroAngles> gyro{*this, "gyro", 100'000'000};
  Input<msg::StarCameraSolution> star_camera_0{*this, "star_camera_0", 10'000'000'000};
  Input<msg::StarCameraSolution> star_camera_1{*this, "star_camera_1", 10'000'000'000};
  Input<msg::AzimuthFix> dgps{*this, "dgps", 10'000'000'000};
  Input<msg::ElevationEncoders> encoders{*this, "encoders", 100'000'000};
  Output<msg::PointingSolution> solution{*this, "solution"};

  void report(MetricSink& sink) const override;
  const AzimuthFilter& filter() const { return az_; }

 protected:
  void on_start() override;
  void on_step(const Tick& tick) override;
  void on_parameters_changed() override;

 private:
  // What the frame knew at a past instant, to compare a late fix with (the gyro's angle turned
  // since start, Earth removed, and the encoders' elevation).
  struct Past {
    int64_t t_ns = 0;
    double turned_deg = 0.0;
    double el_encoders_deg = 0.0;
  };
  static constexpr size_t kHistory = 512;  // 4.3 s of frames: a fix later than that is not used
  // The first fix may be exposed up to this long before the first gyro angle; the gondola is taken
  // to have turned meanwhile by up to its rate then plus kRestRateDps.
  static constexpr double kLongestGapBeforeHistoryS = 2.0;
  static constexpr double kRestRateDps = 0.01;
  // A gyro sample's age, or a fix's latency, beyond this is a broken sample (the history is 4.3 s).
  static constexpr double kLongestSampleAgeS = 4.0;
  static constexpr double kWorstUsefulSigmaDeg = 10.0;
  static constexpr double kLongestGyroGapS = 10.0;  // gyros silent longer than this: start again
  static constexpr double kFastestGyroRateDps = 1000.0;  // beyond any gyro's range

  void read_gyro();
  void read_encoders();
  // An absolute fix of where the gondola pointed age_ns + latency_s ago, from one of the sources.
  static constexpr int kDgps = 2, kSources = 3;  // star camera 0, star camera 1, DGPS
  struct Fix {
    double az_deg, az_sigma_deg;
    double el_deg, el_sigma_deg;  // el_deg NaN: the sensor gives none
    double latency_s;
    int64_t age_ns;
    int source;
  };
  void use_camera(const Input<msg::StarCameraSolution>& camera, int index);
  void use_dgps();
  void use_fix(const Fix& f);
  bool past_at(int64_t t_ns, Past& out) const;
  const Past& oldest() const;
  void publish();

  // Parameters (README.md).
  double arw_deg_per_rt_h_, bias_walk_dph_per_rt_h_, initial_bias_sigma_dph_, gate_sigma_;
  double earth_rate_dph_, latitude_deg_, el_offset_sigma_deg_, el_offset_walk_deg_per_rt_h_;
  double fix_stale_s_;
  int reset_after_refused_;
  int refused_in_a_row_ = 0;

  AzimuthFilter az_;
  double earth_yaw_dps_ = 0.0;
  // Gyro bookkeeping.
  bool gyro_seen_ = false;
  double last_angle_deg_ = 0.0, last_integrated_s_ = 0.0;
  uint64_t last_samples_ = 0;
  double turned_deg_ = 0.0;  // since start, Earth removed
  double rate_dps_ = 0.0;    // over the last interval, Earth and bias removed
  int64_t gyro_time_ns_ = 0;  // when the last gyro angle was for, on this frame's clock
  double gyro_clock_s_ = 0.0;  // the same instant on the gyros' own clock
  // Elevation.
  bool encoders_fresh_ = false;
  double el_encoders_deg_ = 0.0, el_rate_dps_ = 0.0, el_offset_deg_ = 0.0, el_offset_var_ = 0.0;
  int64_t el_time_ns_ = 0;
  // Fixes.
  int64_t last_fix_ns_[kSources] = {};
  bool fix_seen_[kSources] = {};
  std::array<Past, kHistory> history_{};
  size_t history_size_ = 0, history_next_ = 0;

  // Run statistics.
  uint64_t fixes_accepted_ = 0, fixes_refused_ = 0, fixes_too_late_ = 0, invalid_frames_ = 0, gyro_restarts_ = 0;
  uint64_t resets_ = 0;
  double worst_innovation_sigma_ = 0.0;

  EventLog::Id ev_outlier_, ev_gyro_restart_, ev_no_gyro_, ev_no_fix_, ev_reset_;
  msg::PointingSolution out_;
};

}  // namespace gondola::pointing

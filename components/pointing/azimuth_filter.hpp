#pragma once
// The azimuth half of the pointing solution: a two-state Kalman filter, x = [az, b], where b is the
// yaw gyro's bias (the Earth's rotation is modelled and taken out before the filter sees a rate).
// Between absolute fixes it integrates the gyro's angle increments; each fix (a star camera's
// azimuth) refers to an instant in the past, and is compared with the estimate projected back to
// that instant through the gyro angle turned since (docs/pointing.md derives H = [1, tau]).
#include <Eigen/Core>

namespace gondola::pointing {

struct AzimuthFilterModel {
  double gyro_arw_deg_per_rt_s = 0.067 / 60.0;  // white rate noise: the az's process noise
  double bias_walk_dps_per_rt_s = 0.05 / 3600.0 / 60.0;
  double initial_bias_sigma_dps = 5.0 / 3600.0;
  double gate_sigma = 5.0;  // a fix whose innovation exceeds this many sigma is refused
};

enum class FixOutcome { initialized, accepted, refused };

class AzimuthFilter {
 public:
  explicit AzimuthFilter(const AzimuthFilterModel& model = {}) : model_(model) {}
  void set_model(const AzimuthFilterModel& model) { model_ = model; }
  void reset() { initialized_ = false; }
  bool initialized() const { return initialized_; }

  // The gyros turned by turned_deg (Earth's rotation removed) over dt_s.
  void propagate(double turned_deg, double dt_s);
  // An absolute azimuth measured tau_s ago, with 1-sigma sigma_deg; since then the gyros turned
  // by turned_since_deg (Earth's rotation removed). The first fix initializes the filter.
  FixOutcome fix(double az_deg, double sigma_deg, double tau_s, double turned_since_deg);
  // The innovation of the last fix and its 1-sigma (deg): for tests and events.
  double last_innovation_deg() const { return innovation_deg_; }
  double last_innovation_sigma_deg() const { return innovation_sigma_deg_; }

  double az_deg() const;  // wrapped to [0, 360)
  double bias_dps() const { return x_(1); }
  double az_sigma_deg() const;
  double bias_sigma_dps() const;

 private:
  AzimuthFilterModel model_;
  bool initialized_ = false;
  Eigen::Vector2d x_ = Eigen::Vector2d::Zero();  // az (deg, kept in [0, 360)), bias (deg/s)
  Eigen::Matrix2d p_ = Eigen::Matrix2d::Zero();
  double innovation_deg_ = 0.0, innovation_sigma_deg_ = 0.0;
};

}  // namespace gondola::pointing

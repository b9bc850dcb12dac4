#include "components/pointing/azimuth_filter.hpp"

#include <cmath>

#include "sky/angles.hpp"

namespace gondola::pointing {

void AzimuthFilter::propagate(double turned_deg, double dt_s) {
  if (!initialized_ || !(dt_s > 0.0)) return;
  // az' = az + turned - b dt; b' = b (a random walk).
  x_(0) = sky::wrap_360(x_(0) + turned_deg - x_(1) * dt_s);  // fixes compare modulo 360
  Eigen::Matrix2d f;
  f << 1.0, -dt_s, 0.0, 1.0;
  const double q_az = model_.gyro_arw_deg_per_rt_s * model_.gyro_arw_deg_per_rt_s * dt_s;
  const double q_b = model_.bias_walk_dps_per_rt_s * model_.bias_walk_dps_per_rt_s * dt_s;
  p_ = f * p_ * f.transpose();
  p_(0, 0) += q_az;
  p_(1, 1) += q_b;
}

FixOutcome AzimuthFilter::fix(double az_deg, double sigma_deg, double tau_s, double turned_since_deg) {
  if (!initialized_) {
    // Project the fix to now with the gyros (bias unknown, so 0), and take its uncertainty.
    x_ << az_deg + turned_since_deg, 0.0;
    p_ << sigma_deg * sigma_deg, 0.0, 0.0, model_.initial_bias_sigma_dps * model_.initial_bias_sigma_dps;
    initialized_ = true;
    innovation_deg_ = innovation_sigma_deg_ = 0.0;
    return FixOutcome::initialized;
  }
  // Where the estimate says the gondola was tau_s ago: az - (turned - b tau).
  const double predicted = x_(0) - turned_since_deg + x_(1) * tau_s;
  const Eigen::RowVector2d h(1.0, tau_s);
  const double s = (h * p_ * h.transpose())(0, 0) + sigma_deg * sigma_deg;
  innovation_deg_ = sky::wrap_180(az_deg - predicted);
  innovation_sigma_deg_ = std::sqrt(s);
  if (innovation_deg_ * innovation_deg_ > model_.gate_sigma * model_.gate_sigma * s) return FixOutcome::refused;
  const Eigen::Vector2d k = p_ * h.transpose() / s;
  x_ += k * innovation_deg_;
  // Joseph form: stays symmetric and positive with a gain computed in floating point.
  const Eigen::Matrix2d i_kh = Eigen::Matrix2d::Identity() - k * h;
  p_ = i_kh * p_ * i_kh.transpose() + k * (sigma_deg * sigma_deg) * k.transpose();
  return FixOutcome::accepted;
}

double AzimuthFilter::az_deg() const { return sky::wrap_360(x_(0)); }
double AzimuthFilter::az_sigma_deg() const { return std::sqrt(p_(0, 0)); }
double AzimuthFilter::bias_sigma_dps() const { return std::sqrt(p_(1, 1)); }

}  // namespace gondola::pointing

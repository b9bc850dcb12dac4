#pragma once
// The pointing solution scored against the plant's truth: each solution is compared with the true
// az/el at the instant it is for (its sensor time, on the gyros' clock), interpolated from a short
// history of truth kept at the plant's rate. Reports the error (arcmin, RMS and worst, az and el),
// and how honest the solution's own uncertainty is (the error in units of its sigma).
#include <cstddef>
#include <cstdint>
#include <vector>

namespace gondola::closed_loop {

struct PointingErrorStats {
  uint64_t compared = 0;     // solutions scored
  uint64_t unmatched = 0;    // solutions whose instant was outside the truth history
  double az_rms_arcmin = 0.0, az_max_arcmin = 0.0;
  double el_rms_arcmin = 0.0, el_max_arcmin = 0.0;
  double az_normalized_rms = 0.0;  // RMS of az error / az sigma: about 1 when the sigma is honest
  double az_within_3_sigma = 0.0;  // fraction of solutions with |az error| <= 3 sigma
};

class PointingScore {
 public:
  void start(std::size_t history_samples);  // allocates; call outside the periodic step
  void add_truth(double time_s, double az_unwrapped_deg, double el_deg);
  // The signed az and el errors (arcmin) of a solution, false when its instant is not in the
  // history. Scored into the statistics when `scored`.
  bool compare(double sensor_time_s, double az_deg, double el_deg, double az_sigma_arcmin, bool scored,
               double& az_err_arcmin, double& el_err_arcmin);
  PointingErrorStats stats() const;

 private:
  struct Truth {
    double time_s, az_deg, el_deg;
  };
  std::vector<Truth> ring_;
  std::size_t next_ = 0, size_ = 0;
  uint64_t compared_ = 0, unmatched_ = 0, within_3_sigma_ = 0;
  double az_sq_ = 0.0, el_sq_ = 0.0, az_max_ = 0.0, el_max_ = 0.0, normalized_sq_ = 0.0;
};

}  // namespace gondola::closed_loop

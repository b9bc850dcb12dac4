#pragma once
// Scores a closed-loop run as the paper measured it, from the plant's truth and the flight
// software's own signals. Runs on the fast task next to the plant so that it sees every gyro
// sample: each frame (1/120 s of this task's clock, the modes' period) averages the gyro, the
// true inertial rate and the az rate request in force over the same ticks, and compares them.
//   - az rate error (gyro and true) over every frame of a scan from a start fixed in advance: the
//     end of the approach (the first frame inside the scan's range) plus warmup_half_scans half
//     periods T/2 of the scan commanded; turn-arounds, overshoots beyond an endpoint and region
//     changes are scored like the rest, so a glitch of the law is never left out. Frames whose
//     ticks slipped (real time) are counted apart, and so are frames in which the modes had no
//     pointing solution. The error between turn-arounds alone is reported too;
//   - gyro noise (gyro minus truth), peak rate, scan period from the direction changes;
//   - RW speed extremes, the RW speed ring-down after scan -> stop (for the E5 check);
//   - elevation steps: settled error, settle time, slew rate.
// It also keeps a frame-rate trace for the figures (preallocated at start).
#include <vector>

#include <gondola/msg/azimuth.h>
#include <gondola/msg/closed_loop.h>
#include <gondola/msg/elevation.h>
#include <gondola/msg/modes.h>
#include <gondola/msg/sim.h>

#include "runtime/component.hpp"
#include "sim/closed_loop/pointing_score.hpp"

namespace gondola::closed_loop {

// One frame of the run, for figures (floats: an hour at 120 Hz stays small).
struct TraceFrame {
  float t_s;
  float rate_request_dps, rate_gyro_dps, rate_true_dps;
  float az_deg;
  float rw_speed_dps;
  float el_request_deg, el_deg;
  uint8_t mode, region;
  bool turn_around, scored;
  float pointing_az_err_arcmin;  // the pointing solution minus truth (nan: none valid)
  float pointing_az_sigma_arcmin;  // the solution's own 1-sigma
  float bias_estimate_dph, bias_true_dph;  // the yaw gyro bias, estimated and true
};

struct ElStep {
  double t_s;         // when the request changed
  double from_deg, to_deg;
  double arrived_s;   // first time the drive reported arrival (nan: never)
  double settled_err_deg;  // |true el - request| at the end of the step (before the next or the end)
  double slew_rate_dps;    // |to - from| / time from first motion to within 0.1 deg (nan: too short)
  double settle_time_s;    // from the request to within kElStepLandedDeg for good (nan: not yet)
};

// docs/control-system.md §6: an elevation step has landed within 4 encoder counts (0.02 deg; 4
// counts of 0.0055 deg are 0.022 deg, the bar is the paper's 0.02).
inline constexpr double kElStepLandedDeg = 0.02;
// A change of the elevation request smaller than this is not scored as a step (a fifth of an
// encoder count; the smallest step any mode commands is far larger).
inline constexpr double kSmallestElStepDeg = 0.001;

class ClosedLoopScorer final : public Component {
 public:
  explicit ClosedLoopScorer(std::string name);

  Input<msg::PlantTruth> truth{*this, "truth", 1'000'000};
  Input<msg::GyroSample> gyro{*this, "gyro", 20'000'000};
  Input<msg::AzRateRequest> az_request{*this, "az_request", 100'000'000};
  Input<msg::ModeStatus> mode_status{*this, "mode_status", 100'000'000};
  Input<msg::ElevationRequest> el_request{*this, "el_request", 100'000'000};
  Input<msg::ElevationStatus> el_status{*this, "el_status", 100'000'000};
  // The flight side's pointing solution, scored against truth at the instant it is for.
  Input<msg::PointingSolution> pointing{*this, "pointing", 100'000'000};
  Output<msg::LoopScore> score{*this, "score"};

  bool simulation_side() const override { return true; }
  PointingErrorStats pointing_stats() const { return pointing_score_.stats(); }

  const std::vector<TraceFrame>& trace() const { return trace_; }
  const std::vector<ElStep>& el_steps() const { return steps_; }
  // RW speed from the first scan -> stop transition on (t_s, dps), for the ring-down fit.
  const std::vector<double>& stop_t_s() const { return stop_t_; }
  const std::vector<double>& stop_rw_speed_dps() const { return stop_rw_; }
  const std::vector<double>& stop_gondola_rate_dps() const { return stop_rate_; }  // true, frame mean
  std::vector<double> half_scan_times_s() const { return half_scan_times_; }
  void report(MetricSink& sink) const override;

 protected:
  void on_start() override;
  void on_step(const Tick& tick) override;

 private:
  void close_frame(const Tick& tick);
  void track_elevation(double t_s);
  void track_pointing(const Tick& tick);

  int warmup_half_scans_;
  double max_trace_s_, frame_rate_hz_, score_rate_hz_, stop_window_s_;
  double settle_tolerance_deg_;
  double pointing_warmup_s_;

  PointingScore pointing_score_;
  double first_valid_solution_s_ = -1.0;
  double pointing_az_err_arcmin_ = 0.0, pointing_az_sigma_arcmin_ = 0.0, pointing_az_sigma_max_arcmin_ = 0.0;
  bool pointing_err_known_ = false;
  double bias_estimate_dph_ = 0.0, bias_true_dph_ = 0.0;

  // Frame accumulators.
  bool in_frame_ = false;
  double frame_gyro_sum_ = 0, frame_true_sum_ = 0;
  uint64_t frame_n_ = 0;
  int64_t frame_end_ns_ = 0;
  double frame_request_sum_ = 0, frame_request_ = 0;  // the request in force, summed over the frame's ticks; mean
  uint8_t frame_region_ = 0;  // the scan region the modes gave with this frame's requests
  bool frame_mixed_ = false;  // the region changed within the frame

  // Scoring accumulators.
  double err_sq_ = 0, err_true_sq_ = 0, noise_sq_ = 0;
  uint64_t scored_ = 0;
  double between_turns_err_sq_ = 0;  // of the scored frames inside the scan, away from turn-arounds
  uint64_t between_turns_ = 0;
  double whole_periods_err_sq_ = 0;  // err_sq_ and scored_ at the last whole period scored
  uint64_t whole_periods_n_ = 0, turns_scored_ = 0;
  double approach_end_s_ = -1, score_from_s_ = -1;  // < 0: not yet known
  uint64_t irregular_ = 0;  // scanning frames of far from one period's gyro samples (slipped ticks)
  uint64_t interrupted_ = 0;  // scanning frames whose request carried no region (the modes held the rate at 0)
  double peak_rate_ = 0, rw_max_abs_ = 0;
  uint32_t last_half_scans_ = 0;
  uint8_t last_mode_ = 0;
  bool scanning_ = false;
  std::vector<double> half_scan_times_;

  // Stop ring-down.
  bool stop_recording_ = false, stop_done_ = false;
  double stop_start_s_ = 0;
  std::vector<double> stop_t_, stop_rw_, stop_rate_;

  // Elevation steps.
  bool el_known_ = false;
  double el_req_ = 0;
  bool moving_seen_ = false;
  double motion_start_s_ = 0;
  std::vector<ElStep> steps_;

  std::vector<TraceFrame> trace_;
  uint64_t frames_ = 0, next_score_frame_ = 0;
  msg::LoopScore score_out_;
};

}  // namespace gondola::closed_loop

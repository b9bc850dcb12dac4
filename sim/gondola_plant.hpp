#pragma once
// GondolaPlant: the simulated gondola for closed-loop runs on simulated time. It reads the
// drive commands, integrates the hybrid model (plant_model.hpp) from its last time to each tick
// with the commands held, and writes what the sensors and drives would report, plus the truth.
// It runs on the 13 kHz task, next to the RW loop. README.md has the model and the parameters.
#include <gondola/msg/azimuth.h>
#include <gondola/msg/elevation.h>
#include <gondola/msg/modes.h>
#include <gondola/msg/pivot.h>
#include <gondola/msg/pointing.h>
#include <gondola/msg/sim.h>

#include <memory>
#include <optional>

#include "runtime/component.hpp"
#include "sim/gyro_model.hpp"
#include "sim/plant_integrator.hpp"
#include "sim/plant_model.hpp"
#include "sim/rng.hpp"
#include "sim/fix_sensor_model.hpp"

namespace gondola::sim {

class GondolaPlant final : public Component {
 public:
  explicit GondolaPlant(std::string name);
  ~GondolaPlant() override;

  // Commands. A missing or stale command is the drive switched off (zero current, no pulses,
  // no power, brake engaged); stale limits can be overridden per connection.
  Input<msg::RwCommand> rw_command{*this, "rw_command", 1'000'000};
  Input<msg::PivotCommand> pivot_command{*this, "pivot_command", 50'000'000};
  Input<msg::ElevationPulseCommand> el_command{*this, "el_command", 50'000'000};

  // Sensors: the gyro is written every tick (its output held between samples, as the 13 kHz DSP
  // sees it); the drive read-backs, encoders and pointing at readout_rate_hz.
  Output<msg::GyroSample> gyro{*this, "gyro"};
  Output<msg::RwState> rw_state{*this, "rw_state"};
  Output<msg::PivotState> pivot_state{*this, "pivot_state"};
  Output<msg::ElevationEncoders> encoders{*this, "encoders"};
  // The gyros integrated (at readout_rate_hz), the two star cameras' solutions and the DGPS
  // azimuth (when each delivers one): what the pointing solution (components/pointing/) builds on.
  Output<msg::GyroAngles> gyro_angles{*this, "gyro_angles"};
  Output<msg::StarCameraSolution> star_camera_0{*this, "star_camera_0"};
  Output<msg::StarCameraSolution> star_camera_1{*this, "star_camera_1"};
  Output<msg::AzimuthFix> dgps{*this, "dgps"};
  // The true az/el and rates, and the whole true state: truth outputs, which a flight component
  // may read only in a deployment declared ideal_knowledge (runtime/assembly.cpp checks).
  Output<msg::PointingSolution> pointing{*this, "pointing"};
  Output<msg::PlantTruth> truth{*this, "truth"};

  bool simulation_side() const override { return true; }

  void report(MetricSink& sink) const override;

  // For tests and benchmarks.
  const StateVector& state() const { return y_; }
  const PlantModel& model() const { return model_; }
  const PlantForces& forces() const { return forces_; }
  double time_s() const { return t_s_; }
  IntegratorStats integrator_stats() const;

 protected:
  void on_start() override;
  void on_step(const Tick& tick) override;
  bool check_parameters(Reason& reason) const override;
  void on_parameters_changed() override;

 private:
  // Parameters (gondola_plant_parameters.cpp declares them with units, ranges and defaults).
  struct Settings {
    PlantIntegratorKind integrator;
    int fast_substeps;
    int64_t wind_seed, gyro_seed;
    int truth_every_ticks;
    double reference_rtol;
    double gondola_inertia_kgm2, rw_inertia_kgm2, rw_amps_per_volt, rw_drive_peak_a, rw_motor_peak_a;
    double rw_kt_nm_per_a, rw_kb_v_per_rad_s, rw_resistance_ohm, bus_voltage_v;
    double rw_friction_nm, rw_viscous_nm_per_dps, rw_friction_smoothing_dps;
    double pivot_amps_per_volt, pivot_rpm_per_volt, pivot_time_constant_s, pivot_drive_peak_a, pivot_motor_peak_a;
    double pivot_kt_nm_per_a, pivot_kb_v_per_rad_s, pivot_resistance_ohm;
    double pivot_static_friction_nm, pivot_rolling_friction_nm, train_bottom_inertia_kgm2, train_stiffness_nm_per_deg;
    double balloon_rate_dps, wind_torque_nm, wind_torque_rms_nm, wind_time_constant_s;
    double az_initial_deg, az_rate_initial_dps, rw_speed_initial_dps, pivot_twist_initial_deg, el_initial_deg;
    double gyro_rate_hz, gyro_arw_deg_per_rt_h, gyro_bias_yaw_dph, gyro_bias_pitch_dph, gyro_bias_roll_dph;
    double gyro_quantum_dps, gyro_bias_walk_dph_per_rt_h, earth_rate_dph, latitude_deg;
    bool star_camera_enabled[2];
    double star_camera_rate_hz, star_camera_latency_s, star_camera_sigma_arcsec, star_camera_max_rate_dps;
    int64_t star_camera_seed;
    bool dgps_enabled;
    double dgps_rate_hz, dgps_latency_s, dgps_sigma_deg;
    int64_t dgps_seed;
    double el_anchor_mm, el_rocker_mm, el_phase_deg, el_retracted_mm, el_stroke_mm;
    double el_pulses_per_rev, el_gear_ratio, el_screw_rev_per_inch, el_max_pulse_hz;
    double el_unbalance_nm, el_static_friction_n, el_backdrive_damping_n_per_mm_s;
    double encoder_deg_per_count, encoder_zero_deg;
    double readout_rate_hz;
  };
  void declare_parameters();
  PlantConstants constants_from(const Settings& s) const;
  GyroConfig gyro_config() const;
  FixSensorConfig star_camera_config(int camera) const;
  FixSensorConfig dgps_config() const;
  void configure_sensors();  // from the parameters: the gyros, the star cameras, the DGPS
  void update_fix_sensors(const Tick& tick);

  void begin(const Tick& tick);
  HeldInputs hold_inputs(const Tick& tick);
  HeldInputs inputs_during_interval(const HeldInputs& now, int64_t interval_ns) const;
  void use_inputs(const HeldInputs& in);
  void note(Discontinuity what);
  void advance(const Tick& tick);
  void write_outputs(const Tick& tick);
  void write_readouts(const Tick& tick);
  void write_truth();
  // One actuator's elevation and dl/dtheta from its length: an acos and a sin/cos each, done again
  // only when the length moved (on most ticks it has not: the steppers run a few frames per step).
  struct ActuatorAngle {
    double length_m = -1.0;
    double deg = 0.0;
    double mm_per_deg = 0.0;
  };
  const ActuatorAngle& angle_of(ActuatorAngle& cache, double length_m) const;
  int32_t encoder_counts(double elevation_deg) const;
  int64_t readout_due_ns(uint64_t n) const;

  Settings s_{};
  PlantModel model_;
  std::unique_ptr<PlantIntegrator> integrator_;
  GyroModel gyro_model_;
  FixSensorModel star_cameras_[2];
  FixSensorModel dgps_;
  Random wind_rng_;

  StateVector y_{};
  PlantForces forces_{};
  ActuatorAngle port_angle_, starboard_angle_;
  bool begun_ = false;
  std::optional<Discontinuity> pending_ = Discontinuity::state;  // for the integrator's next advance
  int64_t t0_ns_ = 0;
  int64_t last_tick_ns_ = 0;
  double t_s_ = 0.0;
  double wind_state_nm_ = 0.0;
  double balloon_az_rad_ = 0.0;
  uint64_t readout_index_ = 0;
  uint64_t ticks_ = 0;
  bool gyro_new_sample_ = false;
  bool rw_stale_ = true, pivot_stale_ = true, el_stale_ = true;

  // Counters for report() and truth.
  uint64_t contact_events_ = 0, integrator_failures_ = 0, event_storms_ = 0;
  uint64_t rw_current_limited_ticks_ = 0, rw_voltage_limited_ticks_ = 0, pivot_limited_ticks_ = 0;
  uint64_t el_stalled_ticks_ = 0, el_backdrive_ticks_ = 0;

  EventLog::Id ev_rw_stale_, ev_pivot_stale_, ev_el_stale_, ev_pivot_mode_, ev_el_pulse_;
  EventLog::Id ev_el_stall_, ev_el_unpowered_brake_, ev_integrator_, ev_event_storm_;

  msg::GyroSample gyro_msg_;
  msg::RwState rw_state_msg_;
  msg::PivotState pivot_state_msg_;
  msg::ElevationEncoders encoders_msg_;
  msg::GyroAngles gyro_angles_msg_;
  msg::StarCameraSolution star_camera_msg_;
  msg::AzimuthFix dgps_msg_;
  msg::PointingSolution pointing_msg_;
  msg::PlantTruth truth_msg_;
};


}  // namespace gondola::sim

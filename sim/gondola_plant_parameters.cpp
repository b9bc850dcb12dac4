// GondolaPlant's parameters: every constant of docs/control-system.md §2-§4 and §7 with its value
// there as the default; "(estimate)" marks engineering estimates and values no source gives.
#include <cmath>
#include <numbers>

#include "sim/gondola_plant.hpp"

namespace gondola::sim {
namespace {
constexpr double kRadPerDeg = std::numbers::pi / 180.0;
constexpr int64_t kSeedMax = 4294967295;
}  // namespace

void GondolaPlant::declare_parameters() {
  using C = Commandable;
  Settings& s = s_;
  // Integration.
  param(s.integrator, {.name = "integrator", .names = {"fast", "reference"}, .default_value = PlantIntegratorKind::fast,
                       .commandable = C::no,
                       .description = "fast: ARKODE ERK RK4, fixed step per tick; reference: CVODE BDF"});
  param(s.fast_substeps, {.name = "fast_substeps", .unit = "", .min = 1, .max = 64, .default_value = 1,
                          .commandable = C::no, .description = "RK4 steps per tick of the fast integrator"});
  param(s.reference_rtol, {.name = "reference_rtol", .unit = "1", .min = 1e-13, .max = 1e-4, .default_value = 1e-12,
                           .commandable = C::no, .description = "relative tolerance of the reference integrator"});

  // Gondola and reaction wheel (docs/control-system.md §2, §7).
  param(s.gondola_inertia_kgm2, {.name = "gondola_inertia_kgm2", .unit = "kg m^2", .min = 100, .max = 1e5,
                                 .default_value = 5000, .commandable = C::no,
                                 .description = "gondola yaw inertia, wheel excluded (estimate; 3000-7000)"});
  param(s.rw_inertia_kgm2, {.name = "rw_inertia_kgm2", .unit = "kg m^2", .min = 1, .max = 1000, .default_value = 44.77,
                            .commandable = C::no, .description = "reaction wheel inertia"});
  param(s.rw_amps_per_volt, {.name = "rw_amps_per_volt", .unit = "A/V", .min = 0, .max = 100, .default_value = 3.6,
                             .commandable = C::no, .description = "RW drive: current request per DAC volt"});
  param(s.rw_drive_peak_a, {.name = "rw_drive_peak_a", .unit = "A", .min = 0, .max = 1000, .default_value = 60,
                            .commandable = C::no, .description = "RW servo drive peak current"});
  param(s.rw_motor_peak_a, {.name = "rw_motor_peak_a", .unit = "A", .min = 0, .max = 1000, .default_value = 40.9,
                            .commandable = C::no, .description = "RW motor peak current"});
  param(s.rw_kt_nm_per_a, {.name = "rw_kt_nm_per_a", .unit = "N m/A", .min = 0.01, .max = 100, .default_value = 2.007,
                           .commandable = C::no, .description = "RW motor torque constant"});
  param(s.rw_kb_v_per_rad_s, {.name = "rw_kb_v_per_rad_s", .unit = "V/(rad/s)", .min = 0, .max = 100,
                              .default_value = 1.639, .commandable = C::no,
                              .description = "RW motor back-EMF constant"});
  param(s.rw_resistance_ohm, {.name = "rw_resistance_ohm", .unit = "ohm", .min = 1e-3, .max = 100,
                              .default_value = 0.6857, .commandable = C::no,
                              .description = "RW motor winding resistance"});
  param(s.bus_voltage_v, {.name = "bus_voltage_v", .unit = "V", .min = 1, .max = 1000, .default_value = 28,
                          .commandable = C::no, .description = "drive bus voltage, both motors (estimate)"});
  param(s.rw_friction_nm, {.name = "rw_friction_nm", .unit = "N m", .min = 0, .max = 100, .default_value = 0.05,
                           .commandable = C::no, .description = "wheel bearing Coulomb friction (estimate)"});
  param(s.rw_viscous_nm_per_dps, {.name = "rw_viscous_nm_per_dps", .unit = "N m/(deg/s)", .min = 0, .max = 10,
                                  .default_value = 1e-5, .commandable = C::no,
                                  .description = "wheel bearing viscous friction (estimate)"});
  param(s.rw_friction_smoothing_dps, {.name = "rw_friction_smoothing_dps", .unit = "deg/s", .min = 1e-6, .max = 100,
                                      .default_value = 0.05, .commandable = C::no,
                                      .description = "speed over which the wheel's Coulomb friction changes sign "
                                                     "(tanh)"});

  // Pivot and flight train (docs/control-system.md §3, §7).
  param(s.pivot_amps_per_volt, {.name = "pivot_amps_per_volt", .unit = "A/V", .min = 0, .max = 100, .default_value = 4,
                                .commandable = C::no,
                                .description =
             "pivot drive, torque mode: current per DAC volt (estimate: 5 V <-> 20 A peak; not a published number)"});
  param(s.pivot_rpm_per_volt, {.name = "pivot_rpm_per_volt", .unit = "rpm/V", .min = 0, .max = 1000,
                               .default_value = 33, .commandable = C::no,
                               .description = "pivot drive, velocity mode: rotor speed per DAC volt"});
  param(s.pivot_time_constant_s, {.name = "pivot_time_constant_s", .unit = "s", .min = 1e-3, .max = 10,
                                  .default_value = 0.05, .commandable = C::no,
                                  .description = "pivot velocity servo time constant (estimate)"});
  param(s.pivot_drive_peak_a, {.name = "pivot_drive_peak_a", .unit = "A", .min = 0, .max = 1000, .default_value = 20,
                               .commandable = C::no, .description = "pivot servo drive peak current"});
  param(s.pivot_motor_peak_a, {.name = "pivot_motor_peak_a", .unit = "A", .min = 0, .max = 1000, .default_value = 25.76,
                               .commandable = C::no, .description = "pivot motor peak current"});
  param(s.pivot_kt_nm_per_a, {.name = "pivot_kt_nm_per_a", .unit = "N m/A", .min = 0.01, .max = 100,
                              .default_value = 3.178, .commandable = C::no,
                              .description = "pivot motor torque constant"});
  param(s.pivot_kb_v_per_rad_s, {.name = "pivot_kb_v_per_rad_s", .unit = "V/(rad/s)", .min = 0, .max = 100,
                                 .default_value = 2.595, .commandable = C::no,
                                 .description = "pivot motor back-EMF constant"});
  param(s.pivot_resistance_ohm, {.name = "pivot_resistance_ohm", .unit = "ohm", .min = 1e-3, .max = 100,
                                 .default_value = 1.7, .commandable = C::no,
                                 .description = "pivot motor winding resistance"});
  param(s.pivot_static_friction_nm, {.name = "pivot_static_friction_nm", .unit = "N m", .min = 0, .max = 100,
                                     .default_value = 3, .commandable = C::no,
                                     .description = "pivot bearing static friction (estimate)"});
  param(s.pivot_rolling_friction_nm, {.name = "pivot_rolling_friction_nm", .unit = "N m", .min = 0, .max = 100,
                                      .default_value = 2, .commandable = C::no,
                                      .description = "pivot bearing rolling friction (estimate)"});
  param(s.train_bottom_inertia_kgm2, {.name = "train_bottom_inertia_kgm2", .unit = "kg m^2", .min = 1e-3, .max = 1e4,
                                      .default_value = 1, .commandable = C::no,
                                      .description = "inertia between the spring and the pivot: rotor, shaft, lowest "
                                                     "train (estimate)"});
  param(s.train_stiffness_nm_per_deg, {.name = "train_stiffness_nm_per_deg", .unit = "N m/deg", .min = 0, .max = 100,
                                       .default_value = 0.4, .commandable = C::no,
                                       .description = "flight-train torsion spring k (0: none, for tests)"});
  param(s.balloon_rate_dps, {.name = "balloon_rate_dps", .unit = "deg/s", .min = -10, .max = 10, .default_value = 0.3,
                             .description = "rotation of the flight train's top (+az; estimate: a turn in 20 min; 0 = "
                                            "none)"});
  param(s.wind_torque_nm, {.name = "wind_torque_nm", .unit = "N m", .min = -100, .max = 100, .default_value = 0,
                           .description = "constant disturbance torque on the gondola (+az)"});
  param(s.wind_torque_rms_nm, {.name = "wind_torque_rms_nm", .unit = "N m", .min = 0, .max = 100, .default_value = 0,
                               .description = "RMS of a first-order Gauss-Markov disturbance torque"});
  param(s.wind_time_constant_s, {.name = "wind_time_constant_s", .unit = "s", .min = 0.01, .max = 1e5,
                                 .default_value = 30, .description = "correlation time of the disturbance torque"});
  param(s.wind_seed, {.name = "wind_seed", .unit = "", .min = 0, .max = kSeedMax, .default_value = 2,
                      .commandable = C::no, .description = "seed of the disturbance torque"});

  // Initial state.
  param(s.az_initial_deg, {.name = "az_initial_deg", .unit = "deg", .min = 0, .max = 360, .default_value = 0,
                           .commandable = C::no, .description = "gondola azimuth at start"});
  param(s.az_rate_initial_dps, {.name = "az_rate_initial_dps", .unit = "deg/s", .min = -50, .max = 50,
                                .default_value = 0, .commandable = C::no, .description = "gondola az rate at start"});
  param(s.rw_speed_initial_dps, {.name = "rw_speed_initial_dps", .unit = "deg/s", .min = -3000, .max = 3000,
                                 .default_value = 0, .commandable = C::no,
                                 .description = "wheel speed omega_RW at start"});
  param(s.pivot_twist_initial_deg, {.name = "pivot_twist_initial_deg", .unit = "deg", .min = -1e5, .max = 1e5,
                                    .default_value = 0, .commandable = C::no,
                                    .description = "flight-train twist theta_piv at start"});
  param(s.el_initial_deg, {.name = "el_initial_deg", .unit = "deg", .min = 0, .max = 90, .default_value = 40,
                           .commandable = C::no, .description = "elevation of both sides at start"});

  // Gyros (docs/control-system.md §7).
  param(s.gyro_rate_hz, {.name = "gyro_rate_hz", .unit = "Hz", .min = 1, .max = 13000, .default_value = 1000,
                         .commandable = C::no, .description = "gyro output rate (estimate; 100 Hz or 1 kHz)"});
  param(s.gyro_arw_deg_per_rt_h, {.name = "gyro_arw_deg_per_rt_h", .unit = "deg/sqrt(h)", .min = 0, .max = 10,
                                  .default_value = 0.067, .description = "gyro angle random walk (estimate)"});
  param(s.gyro_bias_yaw_dph, {.name = "gyro_bias_yaw_dph", .unit = "deg/h", .min = -100, .max = 100, .default_value = 1,
                              .description = "yaw gyro bias (estimate)"});
  param(s.gyro_bias_pitch_dph, {.name = "gyro_bias_pitch_dph", .unit = "deg/h", .min = -100, .max = 100,
                                .default_value = 1, .description = "pitch gyro bias (estimate)"});
  param(s.gyro_bias_roll_dph, {.name = "gyro_bias_roll_dph", .unit = "deg/h", .min = -100, .max = 100,
                               .default_value = 1, .description = "roll gyro bias (estimate)"});
  param(s.gyro_quantum_dps, {.name = "gyro_quantum_dps", .unit = "deg/s", .min = 0, .max = 1, .default_value = 1e-4,
                             .commandable = C::no, .description = "gyro output resolution, 0 = none (estimate)"});
  param(s.gyro_bias_walk_dph_per_rt_h,
        {.name = "gyro_bias_walk_dph_per_rt_h", .unit = "deg/h/sqrt(h)", .min = 0, .max = 100, .default_value = 0.05,
         .commandable = C::no,
         .description = "bias instability of each gyro as a random walk: its bias's spread after an hour (estimate "
                        "for a navigation-grade fibre-optic gyro)"});
  param(s.gyro_seed, {.name = "gyro_seed", .unit = "", .min = 0, .max = kSeedMax, .default_value = 1,
                      .commandable = C::no, .description = "seed of the gyro noise"});
  param(s.earth_rate_dph, {.name = "earth_rate_dph", .unit = "deg/h", .min = 0, .max = 20, .default_value = 15.04,
                           .commandable = C::no, .description = "Earth rotation rate"});
  param(s.latitude_deg, {.name = "latitude_deg", .unit = "deg", .min = -90, .max = 90, .default_value = -77.85,
                         .commandable = C::no, .description = "latitude (+ north; default McMurdo)"});

  // Elevation (docs/control-system.md §4, §7).
  param(s.el_anchor_mm, {.name = "el_anchor_mm", .unit = "mm", .min = 1, .max = 1e4, .default_value = 1207.79,
                         .commandable = C::no, .description = "L_C: elevation axis to actuator anchor"});
  param(s.el_rocker_mm, {.name = "el_rocker_mm", .unit = "mm", .min = 1, .max = 1e4, .default_value = 400,
                         .commandable = C::no, .description = "L_R: rocker arm"});
  param(s.el_phase_deg, {.name = "el_phase_deg", .unit = "deg", .min = 0, .max = 180, .default_value = 103.3,
                         .commandable = C::no,
                         .description = "phi_0 in l = sqrt(L_C^2 + L_R^2 - 2 L_C L_R cos(phi_0 - theta))"});
  param(s.el_retracted_mm, {.name = "el_retracted_mm", .unit = "mm", .min = 1, .max = 1e4, .default_value = 978.94,
                            .commandable = C::no, .description = "actuator length fully retracted (56.4 deg)"});
  param(s.el_stroke_mm, {.name = "el_stroke_mm", .unit = "mm", .min = 1, .max = 1e4, .default_value = 304.8,
                         .commandable = C::no, .description = "actuator stroke"});
  param(s.el_pulses_per_rev, {.name = "el_pulses_per_rev", .unit = "1", .min = 1, .max = 1e6, .default_value = 5000,
                              .commandable = C::no, .description = "stepper pulses per motor revolution"});
  param(s.el_gear_ratio, {.name = "el_gear_ratio", .unit = "1", .min = 0.01, .max = 1e3, .default_value = 7,
                          .commandable = C::no, .description = "motor revolutions per screw revolution"});
  param(s.el_screw_rev_per_inch, {.name = "el_screw_rev_per_inch", .unit = "1/in", .min = 0.01, .max = 1e3,
                                  .default_value = 5, .commandable = C::no,
                                  .description = "screw revolutions per inch of travel"});
  param(s.el_max_pulse_hz, {.name = "el_max_pulse_hz", .unit = "Hz", .min = 1, .max = 1e6, .default_value = 10000,
                            .commandable = C::no,
                            .description = "pulse rate above which the stepper stalls (estimate)"});
  param(s.el_unbalance_nm, {.name = "el_unbalance_nm", .unit = "N m", .min = -1e4, .max = 1e4, .default_value = 50,
                            .commandable = C::no,
                            .description = "unbalanced torque lowering the elevation at 0 deg, times cos(el) "
                                           "(estimate)"});
  param(s.el_static_friction_n, {.name = "el_static_friction_n", .unit = "N", .min = 0, .max = 1e5, .default_value = 40,
                                 .commandable = C::no,
                                 .description = "actuator static friction against back-driving (estimate)"});
  param(s.el_backdrive_damping_n_per_mm_s, {.name = "el_backdrive_damping_n_per_mm_s", .unit = "N/(mm/s)", .min = 1e-3,
                                            .max = 1e6, .default_value = 20, .commandable = C::no,
                                            .description = "force per back-driving speed of an unpowered, unbraked "
                                                           "actuator (estimate)"});
  param(s.encoder_deg_per_count, {.name = "encoder_deg_per_count", .unit = "deg", .min = 1e-6, .max = 1,
                                  .default_value = 0.0055, .commandable = C::no,
                                  .description = "elevation encoder resolution (16 bit)"});
  param(s.encoder_zero_deg, {.name = "encoder_zero_deg", .unit = "deg", .min = -360, .max = 360, .default_value = 0,
                             .commandable = C::no, .description = "elevation at encoder count 0"});

  // Outputs.
  // Star cameras (estimates: docs/pointing.md).
  for (int camera = 0; camera < 2; ++camera)
    param(s.star_camera_enabled[camera],
          {.name = camera == 0 ? "star_camera_0_enabled" : "star_camera_1_enabled", .default_value = true,
           .description = "the star camera takes images and solves them (false: a failed camera, no solution)"});
  param(s.star_camera_rate_hz, {.name = "star_camera_rate_hz", .unit = "Hz", .min = 0.01, .max = 100, .default_value = 1,
                                .commandable = C::no,
                                .description = "exposures per second of each star camera; the two are half a "
                                               "period apart (estimate)"});
  param(s.star_camera_latency_s, {.name = "star_camera_latency_s", .unit = "s", .min = 0, .max = 5,
                                  .default_value = 0.1, .commandable = C::no,
                                  .description = "from the middle of an exposure to its solution (estimate)"});
  param(s.star_camera_sigma_arcsec, {.name = "star_camera_sigma_arcsec", .unit = "arcsec", .min = 0, .max = 3600,
                                     .default_value = 5, .commandable = C::no,
                                     .description = "1-sigma of a solution, each axis on the sky (estimate)"});
  param(s.star_camera_max_rate_dps, {.name = "star_camera_max_rate_dps", .unit = "deg/s", .min = 0, .max = 30,
                                     .default_value = 1, .commandable = C::no,
                                     .description = "fastest turn at which the stars do not smear too much to "
                                                    "solve (estimate; the scan gives solutions near its turn-arounds)"});
  param(s.star_camera_seed, {.name = "star_camera_seed", .unit = "", .min = 0, .max = kSeedMax, .default_value = 3,
                             .commandable = C::no, .description = "seed of the star cameras' noise"});

  // Differential GPS (estimates: docs/pointing.md).
  param(s.dgps_enabled, {.name = "dgps_enabled", .default_value = true,
                         .description = "the DGPS has lock and gives an azimuth (false: a dropout)"});
  param(s.dgps_rate_hz, {.name = "dgps_rate_hz", .unit = "Hz", .min = 0.01, .max = 100, .default_value = 5,
                         .commandable = C::no, .description = "DGPS azimuth solutions per second (estimate)"});
  param(s.dgps_latency_s, {.name = "dgps_latency_s", .unit = "s", .min = 0, .max = 5, .default_value = 0.1,
                           .commandable = C::no,
                           .description = "from the instant a DGPS azimuth is for to its sample (estimate)"});
  param(s.dgps_sigma_deg, {.name = "dgps_sigma_deg", .unit = "deg", .min = 0, .max = 10, .default_value = 0.1,
                           .commandable = C::no,
                           .description = "1-sigma of a DGPS azimuth (estimate for a baseline of a few metres)"});
  param(s.dgps_seed, {.name = "dgps_seed", .unit = "", .min = 0, .max = kSeedMax, .default_value = 5,
                      .commandable = C::no, .description = "seed of the DGPS noise"});

  param(s.readout_rate_hz, {.name = "readout_rate_hz", .unit = "Hz", .min = 1, .max = 13000, .default_value = 120,
                            .commandable = C::no, .description = "rate of rw_state, pivot_state, encoders, pointing"});
  param(s.truth_every_ticks, {.name = "truth_every_ticks", .unit = "ticks", .min = 1, .max = 1000000,
                              .default_value = 1, .commandable = C::no, .description = "write truth every n-th tick"});
}

PlantConstants GondolaPlant::constants_from(const Settings& s) const {
  PlantConstants c;
  YawConstants& y = c.yaw;
  y.gondola_inertia_kgm2 = s.gondola_inertia_kgm2;
  y.wheel_inertia_kgm2 = s.rw_inertia_kgm2;
  y.wheel_motor = MotorDrive{s.rw_kt_nm_per_a, s.rw_kb_v_per_rad_s, s.rw_resistance_ohm,
                             std::fmin(s.rw_drive_peak_a, s.rw_motor_peak_a), s.bus_voltage_v};
  y.wheel_coulomb_nm = s.rw_friction_nm;
  y.wheel_smoothing_rad_s = s.rw_friction_smoothing_dps * kRadPerDeg;
  y.wheel_viscous_nm_per_rad_s = s.rw_viscous_nm_per_dps / kRadPerDeg;
  y.pivot_motor = MotorDrive{s.pivot_kt_nm_per_a, s.pivot_kb_v_per_rad_s, s.pivot_resistance_ohm,
                             std::fmin(s.pivot_drive_peak_a, s.pivot_motor_peak_a), s.bus_voltage_v};
  y.pivot_time_constant_s = s.pivot_time_constant_s;
  y.pivot_static_nm = s.pivot_static_friction_nm;
  y.pivot_rolling_nm = s.pivot_rolling_friction_nm;
  y.bottom_inertia_kgm2 = s.train_bottom_inertia_kgm2;
  y.stiffness_nm_per_rad = s.train_stiffness_nm_per_deg / kRadPerDeg;

  ElevationConstants& e = c.el;
  e.geometry = ElevationGeometry{s.el_anchor_mm, s.el_rocker_mm, s.el_phase_deg};
  e.travel_per_pulse_m = 0.0254 / (s.el_pulses_per_rev * s.el_gear_ratio * s.el_screw_rev_per_inch);
  e.min_length_m = s.el_retracted_mm / 1000.0;
  e.max_length_m = (s.el_retracted_mm + s.el_stroke_mm) / 1000.0;
  e.max_pulse_hz = s.el_max_pulse_hz;
  e.unbalance_nm = s.el_unbalance_nm;
  e.static_friction_n = s.el_static_friction_n;
  e.backdrive_damping_n_per_m_s = s.el_backdrive_damping_n_per_mm_s * 1000.0;
  return c;
}

GyroConfig GondolaPlant::gyro_config() const {
  GyroConfig g;
  g.rate_hz = s_.gyro_rate_hz;
  g.arw_deg_per_rt_h = s_.gyro_arw_deg_per_rt_h;
  g.bias_yaw_dph = s_.gyro_bias_yaw_dph;
  g.bias_pitch_dph = s_.gyro_bias_pitch_dph;
  g.bias_roll_dph = s_.gyro_bias_roll_dph;
  g.quantum_dps = s_.gyro_quantum_dps;
  g.bias_walk_dph_per_rt_h = s_.gyro_bias_walk_dph_per_rt_h;
  g.earth_rate_dph = s_.earth_rate_dph;
  g.latitude_deg = s_.latitude_deg;
  g.seed = static_cast<uint64_t>(s_.gyro_seed);
  return g;
}

FixSensorConfig GondolaPlant::star_camera_config(int camera) const {
  FixSensorConfig c;
  c.enabled = s_.star_camera_enabled[camera];
  c.rate_hz = s_.star_camera_rate_hz;
  c.phase_s = camera * 0.5 / s_.star_camera_rate_hz;
  c.latency_s = s_.star_camera_latency_s;
  c.sigma_arcsec = s_.star_camera_sigma_arcsec;
  c.max_rate_dps = s_.star_camera_max_rate_dps;
  c.seed = static_cast<uint64_t>(s_.star_camera_seed) * 2 + static_cast<uint64_t>(camera);
  return c;
}

FixSensorConfig GondolaPlant::dgps_config() const {
  FixSensorConfig c;
  c.enabled = s_.dgps_enabled;
  c.rate_hz = s_.dgps_rate_hz;
  c.latency_s = s_.dgps_latency_s;
  c.sigma_arcsec = s_.dgps_sigma_deg * 3600.0;
  c.sigma_on_sky = false;
  c.max_rate_dps = 1e9;  // a heading needs no still image
  c.seed = static_cast<uint64_t>(s_.dgps_seed);
  return c;
}

bool GondolaPlant::check_parameters(Reason& reason) const {
  const Settings& s = s_;
  if (s.pivot_static_friction_nm < s.pivot_rolling_friction_nm) {
    format_text(reason, "pivot_static_friction_nm (%g) must be >= pivot_rolling_friction_nm (%g)",
                s.pivot_static_friction_nm, s.pivot_rolling_friction_nm);
    return false;
  }
  // Each fix sensor holds one measurement until it is delivered: it must arrive before the next.
  if (s.star_camera_latency_s * s.star_camera_rate_hz > 1.0 || s.dgps_latency_s * s.dgps_rate_hz > 1.0) {
    format_text(reason, "a star camera's or the DGPS's latency (%g s, %g s) must not exceed its period (1/%g Hz, 1/%g Hz)",
                s.star_camera_latency_s, s.dgps_latency_s, s.star_camera_rate_hz, s.dgps_rate_hz);
    return false;
  }
  const double shortest = std::fabs(s.el_anchor_mm - s.el_rocker_mm), longest = s.el_anchor_mm + s.el_rocker_mm;
  if (s.el_retracted_mm < shortest || s.el_retracted_mm + s.el_stroke_mm > longest) {
    format_text(reason, "actuator stroke %g..%g mm does not fit the geometry: lengths must lie in %g..%g mm",
                s.el_retracted_mm, s.el_retracted_mm + s.el_stroke_mm, shortest, longest);
    return false;
  }
  const ElevationGeometry g{s.el_anchor_mm, s.el_rocker_mm, s.el_phase_deg};
  const double highest = g.elevation_deg(s.el_retracted_mm), lowest = g.elevation_deg(s.el_retracted_mm + s.el_stroke_mm);
  if (s.el_initial_deg < lowest - 1e-9 || s.el_initial_deg > highest + 1e-9) {
    format_text(reason, "el_initial_deg (%g) lies outside the actuators' reach, %.3f..%.3f deg", s.el_initial_deg,
                lowest, highest);
    return false;
  }
  return true;
}

}  // namespace gondola::sim

#include "sim/gondola_plant.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include "runtime/registry.hpp"
#include "sky/angles.hpp"

namespace gondola::sim {
namespace {
constexpr double kRadPerDeg = std::numbers::pi / 180.0;
constexpr double kDegPerRad = 180.0 / std::numbers::pi;
constexpr double kDacFullScaleV = 5.0;
constexpr double kDacFullScaleCounts = 32767.0;
constexpr int kEncoderCounts = 65536;  // 16-bit absolute encoders
// Stick/slip events one tick may handle; more means a chattering contact (reported, then the
// tick finishes at the next one).
constexpr int kMaxEventsPerTick = 16;

double dac_volts(int16_t counts) { return static_cast<double>(counts) / kDacFullScaleCounts * kDacFullScaleV; }
}  // namespace

GondolaPlant::GondolaPlant(std::string name) : Component(std::move(name)) {
  declare_parameters();
  pointing.mark_truth();
  truth.mark_truth();
  ev_rw_stale_ = events().declare("rw_command_stale", Severity::warning);
  ev_pivot_stale_ = events().declare("pivot_command_stale", Severity::warning);
  ev_el_stale_ = events().declare("el_command_stale", Severity::warning);
  ev_pivot_mode_ = events().declare("pivot_mode_invalid", Severity::warning);
  ev_el_pulse_ = events().declare("el_pulse_invalid", Severity::warning);
  ev_el_stall_ = events().declare("el_stepper_stalled", Severity::warning);
  ev_el_unpowered_brake_ = events().declare("el_brake_released_unpowered", Severity::warning);
  ev_integrator_ = events().declare("integrator_failure", Severity::fatal);
  ev_event_storm_ = events().declare("contact_event_storm", Severity::warning);
}

GondolaPlant::~GondolaPlant() = default;

void GondolaPlant::on_parameters_changed() {
  model_.constants = constants_from(s_);
  configure_sensors();
  port_angle_ = starboard_angle_ = ActuatorAngle{};  // the geometry may have changed
  note(Discontinuity::state);  // the right-hand side changed, the contact functions may have
}

IntegratorStats GondolaPlant::integrator_stats() const { return integrator_ ? integrator_->stats() : IntegratorStats{}; }

void GondolaPlant::on_start() {
  // Everything that allocates happens here, never in a step.
  model_.constants = constants_from(s_);
  model_.inputs = HeldInputs{};
  model_.contact = PivotContact::stuck;
  integrator_ = s_.integrator == PlantIntegratorKind::reference ? make_reference_integrator(model_, s_.reference_rtol)
                                                                : make_fast_integrator(model_, s_.fast_substeps);
  configure_sensors();
  wind_rng_.reseed(static_cast<uint64_t>(s_.wind_seed));
  const ElevationGeometry& geometry = model_.constants.el.geometry;
  y_ = StateVector{};
  y_[kAzimuth] = s_.az_initial_deg * kRadPerDeg;
  y_[kGondolaRate] = s_.az_rate_initial_dps * kRadPerDeg;
  y_[kWheelSpeed] = s_.rw_speed_initial_dps * kRadPerDeg;
  y_[kTwist] = s_.pivot_twist_initial_deg * kRadPerDeg;
  y_[kPortLength] = y_[kStarboardLength] = geometry.length_mm(s_.el_initial_deg) / 1000.0;
  model_.clamp_lengths(y_.data());
  port_angle_ = starboard_angle_ = ActuatorAngle{};
  integrator_->prepare(y_);
  begun_ = false;
  note(Discontinuity::state);
  t_s_ = 0.0;
  wind_state_nm_ = 0.0;
  balloon_az_rad_ = 0.0;
  readout_index_ = 0;
  ticks_ = 0;
  rw_stale_ = pivot_stale_ = el_stale_ = true;
  contact_events_ = integrator_failures_ = event_storms_ = 0;
  rw_current_limited_ticks_ = rw_voltage_limited_ticks_ = pivot_limited_ticks_ = 0;
  el_stalled_ticks_ = el_backdrive_ticks_ = 0;
}

void GondolaPlant::note(Discontinuity what) {
  if (!pending_ || what == Discontinuity::state) pending_ = what;
}

HeldInputs GondolaPlant::hold_inputs(const Tick& tick) {
  HeldInputs in;
  // Reaction wheel: DAC volts -> current request (3.6 A/V); disabled or stale = drive off.
  const bool rw_stale = rw_command.stale();
  if (rw_stale && !rw_stale_) events().raise(ev_rw_stale_, "rw_command stale: wheel drive off");
  rw_stale_ = rw_stale;
  if (!rw_stale && rw_command->enabled())
    in.wheel_current_request_a = dac_volts(rw_command->dac_counts()) * s_.rw_amps_per_volt;

  // Pivot: velocity mode, DAC volts -> rotor speed (33 rpm/V); torque mode, -> current.
  const bool pivot_stale = pivot_command.stale();
  if (pivot_stale && !pivot_stale_) events().raise(ev_pivot_stale_, "pivot_command stale: pivot drive off");
  pivot_stale_ = pivot_stale;
  if (!pivot_stale) {
    const double volts = dac_volts(pivot_command->dac_counts());
    if (pivot_command->mode() == 0) {
      in.pivot_drive = PivotDrive::velocity;
      in.pivot_speed_request_rad_s = volts * s_.pivot_rpm_per_volt * 2.0 * std::numbers::pi / 60.0;
    } else if (pivot_command->mode() == 1) {
      in.pivot_drive = PivotDrive::torque;
      in.pivot_current_request_a = volts * s_.pivot_amps_per_volt;
    } else {
      events().raise(ev_pivot_mode_, "pivot mode %u unknown (0 velocity, 1 torque): pivot drive off",
                     static_cast<unsigned>(pivot_command->mode()));
    }
  }

  // Elevation steppers.
  const bool el_stale = el_command.stale();
  if (el_stale && !el_stale_) events().raise(ev_el_stale_, "el_command stale: steppers off, brakes on");
  el_stale_ = el_stale;
  if (!el_stale) {
    const auto& c = el_command.value();
    const bool finite = std::isfinite(c.port_pulse_hz()) && std::isfinite(c.starboard_pulse_hz());
    if (!finite) events().raise(ev_el_pulse_, "el pulse rates not finite (%g, %g): taken as 0", c.port_pulse_hz(),
                                c.starboard_pulse_hz());
    in.port_pulse_hz = finite ? c.port_pulse_hz() : 0.0;
    in.starboard_pulse_hz = finite ? c.starboard_pulse_hz() : 0.0;
    in.el_motor_power = c.motor_power();
    in.el_brake_released = c.brake_released();
    if (in.el_brake_released && !in.el_motor_power)
      events().raise(ev_el_unpowered_brake_, "elevation brake released with the motors unpowered");
  }

  // Disturbances, held over the tick: a first-order Gauss-Markov torque, exactly discretised.
  if (s_.wind_torque_rms_nm > 0.0) {
    const double a = std::exp(-tick.dt_s / s_.wind_time_constant_s);
    wind_state_nm_ = a * wind_state_nm_ + s_.wind_torque_rms_nm * std::sqrt(1.0 - a * a) * wind_rng_.normal();
  } else {
    wind_state_nm_ = 0.0;
  }
  in.wind_torque_nm = s_.wind_torque_nm + wind_state_nm_;
  in.balloon_rate_rad_s = s_.balloon_rate_dps * kRadPerDeg;
  return in;
}

void GondolaPlant::begin(const Tick& tick) {
  t0_ns_ = tick.time_ns;
  t_s_ = 0.0;
  model_.inputs = hold_inputs(tick);
  model_.settle_contact(y_.data());
  last_tick_ns_ = tick.time_ns;
  gyro_model_.start(tick.time_ns, y_[kAzimuth], y_[kGondolaRate]);
  for (auto& camera : star_cameras_) camera.start(tick.time_ns);
  dgps_.start(tick.time_ns);
  note(Discontinuity::state);
  begun_ = true;
}

// A command applies from when it arrived: one that arrived at or before the previous tick (a
// controller stepped after the plant in the same task, or a slower task) was in force over the
// whole interval; one that arrived since (stepped before the plant, or a test writing just before
// step()) applies from now on. Either way no command acts before it existed.
HeldInputs GondolaPlant::inputs_during_interval(const HeldInputs& now, int64_t interval_ns) const {
  auto in_force = [interval_ns](const auto& port) { return !port.has_value() || port.age_ns() >= interval_ns; };
  HeldInputs during = model_.inputs;
  if (in_force(rw_command)) during.wheel_current_request_a = now.wheel_current_request_a;
  if (in_force(pivot_command)) {
    during.pivot_drive = now.pivot_drive;
    during.pivot_speed_request_rad_s = now.pivot_speed_request_rad_s;
    during.pivot_current_request_a = now.pivot_current_request_a;
  }
  if (in_force(el_command)) {
    during.port_pulse_hz = now.port_pulse_hz;
    during.starboard_pulse_hz = now.starboard_pulse_hz;
    during.el_motor_power = now.el_motor_power;
    during.el_brake_released = now.el_brake_released;
  }
  during.wind_torque_nm = now.wind_torque_nm;
  during.balloon_rate_rad_s = now.balloon_rate_rad_s;
  return during;
}

void GondolaPlant::use_inputs(const HeldInputs& in) {
  if (!(in == model_.inputs)) {
    model_.inputs = in;
    note(Discontinuity::inputs);
  }
  if (model_.settle_contact(y_.data())) note(Discontinuity::state);
}

void GondolaPlant::advance(const Tick& tick) {
  const HeldInputs now = hold_inputs(tick);
  use_inputs(inputs_during_interval(now, tick.time_ns - last_tick_ns_));
  const double t_end = static_cast<double>(tick.time_ns - t0_ns_) * 1e-9;
  // A tick after a gap (its process stopped, releases skipped) covers many periods, and the fast
  // integrator's fixed step is stable only near one period: a 2 s interval taken at once spun the
  // simulated gondola at 370 deg/s. Such an interval is integrated a period at a time.
  const double period_s = static_cast<double>(tick.period_ns) * 1e-9;
  int handled = 0;
  while (t_end > t_s_) {
    const double t_stop = period_s > 0 && t_end - t_s_ > 1.5 * period_s ? t_s_ + period_s : t_end;
    // A root can land a hair before the tick; SUNDIALS refuses intervals near round-off.
    if (t_stop - t_s_ <= 1e-12 * std::max(1.0, t_stop)) {
      t_s_ = t_stop;
      continue;
    }
    if (pending_) {
      integrator_->restart(t_s_, y_, *pending_);
      pending_.reset();
    }
    const StateVector before = y_;
    const double t_before = t_s_;
    Advance r = integrator_->advance(t_stop, t_s_, y_);
    if (!std::all_of(y_.begin(), y_.end(), [](double v) { return std::isfinite(v); })) r = Advance::failed;
    if (r == Advance::reached) continue;
    if (r == Advance::failed) {
      ++integrator_failures_;
      events().raise(ev_integrator_, "integrator failed at t = %.6f s: %s (state held)", t_before,
                     integrator_->last_error());
      y_ = before;  // never let a failed step's values reach the sensors
      t_s_ = t_end;
      note(Discontinuity::state);
      break;
    }
    ++contact_events_;
    model_.after_root(y_.data());
    note(Discontinuity::state);
    if (++handled >= kMaxEventsPerTick) {
      ++event_storms_;
      events().raise(ev_event_storm_, "%d pivot stick/slip events in one tick at t = %.6f s", handled, t_s_);
      break;  // the rest of the interval is integrated at the next tick
    }
  }
  if (model_.clamp_lengths(y_.data())) note(Discontinuity::state);
  use_inputs(now);
}

void GondolaPlant::on_step(const Tick& tick) {
  if (!begun_) {
    begin(tick);
  } else {
    advance(tick);
    last_tick_ns_ = tick.time_ns;
  }
  StateVector dy{};
  model_.derivatives(y_.data(), dy.data(), &forces_);
  gyro_new_sample_ = gyro_model_.update(tick.time_ns, y_[kAzimuth]) || ticks_ == 0;
  balloon_az_rad_ += model_.inputs.balloon_rate_rad_s * (ticks_ == 0 ? 0.0 : tick.dt_s);
  write_outputs(tick);
  ++ticks_;
}

const GondolaPlant::ActuatorAngle& GondolaPlant::angle_of(ActuatorAngle& cache, double length_m) const {
  if (length_m != cache.length_m) {
    const ElevationGeometry& geometry = model_.constants.el.geometry;
    cache.length_m = length_m;
    cache.deg = geometry.elevation_deg(length_m * 1000.0);
    cache.mm_per_deg = geometry.length_per_deg_mm(cache.deg);
  }
  return cache;
}

int32_t GondolaPlant::encoder_counts(double elevation_deg) const {
  const long counts = std::lround((elevation_deg - s_.encoder_zero_deg) / s_.encoder_deg_per_count);
  return static_cast<int32_t>(((counts % kEncoderCounts) + kEncoderCounts) % kEncoderCounts);
}

int64_t GondolaPlant::readout_due_ns(uint64_t n) const {
  return t0_ns_ + std::llround(static_cast<double>(n) * 1e9 / s_.readout_rate_hz);
}

void GondolaPlant::write_outputs(const Tick& tick) {
  const GyroOutput& g = gyro_model_.output();
  gyro_msg_.yaw_rate_dps(g.yaw_dps);
  gyro_msg_.pitch_rate_dps(g.pitch_dps);
  gyro_msg_.roll_rate_dps(g.roll_dps);
  gyro_msg_.valid(true);
  gyro.write(gyro_msg_);
  update_fix_sensors(tick);

  if (tick.time_ns >= readout_due_ns(readout_index_)) {
    write_readouts(tick);
    while (readout_due_ns(readout_index_) <= tick.time_ns) ++readout_index_;
  }
  if (ticks_ % static_cast<uint64_t>(s_.truth_every_ticks) == 0) write_truth();

  rw_current_limited_ticks_ += forces_.wheel.peak_limited;
  rw_voltage_limited_ticks_ += forces_.wheel.voltage_limited;
  pivot_limited_ticks_ += forces_.pivot.peak_limited || forces_.pivot.voltage_limited;
  const bool stalled = forces_.port.stalled || forces_.starboard.stalled;
  if (stalled) {
    ++el_stalled_ticks_;
    events().raise(ev_el_stall_, "elevation pulse rate above %g Hz: stepper stalled", s_.el_max_pulse_hz);
  }
  el_backdrive_ticks_ += forces_.port.backdriving || forces_.starboard.backdriving;
}

void GondolaPlant::configure_sensors() {
  gyro_model_.configure(gyro_config());
  for (int camera = 0; camera < 2; ++camera) star_cameras_[camera].configure(star_camera_config(camera));
  dgps_.configure(dgps_config());
}

void GondolaPlant::update_fix_sensors(const Tick& tick) {
  const bool any_due = star_cameras_[0].due(tick.time_ns) || star_cameras_[1].due(tick.time_ns) || dgps_.due(tick.time_ns);
  if (!any_due) return;
  const double az_deg = sky::wrap_360(y_[kAzimuth] * kDegPerRad);
  // The elevation is looked up only when a sensor is due (an acos per actuator).
  const double el_deg =
      0.5 * (angle_of(port_angle_, y_[kPortLength]).deg + angle_of(starboard_angle_, y_[kStarboardLength]).deg);
  const double rate_dps = y_[kGondolaRate] * kDegPerRad;
  for (int camera = 0; camera < 2; ++camera) {
    FixSensorModel& model = star_cameras_[camera];
    if (!model.update(tick.time_ns, az_deg, el_deg, rate_dps)) continue;
    const FixReading& r = model.reading();
    star_camera_msg_.camera(static_cast<uint8_t>(camera));
    star_camera_msg_.az_deg(r.az_deg);
    star_camera_msg_.el_deg(r.el_deg);
    star_camera_msg_.sigma_arcsec(model.config().sigma_arcsec);
    star_camera_msg_.latency_s(model.config().latency_s);
    star_camera_msg_.exposures(r.exposures);
    star_camera_msg_.valid(r.valid);
    (camera == 0 ? star_camera_0 : star_camera_1).write(star_camera_msg_);
  }
  if (dgps_.update(tick.time_ns, az_deg, el_deg, rate_dps)) {
    const FixReading& r = dgps_.reading();
    dgps_msg_.az_deg(r.az_deg);
    dgps_msg_.sigma_deg(dgps_.config().sigma_arcsec / 3600.0);
    dgps_msg_.latency_s(dgps_.config().latency_s);
    dgps_msg_.solutions(r.exposures);
    dgps_msg_.valid(r.valid);
    dgps.write(dgps_msg_);
  }
}

void GondolaPlant::write_readouts(const Tick& tick) {
  const GyroOutput& g = gyro_model_.output();
  gyro_angles_msg_.yaw_angle_deg(g.yaw_angle_deg);
  gyro_angles_msg_.pitch_angle_deg(g.pitch_angle_deg);
  gyro_angles_msg_.roll_angle_deg(g.roll_angle_deg);
  gyro_angles_msg_.integrated_s(g.integrated_s);
  gyro_angles_msg_.sample_age_s(static_cast<double>(tick.time_ns - gyro_model_.last_sample_ns()) * 1e-9);
  gyro_angles_msg_.samples(g.samples);
  gyro_angles_msg_.valid(true);
  gyro_angles.write(gyro_angles_msg_);

  rw_state_msg_.speed_dps(y_[kWheelSpeed] * kDegPerRad);
  rw_state_msg_.current_a(forces_.wheel.current_a);
  rw_state.write(rw_state_msg_);

  pivot_state_msg_.speed_dps(y_[kPivotSpeed] * kDegPerRad);
  pivot_state_msg_.current_a(forces_.pivot.current_a);
  pivot_state.write(pivot_state_msg_);

  const ActuatorAngle& port = angle_of(port_angle_, y_[kPortLength]);
  const ActuatorAngle& starboard = angle_of(starboard_angle_, y_[kStarboardLength]);
  const double port_deg = port.deg, starboard_deg = starboard.deg;
  const int32_t port_counts = encoder_counts(port_deg), starboard_counts = encoder_counts(starboard_deg);
  encoders_msg_.port_counts(port_counts);
  encoders_msg_.starboard_counts(starboard_counts);
  encoders_msg_.port_deg(s_.encoder_zero_deg + port_counts * s_.encoder_deg_per_count);
  encoders_msg_.starboard_deg(s_.encoder_zero_deg + starboard_counts * s_.encoder_deg_per_count);
  encoders.write(encoders_msg_);

  const double el_rate_dps = 0.5 * (forces_.port.length_rate_m_s * 1000.0 / port.mm_per_deg +
                                    forces_.starboard.length_rate_m_s * 1000.0 / starboard.mm_per_deg);
  double az_deg = std::fmod(y_[kAzimuth] * kDegPerRad, 360.0);
  if (az_deg < 0.0) az_deg += 360.0;
  pointing_msg_.az_deg(az_deg);
  pointing_msg_.el_deg(0.5 * (port_deg + starboard_deg));
  pointing_msg_.az_rate_dps(y_[kGondolaRate] * kDegPerRad);
  pointing_msg_.el_rate_dps(el_rate_dps);
  pointing_msg_.valid(true);
  pointing.write(pointing_msg_);
}

void GondolaPlant::write_truth() {
  const PlantForces& f = forces_;
  msg::PlantTruth& t = truth_msg_;
  t.time_s(t_s_);
  double az_deg = std::fmod(y_[kAzimuth] * kDegPerRad, 360.0);
  if (az_deg < 0.0) az_deg += 360.0;
  t.az_deg(az_deg);
  t.az_unwrapped_deg(y_[kAzimuth] * kDegPerRad);
  t.az_rate_dps(y_[kGondolaRate] * kDegPerRad);
  t.az_accel_dps2(f.gondola_accel_rad_s2 * kDegPerRad);

  t.rw_speed_dps(y_[kWheelSpeed] * kDegPerRad);
  t.rw_current_request_a(model_.inputs.wheel_current_request_a);
  t.rw_current_a(f.wheel.current_a);
  t.rw_torque_nm(f.wheel_torque_nm);
  t.rw_friction_nm(-f.wheel_friction_nm);
  t.rw_current_limited(f.wheel.peak_limited);
  t.rw_voltage_limited(f.wheel.voltage_limited);

  t.pivot_drive(static_cast<uint8_t>(model_.inputs.pivot_drive));
  t.pivot_speed_dps(y_[kPivotSpeed] * kDegPerRad);
  t.pivot_speed_request_dps(f.pivot_speed_request_rad_s * kDegPerRad);
  t.pivot_twist_deg(y_[kTwist] * kDegPerRad);
  t.spring_torque_nm(f.spring_torque_nm);
  t.pivot_motor_torque_nm(f.pivot_motor_torque_nm);
  t.pivot_friction_nm(-f.pivot_friction_nm);
  t.pivot_torque_nm(f.pivot_motor_torque_nm - f.pivot_friction_nm);
  t.pivot_current_a(f.pivot.current_a);
  t.pivot_stuck(model_.contact == PivotContact::stuck);
  t.pivot_torque_limited(f.pivot.peak_limited || f.pivot.voltage_limited);
  t.balloon_az_deg(balloon_az_rad_ * kDegPerRad);
  t.wind_torque_nm(model_.inputs.wind_torque_nm);

  const ActuatorAngle& port = angle_of(port_angle_, y_[kPortLength]);
  const ActuatorAngle& starboard = angle_of(starboard_angle_, y_[kStarboardLength]);
  const double port_deg = port.deg, starboard_deg = starboard.deg;
  t.el_deg(0.5 * (port_deg + starboard_deg));
  t.el_port_deg(port_deg);
  t.el_starboard_deg(starboard_deg);
  t.el_twist_deg(port_deg - starboard_deg);
  t.el_port_length_mm(y_[kPortLength] * 1000.0);
  t.el_starboard_length_mm(y_[kStarboardLength] * 1000.0);
  t.el_rate_dps(0.5 * (f.port.length_rate_m_s * 1000.0 / port.mm_per_deg +
                       f.starboard.length_rate_m_s * 1000.0 / starboard.mm_per_deg));
  t.el_brake_released(model_.inputs.el_brake_released);
  t.el_stalled(f.port.stalled || f.starboard.stalled);
  t.el_backdriving(f.port.backdriving || f.starboard.backdriving);
  t.el_at_limit(f.port.at_limit || f.starboard.at_limit);

  t.gyro_true_yaw_rate_dps(y_[kGondolaRate] * kDegPerRad + gyro_model_.earth_yaw_dps());
  t.gyro_new_sample(gyro_new_sample_);
  t.gyro_bias_yaw_dph(gyro_model_.output().bias_yaw_dph);

  t.angular_momentum_nms(model_.angular_momentum_nms(y_.data()));
  t.energy_j(model_.energy_j(y_.data()));
  t.contact_events(contact_events_);
  t.integrator_failures(integrator_failures_);
  t.rw_command_stale(rw_stale_);
  t.pivot_command_stale(pivot_stale_);
  t.el_command_stale(el_stale_);
  truth.write(t);
}

void GondolaPlant::report(MetricSink& sink) const {
  const IntegratorStats st = integrator_stats();
  sink.metric("ticks", static_cast<double>(ticks_));
  sink.metric("integrator_steps", static_cast<double>(st.steps));
  sink.metric("rhs_evaluations", static_cast<double>(st.rhs_evaluations));
  sink.metric("root_searches", static_cast<double>(st.root_searches));
  sink.metric("contact_events", static_cast<double>(contact_events_));
  sink.metric("contact_event_storms", static_cast<double>(event_storms_));
  sink.metric("integrator_failures", static_cast<double>(integrator_failures_));
  sink.metric("rw_current_limited_ticks", static_cast<double>(rw_current_limited_ticks_));
  sink.metric("rw_voltage_limited_ticks", static_cast<double>(rw_voltage_limited_ticks_));
  sink.metric("pivot_torque_limited_ticks", static_cast<double>(pivot_limited_ticks_));
  sink.metric("el_stalled_ticks", static_cast<double>(el_stalled_ticks_));
  sink.metric("el_backdrive_ticks", static_cast<double>(el_backdrive_ticks_));
  sink.metric("final_az_deg", y_[kAzimuth] * kDegPerRad);
  sink.metric("final_rw_speed_dps", y_[kWheelSpeed] * kDegPerRad);
  sink.metric("final_pivot_twist_deg", y_[kTwist] * kDegPerRad);
}

GONDOLA_COMPONENT(GondolaPlant,
                  "simulated gondola: yaw (RW, pivot, flight train), elevation actuators, gyros, encoders");

}  // namespace gondola::sim

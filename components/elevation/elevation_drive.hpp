#pragma once
// ElevationDrive: the 120 Hz elevation servo of docs/control-system.md §4. It turns the requested
// elevation into a signed stepper pulse frequency for the port and starboard actuators (E6 through
// the actuator geometry), sequences motor power and brakes, and aborts a move when the two sides
// twist. States, parameters and formulas: components/elevation/README.md.
#include <gondola/msg/elevation.h>
#include <gondola/msg/system.h>
#include <gondola/msg/modes.h>

#include <array>
#include <cstdint>

#include "components/elevation/actuator_geometry.hpp"
#include "components/elevation/power_sequencer.hpp"
#include "runtime/component.hpp"

namespace gondola::elevation {

// ElevationStatus.state (the codes are listed in idl/elevation.idl too).
enum class DriveState : uint8_t {
  off = 0,
  powering = 1,
  releasing_brake = 2,
  servoing = 3,
  holding = 4,
  aborted = 5,
  braking = 6,
  encoder_fault = 7,
  held = 8,  // the component in fault or safe (Lifecycle): no pulses, brakes on, power off until resumed
};
const char* drive_state_name(DriveState s);

// ElevationCommand.action
inline constexpr uint8_t kClearAbort = 1;

class ElevationDrive final : public Component {
 public:
  explicit ElevationDrive(std::string name);
  bool has_safe_state() const override { return true; }  // brakes on, then drive power off

  // theta_req, from the observing modes every frame; stale after 1 s (the move then stops).
  Input<msg::ElevationRequest> request{*this, "request", 1'000'000'000};
  // Both encoders; stale after 50 ms (6 frames), which stops the pulses.
  Input<msg::ElevationEncoders> encoders{*this, "encoders", 50'000'000};
  QueuedInput<msg::ElevationCommand> command{*this, "command", 16};
  Output<msg::ElevationPulseCommand> pulse_command{*this, "pulse_command"};
  Output<msg::ElevationStatus> status{*this, "status"};
  Output<msg::CommandAck> ack{*this, "ack", Delivery::every};

  const ActuatorGeometry& geometry() const { return geometry_; }
  double max_pulse_hz() const { return max_pulse_hz_; }
  DriveState drive_state() const { return state_; }

  void report(MetricSink& sink) const override;

 protected:
  void on_step(const Tick& tick) override;
  void on_resume() override;
  void write_safe_outputs(const Tick& tick) override;
  bool check_parameters(Reason& reason) const override;
  void on_parameters_changed() override;

 private:
  void read_encoders();
  void handle_commands();
  void refuse(uint32_t command_id, const Reason& reason);
  void update_target();
  void check_twist();
  double servo_rate_dps(double error_deg, double rate_max_dps, double dt_s) const;
  DriveState derive_state(double e6_rate_dps) const;
  void publish(double pulse_hz, double error_deg, double rate_max_dps, bool arrived);

  // Parameters (docs/control-system.md §4; README.md has the table).
  ActuatorGeometry geometry_;
  double g_el_, deadband_deg_, max_pulse_hz_, rate_change_max_dps2_;
  double twist_limit_deg_, default_twist_deg_;
  double mechanical_min_deg_, mechanical_max_deg_, science_min_deg_, science_max_deg_;
  bool use_mechanical_limits_;
  double brake_release_delay_s_, servo_delay_s_, brake_engage_delay_s_, power_off_delay_s_;
  int arrival_tolerance_counts_;
  double arrival_hold_s_, encoder_deg_per_count_, encoder_margin_deg_;

  // Derived from the parameters (on_parameters_changed).
  PowerTiming timing_{};
  int64_t power_off_delay_ns_ = 0, arrival_hold_ns_ = 0;
  double arrival_tolerance_deg_ = 0, limit_min_deg_ = 0, limit_max_deg_ = 0;

  // Frame state.
  PowerSequencer power_;
  DriveState state_ = DriveState::off;
  bool encoders_ok_ = false, encoder_fault_raised_ = false, aborted_ = false;
  bool target_valid_ = false, following_request_ = false, request_limited_ = false;
  double angle_deg_ = 0, twist_deg_ = 0, target_deg_ = 0, rate_cmd_dps_ = 0;
  int64_t in_tolerance_since_ns_ = 0;
  bool in_tolerance_ = false;
  std::array<char, 80> encoder_text_{}, abort_text_{}, request_text_{};

  EventLog::Id ev_twist_abort_, ev_abort_cleared_, ev_encoder_fault_, ev_encoders_back_, ev_request_limited_,
      ev_request_refused_, ev_request_stale_, ev_pulse_guard_, ev_command_refused_;

  msg::ElevationPulseCommand pulse_msg_;
  msg::ElevationStatus status_msg_;
  msg::ElevationCommand command_msg_;
  msg::CommandAck ack_msg_;

  // Run metrics.
  uint64_t frames_ = 0, servo_frames_ = 0, fault_frames_ = 0, limited_frames_ = 0, twist_aborts_ = 0;
  double max_abs_twist_deg_ = 0;
};


}  // namespace gondola::elevation

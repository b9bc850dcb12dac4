// libFuzzer: what a rogue or broken ground can put on the wire to the flight computer, decoded on
// board as a real process does. The fuzz input is a sequence of parameter sets (any component
// name, parameter name and value text, or raw bytes filling the fixed-size text fields without a
// terminator; `resume` and `safe` among them), mode commands (any mode code and any doubles: NaN,
// ±inf, 1e308, subnormals, plausible values), pivot mode and elevation commands, and runs of
// 120 Hz frames, applied to the observing modes, the wheel loop, the pivot and the elevation
// drive wired as on the flight computer, in one Task (runtime/task.cpp decodes the sets).
// After each frame:
//   - every set and every command was answered once, by its id; a refusal says why;
//   - a refused set left every parameter of its component as it was; an accepted one left every
//     parameter finite and in its declared range, and never changed a deployment-only one;
//   - nothing that reaches an actuator, or the rate and elevation requests, is NaN or infinite.
// Any other outcome, a crash or an ASan/UBSan finding is a failure. No seed files: the input is a
// byte-driven program (FuzzedDataProvider), grown by libFuzzer from nothing.
#include <fuzzer/FuzzedDataProvider.h>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstring>
#include <limits>
#include <map>
#include <string>
#include <vector>

#include "components/azimuth/reaction_wheel_loop.hpp"
#include "components/elevation/elevation_drive.hpp"
#include "components/modes/observing_modes.hpp"
#include "components/pivot/pivot_loop.hpp"
#include "runtime/fixed_text.hpp"
#include "runtime/harness.hpp"
#include "runtime/task.hpp"

namespace {

using namespace gondola;
using gondola::elevation::ElevationDrive;
using gondola::modes::ObservingModes;
using gondola::pivot::PivotLoop;

#define CHECK(cond) \
  if (!(cond)) __builtin_trap()

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr double kInf = std::numeric_limits<double>::infinity();

double any_double(FuzzedDataProvider& in) {
  switch (in.ConsumeIntegralInRange<int>(0, 3)) {
    case 0: {  // any bit pattern: NaNs with payloads, infinities, subnormals
      const uint64_t bits = in.ConsumeIntegral<uint64_t>();
      double d;
      std::memcpy(&d, &bits, sizeof d);
      return d;
    }
    case 1:
      return in.ConsumeFloatingPoint<double>();
    case 2:
      return in.ConsumeFloatingPointInRange<double>(-400.0, 400.0);  // where the ranges are
    default:
      return in.PickValueInArray({0.0, 45.0, 0.8, 40.0, 6.0, -1.0, 90.0, 360.0, kNaN, kInf, -kInf, 1e308, 5e-324});
  }
}

template <std::size_t N>
void fill_text(FuzzedDataProvider& in, std::array<char, N>& field, const std::vector<std::string>& likely) {
  switch (in.ConsumeIntegralInRange<int>(0, 2)) {
    case 0:
      copy_text(field, likely.empty() ? std::string() : likely[in.ConsumeIntegralInRange<std::size_t>(0, likely.size() - 1)]);
      return;
    case 1:
      copy_text(field, in.ConsumeRandomLengthString(N + 8));
      return;
    default: {  // raw bytes, possibly without a terminator, as a foreign writer may send
      const std::vector<uint8_t> raw = in.ConsumeBytes<uint8_t>(N);
      field.fill('\0');
      if (!raw.empty()) std::memcpy(field.data(), raw.data(), raw.size());
    }
  }
}

std::map<std::string, double> values_of(const Component& c) {
  std::map<std::string, double> out;
  for (const ParameterInfo* p : c.parameters().infos()) out[p->name] = c.parameters().get(p->name);
  return out;
}

bool same(const std::map<std::string, double>& a, const std::map<std::string, double>& b) {
  for (const auto& [name, v] : a) {
    const double w = b.at(name);
    if (!(v == w || (std::isnan(v) && std::isnan(w)))) return false;
  }
  return true;
}

// The flight computer's 120 Hz components wired as in deploy/closed-loop.wiring.xml, and the
// harness standing in for the ACS and the encoders: a gondola that moves as it is asked to.
struct FlightComputer {
  azimuth::ReactionWheelLoop az{"az"};
  ObservingModes modes{"modes"};
  PivotLoop pivot{"pivot"};
  ElevationDrive el{"el"};
  std::vector<Component*> all{&modes, &az, &pivot, &el};
  Task task{"frame", Rate::parse("120")};
  hand::Harness h;
  Output<msg::PointingSolution>& pointing = h.drive(modes.pointing);
  Output<msg::GyroSample>& gyro = h.drive(az.gyro);
  Output<msg::RwState>& rw_state = h.drive(pivot.rw_state);
  Output<msg::ElevationEncoders>& encoders = h.drive(el.encoders);
  Output<msg::ModeCommand>& mode_command = h.drive(modes.command);
  Output<msg::PivotModeCommand>& pivot_command_in = h.drive(pivot.mode_command);
  Output<msg::ElevationCommand>& el_command = h.drive(el.command);
  Input<msg::AzRateRequest>& rate_request = h.watch(modes.az_rate_request);
  Input<msg::ElevationRequest>& el_request = h.watch(modes.el_request);
  Input<msg::PivotCommand>& pivot_out = h.watch(pivot.pivot_command);
  Input<msg::ElevationPulseCommand>& pulses = h.watch(el.pulse_command);
  QueuedInput<msg::CommandAck>& mode_acks = h.collect(modes.ack, 4);
  QueuedInput<msg::CommandAck>& pivot_acks = h.collect(pivot.ack, 4);
  QueuedInput<msg::CommandAck>& el_acks = h.collect(el.ack, 4);
  uint64_t frame = 0;
  double az_deg = 10.0, el_deg = 40.0;
  // Built once, as the components keep theirs: with type objects generated, every message's
  // constructor registers its IDL file's types with Fast DDS's TypeObjectFactory (a lock and map
  // look-ups), which made a frame cost milliseconds here.
  msg::PointingSolution p;
  msg::GyroSample g;
  msg::RwState rw;
  msg::ElevationEncoders e;

  FlightComputer() {
    modes.az_rate_request.connect(az.rate_request, Link::same_thread);
    modes.az_rate_request.connect(pivot.rate_request, Link::same_thread);
    az.telemetry.connect(pivot.az_loop, Link::same_thread);
    modes.el_request.connect(el.request, Link::same_thread);
    for (Component* c : all) {
      task.add(*c);
      c->start();
    }
  }

  void step() {
    const Tick t = hand::ticks("120", 1, frame++).front();
    h.at(t);
    const double rate_dps = rate_request.has_value() ? rate_request->rate_dps() : 0.0;
    az_deg = std::fmod(az_deg + rate_dps * t.dt_s + 360.0, 360.0);
    if (el_request.has_value()) el_deg += std::clamp(el_request->angle_deg() - el_deg, -0.01, 0.01);
    p.az_deg(az_deg);
    p.el_deg(el_deg);
    p.az_rate_dps(rate_dps);
    p.valid(true);
    pointing.write(p);
    g.yaw_rate_dps(rate_dps);
    g.valid(true);
    gyro.write(g);
    rw_state.write(rw);
    e.port_deg(el_deg);
    e.starboard_deg(el_deg);
    encoders.write(e);
    task.step(t);

    if (rate_request.has_value())
      CHECK(std::isfinite(rate_request->rate_dps()) && std::isfinite(rate_request->accel_dps2()));
    if (el_request.has_value()) CHECK(std::isfinite(el_request->angle_deg()));
    if (pivot_out.has_value())
      CHECK(std::isfinite(pivot_out->speed_request_rpm()) && std::isfinite(pivot_out->torque_request_nm()));
    if (pulses.has_value()) CHECK(std::isfinite(pulses->port_pulse_hz()) && std::isfinite(pulses->starboard_pulse_hz()));
  }
};

// A component in fault or safe does not step, so its commands wait for `resume` (sent among the
// parameter sets); the fuzzer sends commands to running components only.
bool running(const Component& c) { return c.state() == Lifecycle::running; }

// One answer for the command just sent, by its id, with a reason when refused.
void answered_once(QueuedInput<msg::CommandAck>& acks, uint32_t id) {
  msg::CommandAck a;
  CHECK(acks.pop(a));
  CHECK(a.command_id() == id);
  CHECK(a.accepted() || !text_of(a.reason()).empty());
  CHECK(!acks.pop(a));
}

// A command written to its component's queue, one frame, and its one answer.
template <class T>
void send(FlightComputer& fc, Output<T>& queue, const T& command, QueuedInput<msg::CommandAck>& acks) {
  queue.write(command);
  fc.step();
  answered_once(acks, command.command_id());
}

void parameter_set(FuzzedDataProvider& in, FlightComputer& fc, uint32_t id) {
  static const std::vector<std::string> components{"modes", "az", "pivot", "el", "sky", ""};
  msg::ParameterSet set;
  set.command_id(id);
  fill_text(in, set.component_name(), components);
  Component* target = nullptr;
  for (Component* c : fc.all)
    if (c->name() == text_of(set.component_name())) target = c;
  std::vector<std::string> names{std::string(kResumeCommand), std::string(kSafeCommand)};
  if (target)
    for (const auto& n : target->parameters().names()) names.push_back(n);
  fill_text(in, set.name(), names);
  fill_text(in, set.value(), {"nan", "inf", "-inf", "1e308", "-0", "", "true", "false", "0x10", "1e-320", "12", "0.25"});
  const auto before = target ? values_of(*target) : std::map<std::string, double>{};

  CHECK(fc.task.parameter_inbox().push(set));
  fc.step();
  msg::ParameterAck ack;
  CHECK(fc.task.parameter_outbox().pop(ack));
  CHECK(ack.command_id() == id);
  CHECK(!fc.task.parameter_outbox().pop(ack));
  const std::string_view name = text_of(set.name());
  if (!ack.accepted()) {
    CHECK(!text_of(ack.reason()).empty());
    if (target) CHECK(same(before, values_of(*target)));
    return;
  }
  CHECK(target != nullptr);
  if (name == kResumeCommand || name == kSafeCommand) return;
  const ParameterInfo* info = target->parameters().info(name);
  CHECK(info != nullptr && info->commandable == Commandable::yes);
  for (const ParameterInfo* p : target->parameters().infos()) {
    const double v = target->parameters().get(p->name);
    CHECK(std::isfinite(v));
    if (p->type == ParameterType::real || p->type == ParameterType::integer) CHECK(v >= p->min && v <= p->max);
  }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, std::size_t size) {
  FuzzedDataProvider in(data, size);
  FlightComputer fc;
  fc.step();
  uint32_t id = 1;
  while (in.remaining_bytes() > 0 && fc.frame < 4000) {
    switch (in.ConsumeIntegralInRange<int>(0, 4)) {
      case 0:
        parameter_set(in, fc, id++);
        break;
      case 1: {
        if (!running(fc.modes)) break;
        msg::ModeCommand c;
        c.command_id(id);
        c.mode(in.ConsumeIntegral<uint8_t>() % 6);  // 4 and 5 do not exist
        c.az_deg(any_double(in));
        c.el_deg(any_double(in));
        c.center_az_deg(any_double(in));
        c.amplitude_deg(any_double(in));
        c.accel_dps2(any_double(in));
        c.el_step_deg(any_double(in));
        c.el_step_every(in.ConsumeIntegral<uint32_t>());
        c.el_step_count(in.ConsumeIntegral<uint32_t>());
        send(fc, fc.mode_command, c, fc.mode_acks);
        ++id;
        break;
      }
      case 2: {
        if (!running(fc.pivot)) break;
        msg::PivotModeCommand c;
        c.command_id(id);
        c.mode(in.ConsumeIntegral<uint8_t>());
        c.confirm(in.ConsumeBool());
        send(fc, fc.pivot_command_in, c, fc.pivot_acks);
        ++id;
        break;
      }
      case 3: {
        if (!running(fc.el)) break;
        msg::ElevationCommand c;
        c.command_id(id);
        c.action(in.ConsumeIntegral<uint8_t>());
        send(fc, fc.el_command, c, fc.el_acks);
        ++id;
        break;
      }
      default:
        for (int n = in.ConsumeIntegralInRange<int>(1, 120); n > 0; --n) fc.step();
    }
  }
  return 0;
}

#pragma once
// A GondolaPlant on a test bench: a harness drives its three command inputs and watches its
// outputs; run() steps it on the 13 kHz tick grid (or `rate`), calling the test's code before each step.
#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <numbers>

#include "runtime/rate.hpp"
#include "runtime/harness.hpp"
#include "sim/gondola_plant.hpp"

namespace gondola::sim::test {

inline constexpr double kPi = std::numbers::pi;
inline constexpr double kRadPerDeg = kPi / 180.0;
inline constexpr double kDegPerRad = 180.0 / kPi;

struct PlantRig {
  GondolaPlant plant{"plant"};
  hand::Harness h;
  Output<msg::RwCommand>& rw = h.drive(plant.rw_command);
  Output<msg::PivotCommand>& pivot = h.drive(plant.pivot_command);
  Output<msg::ElevationPulseCommand>& el = h.drive(plant.el_command);
  Input<msg::PlantTruth>& truth = h.watch(plant.truth);
  Input<msg::GyroSample>& gyro = h.watch(plant.gyro);
  Input<msg::ElevationEncoders>& encoders = h.watch(plant.encoders);
  Rate rate = Rate::parse("13000");
  uint64_t next_tick = 0;

  void set(const char* name, double value) {
    Reason reason{};
    ASSERT_TRUE(plant.set_parameter(name, value, SetOrigin::deployment, reason)) << text_of(reason);
  }
  // No noise, no disturbances, no friction: what is left is the physics a test asks about.
  void quiet() {
    set("gyro_arw_deg_per_rt_h", 0);
    set("gyro_bias_yaw_dph", 0);
    set("gyro_bias_pitch_dph", 0);
    set("gyro_bias_roll_dph", 0);
    set("gyro_bias_walk_dph_per_rt_h", 0);
    set("gyro_quantum_dps", 0);
    set("balloon_rate_dps", 0);
    set("rw_friction_nm", 0);
    set("rw_viscous_nm_per_dps", 0);
  }
  void frictionless_pivot() {
    set("pivot_rolling_friction_nm", 0);
    set("pivot_static_friction_nm", 0);
  }
  void start() { plant.start(); }

  Tick tick(uint64_t k) const {
    Tick t;
    t.time_ns = rate.release_ns(k);
    t.period_ns = rate.period_ns();
    t.index = k;
    t.dt_s = k == 0 ? static_cast<double>(t.period_ns) * 1e-9
                    : static_cast<double>(t.time_ns - rate.release_ns(k - 1)) * 1e-9;
    return t;
  }
  double time_s() const { return static_cast<double>(rate.release_ns(next_tick == 0 ? 0 : next_tick - 1)) * 1e-9; }

  // Steps `count` ticks; before each step `before(tick)` may write commands (stamped at the tick).
  void run(uint64_t count, const std::function<void(const Tick&)>& before = {}) {
    for (uint64_t i = 0; i < count; ++i) {
      const Tick t = tick(next_tick++);
      h.at(t);
      if (before) before(t);
      plant.step(t);
    }
  }
  void run_for(double seconds, const std::function<void(const Tick&)>& before = {}) {
    run(static_cast<uint64_t>(std::llround(seconds * rate.hz())), before);
  }

  // Messages are built once: a generated type's default constructor registers its whole IDL
  // file with Fast DDS's TypeObjectFactory (~10 us), far too slow for every tick.
  msg::RwCommand rw_msg;
  msg::PivotCommand pivot_msg;
  msg::ElevationPulseCommand el_msg;

  void write_rw(int16_t dac, bool enabled = true) {
    msg::RwCommand& c = rw_msg;
    c.dac_counts(dac);
    c.enabled(enabled);
    rw.write(c);
  }
  void write_pivot(uint8_t mode, int16_t dac) {
    msg::PivotCommand& c = pivot_msg;
    c.mode(mode);
    c.dac_counts(dac);
    pivot.write(c);
  }
  void write_el(double port_hz, double starboard_hz, bool power, bool brake_released) {
    msg::ElevationPulseCommand& c = el_msg;
    c.port_pulse_hz(port_hz);
    c.starboard_pulse_hz(starboard_hz);
    c.motor_power(power);
    c.brake_released(brake_released);
    el.write(c);
  }

  const StateVector& y() const { return plant.state(); }
};

// DAC counts -> volts as the drives read them.
inline double dac_volts(int counts) { return counts / 32767.0 * 5.0; }

}  // namespace gondola::sim::test

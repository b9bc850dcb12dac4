// The fast integrator is classical RK4, one step per tick, whether or not the inputs jump
// between ticks, and it stops on the stick/slip roots wherever they fall.
#include <gtest/gtest.h>

#include <cmath>

#include "sim/plant_integrator.hpp"
#include "sim/plant_model.hpp"

namespace gondola::sim::test {
namespace {

constexpr double kTickS = 1.0 / 13000.0;

// Classical RK4 written out, on the same model: what one tick must give.
StateVector rk4_step(const PlantModel& model, const StateVector& y, double h) {
  auto f = [&](const StateVector& at) {
    StateVector d{};
    model.derivatives(at.data(), d.data());
    return d;
  };
  auto plus = [](const StateVector& a, double s, const StateVector& b) {
    StateVector r{};
    for (int i = 0; i < kStateSize; ++i) r[i] = a[i] + s * b[i];
    return r;
  };
  const StateVector k1 = f(y), k2 = f(plus(y, h / 2, k1)), k3 = f(plus(y, h / 2, k2)), k4 = f(plus(y, h, k3));
  StateVector out{};
  for (int i = 0; i < kStateSize; ++i) out[i] = y[i] + h / 6.0 * (k1[i] + 2.0 * k2[i] + 2.0 * k3[i] + k4[i]);
  return out;
}

PlantModel slipping_pivot_model() {
  PlantModel model;
  model.constants.yaw.wheel_coulomb_nm = 0.3;  // a nonlinear right-hand side (tanh)
  model.constants.yaw.pivot_rolling_nm = 0.5;
  model.constants.yaw.pivot_static_nm = 1.0;
  model.inputs.pivot_drive = PivotDrive::velocity;
  model.inputs.pivot_speed_request_rad_s = 0.3;
  model.contact = PivotContact::slipping_positive;
  return model;
}

StateVector moving_state() {
  StateVector y{};
  y[kGondolaRate] = 0.05;
  y[kWheelSpeed] = 2.0;
  y[kTwist] = 0.3;
  y[kPivotSpeed] = 0.2;
  y[kPortLength] = y[kStarboardLength] = 1.1;
  return y;
}

double worst_relative_difference(const StateVector& a, const StateVector& b) {
  double worst = 0.0;
  for (int i = 0; i < kStateSize; ++i) worst = std::max(worst, std::fabs(a[i] - b[i]) / std::max(1.0, std::fabs(b[i])));
  return worst;
}

// 200 ticks of the fast integrator against RK4 written out; with `inputs_jump` the RW current
// changes before every tick, told to the integrator as the plant tells it.
void expect_rk4_at_every_tick(PlantModel& model, bool inputs_jump) {
  auto integrator = make_fast_integrator(model, 1);
  integrator->prepare(moving_state());
  StateVector y = moving_state(), expected = moving_state();
  double t = 0.0;
  integrator->restart(t, y, Discontinuity::state);
  for (int k = 1; k <= 200; ++k) {
    if (inputs_jump) {
      model.inputs.wheel_current_request_a = (k % 2 ? 4.0 : -3.0);
      integrator->restart(t, y, Discontinuity::inputs);
    }
    ASSERT_EQ(integrator->advance(k * kTickS, t, y), Advance::reached) << "tick " << k;
    expected = rk4_step(model, expected, kTickS);
    ASSERT_LT(worst_relative_difference(y, expected), 1e-14) << "tick " << k;
  }
}

// Held inputs: SUNDIALS 6.4 would start each step from the previous one's last stage (RK4's last
// node is c = 1, so it takes it for f(t_{n+1}, y_{n+1}), which it is not); at 77 us that error is
// ~1e-9 of the state per step, far above round-off.
TEST(PlantFastIntegrator, HeldInputsGiveClassicalRk4AtEveryTick) {
  PlantModel model = slipping_pivot_model();
  expect_rk4_at_every_tick(model, false);
}

// Inputs jumping at every tick (as the RW DAC does) need no restart of the solver: each step's
// first stage sees the inputs held over it.
TEST(PlantFastIntegrator, InputsJumpingAtEveryTickAreSeenFromTheStartOfTheStep) {
  PlantModel model = slipping_pivot_model();
  expect_rk4_at_every_tick(model, true);
}

// A slipping bearing braked by its rolling friction reaches zero speed inside some tick: the
// integrator stops there (pivot speed 0 to round-off), not at the tick.
TEST(PlantFastIntegrator, StopsWhereThePivotSpeedReachesZero) {
  PlantModel model = slipping_pivot_model();
  model.inputs.pivot_drive = PivotDrive::off;
  model.constants.yaw.pivot_rolling_nm = 0.9;  // decelerates the relative motion
  StateVector y = moving_state();
  y[kTwist] = 0.0;
  y[kPivotSpeed] = 1e-4;  // stops within a few ms
  auto integrator = make_fast_integrator(model, 1);
  integrator->prepare(y);
  double t = 0.0;
  integrator->restart(t, y, Discontinuity::state);
  Advance r = Advance::reached;
  int k = 0;
  while (r == Advance::reached && k < 13000) r = integrator->advance(++k * kTickS, t, y);
  ASSERT_EQ(r, Advance::root);
  EXPECT_LT(t, k * kTickS);
  EXPECT_GT(t, (k - 1) * kTickS);
  EXPECT_NEAR(y[kPivotSpeed], 0.0, 1e-12);
  EXPECT_EQ(integrator->stats().root_searches, 1);  // only the tick that holds the root was searched
}

}  // namespace
}  // namespace gondola::sim::test

// A tick that comes long after the previous one (the process was stopped, releases were skipped)
// moves the plant as the ticks in between would have, with the commands held: the fast
// integrator's fixed step is stable only near one period, so the plant takes such an interval a
// period at a time (sim/gondola_plant.cpp, GondolaPlant::advance).
#include <gtest/gtest.h>

#include <cmath>

#include "tests/unit/plant_rig.hpp"

namespace gondola::sim::test {
namespace {

constexpr uint64_t kTwoSecondsOfTicks = 26000;

// The wheel and the pivot drive (velocity mode: its 50 ms speed loop is what a 2 s RK4 step
// cannot take) both driven; no spring, so that the pivot keeps turning for the 2 s.
void drive(PlantRig& rig) {
  rig.quiet();
  rig.set("train_stiffness_nm_per_deg", 0);
  rig.start();
}

TEST(PlantGap, ATwoSecondGapMovesThePlantAsTheTicksInBetweenWould) {
  PlantRig every_tick, after_gap;
  drive(every_tick);
  drive(after_gap);
  const int16_t dac = 12000;
  const auto command = [dac](PlantRig& rig) {
    rig.write_rw(dac);
    rig.write_pivot(0, 3000);
  };
  every_tick.run(kTwoSecondsOfTicks + 1, [&](const Tick&) { command(every_tick); });

  after_gap.run(1, [&](const Tick&) { command(after_gap); });  // tick 0
  const Tick late = after_gap.tick(kTwoSecondsOfTicks);        // the next one, 2 s later
  after_gap.h.at(late);
  command(after_gap);
  after_gap.plant.step(late);

  ASSERT_NEAR(after_gap.plant.time_s(), every_tick.plant.time_s(), 1e-9);
  const StateVector& a = every_tick.y();
  const StateVector& b = after_gap.y();
  // Not bit for bit: the interval is cut into whole periods of the nominal 76923 ns, not the
  // release grid's alternating 76923/76924 ns.
  EXPECT_NEAR(b[kGondolaRate], a[kGondolaRate], 1e-6 * std::max(1.0, std::fabs(a[kGondolaRate])));
  EXPECT_NEAR(b[kWheelSpeed], a[kWheelSpeed], 1e-6 * std::max(1.0, std::fabs(a[kWheelSpeed])));
  EXPECT_NEAR(b[kTwist], a[kTwist], 1e-6 * std::max(1.0, std::fabs(a[kTwist])));
  EXPECT_NEAR(b[kAzimuth], a[kAzimuth], 1e-6 * std::max(1.0, std::fabs(a[kAzimuth])));
  EXPECT_GT(std::fabs(a[kGondolaRate]), 1e-3) << "the wheel moved the gondola";
  EXPECT_GT(std::fabs(a[kPivotSpeed]), 1e-3) << "the pivot drive turned";
}

}  // namespace
}  // namespace gondola::sim::test

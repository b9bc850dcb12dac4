// Ground commands against a real ObservingModes run by a real DDS bridge on the real-time
// executor, in this process (runtime/dds/tools.hpp Commander): a valid stop is accepted, an
// invalid sine scan refused with its reason, a parameter set accepted with the value in force and
// an out-of-range one refused; a command to a component nobody runs times out naming the ones seen.
// The pointing solution the modes need comes over DDS from this test, as the plant process would
// send it.
#include <atomic>
#include <thread>

#include <fastdds/dds/publisher/DataWriter.hpp>
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <gondola/msg/modes.h>

#include "components/modes/observing_modes.hpp"
#include "components/pivot/pivot_loop.hpp"
#include "runtime/assembly.hpp"
#include "runtime/clock.hpp"
#include "runtime/dds/bridge.hpp"
#include "runtime/dds/discovery.hpp"
#include "runtime/dds/tools.hpp"
#include "runtime/deployment.hpp"
#include "runtime/rt_executor.hpp"
#include "sim/gondola_plant.hpp"

namespace gondola::dds {
namespace {

using ::testing::HasSubstr;
using Status = CommandOutcome::Status;

constexpr int kDomain = 184;
constexpr double kTimeoutS = 10.0;  // generous for a loaded machine; an accepted command answers in ms

// The flight computer's process alone; the plant process is named so that its pointing output
// becomes the topic "plant/pointing", which this test writes instead of running the plant (an
// ideal-knowledge deployment: the modes read that truth directly).
const char* kDeployment = R"(<deployment name="ground-test" domain="184" ideal_knowledge="true">
  <process name="pcm">
    <task name="frame" rate_hz="120">
      <component name="modes" type="ObservingModes"/>
      <component name="pivot" type="PivotLoop"/>
    </task>
  </process>
  <process name="acs">
    <task name="fast" rate_hz="13000">
      <component name="plant" type="GondolaPlant"/>
    </task>
  </process>
  <connect from="plant.pointing" to="modes.pointing"/>
</deployment>
)";

Registry& registry() {
  static Registry r = [] {
    Registry x;
    x.add<modes::ObservingModes>("ObservingModes", "observing modes");
    x.add<pivot::PivotLoop>("PivotLoop", "pivot loop");
    x.add<sim::GondolaPlant>("GondolaPlant", "plant");
    return x;
  }();
  return r;
}

// pcm running for the test's duration, with a valid pointing solution arriving at 100 Hz.
class RunningPcm : public ::testing::Test {
 protected:
  void SetUp() override {
    spec_ = parse_deployment(kDeployment, "ground-test.xml");
    validate_deployment(spec_, registry());
    assembly_ = std::make_unique<Assembly>(spec_, registry(), "pcm", Threading::thread_per_task);
    assembly_->start();
    RealtimeOptions ro;
    ro.use_realtime = false;
    ro.lock_memory = false;
    executor_ = std::make_unique<RealtimeExecutor>(ro);
    for (const auto& t : assembly_->tasks()) executor_->add(*t);
    BridgeOptions bo;
    bo.domain = kDomain;
    bo.process = "pcm";
    bo.now_ns = [this] { return executor_->now_ns(); };
    bridge_ = std::make_unique<Bridge>(*assembly_, bo);
    executor_->start();
    bridge_->start();

    pointing_participant_ = std::make_unique<Participant>(kDomain, "test-plant", "");
    pointing_ = pointing_participant_->writer("plant/pointing", *find_glue(type_name_of<msg::PointingSolution>()), false);
    pointing_thread_ = std::thread([this] {
      msg::PointingSolution p;
      p.az_deg(10.0);
      p.el_deg(30.0);
      p.valid(true);
      uint64_t seq = 0;
      while (!stop_) {
        p.header().seq(++seq);
        pointing_->write(&p);
        std::this_thread::sleep_for(std::chrono::milliseconds(10));
      }
    });
  }
  void TearDown() override {
    stop_ = true;
    pointing_thread_.join();
    bridge_->stop();
    executor_->stop();
  }

  // Pointing samples the bridge has handed to modes.pointing (before any later command).
  uint64_t pointing_received() const {
    for (const auto& s : bridge_->stats())
      if (s.topic == "plant/pointing") return s.samples;
    return 0;
  }
  modes::ObservingModes& modes() { return *dynamic_cast<modes::ObservingModes*>(assembly_->component("modes")); }

  DeploymentSpec spec_;
  std::unique_ptr<Assembly> assembly_;
  std::unique_ptr<RealtimeExecutor> executor_;
  std::unique_ptr<Bridge> bridge_;
  std::unique_ptr<Participant> pointing_participant_;
  fdds::DataWriter* pointing_ = nullptr;
  std::atomic<bool> stop_{false};
  std::thread pointing_thread_;
};

msg::ModeCommand mode_command(uint8_t mode) {
  msg::ModeCommand c;
  c.mode(mode);
  return c;
}

TEST_F(RunningPcm, ModeCommandsAreAcceptedOrRefusedWithTheComponentsReason) {
  Commander commander(kDomain);
  const CommandOutcome stop = commander.send("modes", "command", mode_command(0), kTimeoutS);
  EXPECT_EQ(stop.status, Status::accepted) << stop.reason;
  EXPECT_NE(stop.command_id, 0u);
  EXPECT_EQ(stop.reason, "");

  // A sine scan needs the pointing solution; with it present, the refusal is about the amplitude.
  ASSERT_TRUE(poll_until([&] { return pointing_received() > 0; }, monotonic_ns() + 10'000'000'000));
  msg::ModeCommand scan = mode_command(2);
  scan.center_az_deg(120.0);
  scan.amplitude_deg(-1.0);
  scan.accel_dps2(0.8);
  scan.el_deg(35.0);
  const CommandOutcome refused = commander.send("modes", "command", scan, kTimeoutS);
  EXPECT_EQ(refused.status, Status::refused);
  EXPECT_THAT(refused.reason, HasSubstr("amplitude"));
  EXPECT_NE(refused.command_id, stop.command_id);
  EXPECT_EQ(modes().mode(), modes::ObservingMode::stop);
}

TEST_F(RunningPcm, PivotModeSwitchAsksForConfirmationThenSwitches) {
  Commander commander(kDomain);
  msg::PivotModeCommand torque;
  torque.mode(1);
  const CommandOutcome armed = commander.send("pivot", "mode_command", torque, kTimeoutS);
  EXPECT_EQ(armed.status, Status::refused);
  EXPECT_THAT(armed.reason, HasSubstr("confirmation required"));
  torque.confirm(true);
  const CommandOutcome switched = commander.send("pivot", "mode_command", torque, kTimeoutS);
  EXPECT_EQ(switched.status, Status::accepted) << switched.reason;
}

TEST_F(RunningPcm, ParameterSetIsAcceptedWithTheValueInForceOrRefusedOutOfRange) {
  Commander commander(kDomain);
  const CommandOutcome ok = commander.set_parameter("modes", "max_accel_dps2", "0.9", kTimeoutS);
  EXPECT_EQ(ok.status, Status::accepted) << ok.reason;
  EXPECT_EQ(ok.value, "0.9");

  const CommandOutcome bad = commander.set_parameter("modes", "max_accel_dps2", "99", kTimeoutS);
  EXPECT_EQ(bad.status, Status::refused);
  EXPECT_THAT(bad.reason, HasSubstr("out of range"));
  EXPECT_EQ(bad.value, "0.9");  // unchanged
  EXPECT_DOUBLE_EQ(modes().settings().max_accel_dps2, 0.9);
}

TEST_F(RunningPcm, ACommandToAComponentNobodyRunsTimesOutNamingTheComponentsSeen) {
  Commander commander(kDomain);
  // The commander meets the running modes first, so that its answer below can name them however
  // slowly discovery goes (under ThreadSanitizer 2 s once saw only the plant's topics).
  ASSERT_EQ(commander.send("modes", "command", mode_command(0), kTimeoutS).status, Status::accepted);
  const CommandOutcome lost = commander.send("mdoes", "command", mode_command(0), 2.0);
  EXPECT_EQ(lost.status, Status::timeout);
  EXPECT_THAT(lost.reason, HasSubstr("cmd/mdoes/command"));
  EXPECT_THAT(lost.reason, HasSubstr("modes"));

  const CommandOutcome unowned = commander.set_parameter("mdoes", "max_accel_dps2", "0.9", 2.0);
  EXPECT_EQ(unowned.status, Status::timeout);
  EXPECT_THAT(unowned.reason, HasSubstr("no process holding mdoes listening on gondola/parameter_set"));
  EXPECT_THAT(unowned.reason, HasSubstr("components seen: modes"));
}

}  // namespace
}  // namespace gondola::dds

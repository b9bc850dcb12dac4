// A fault as the ground sees it over DDS: a real PivotLoop behind a real bridge on the real-time
// executor, in this process, fed its RW state and RW-loop telemetry over DDS by this test (as the
// acs process would send them). A finite but absurd wheel speed makes its command non-finite: the
// pivot enters fault, the event arrives on gondola/events with its key and severity fatal, the
// heartbeat and the task timing count it and name it, and its command topic carries DAC 0. A
// resume (the reserved name on gondola/parameter_set) is accepted once the input is sane again,
// and refused, with the state, when the pivot is already running. Private DDS domain 188.
#include <atomic>
#include <thread>

#include <fastdds/dds/publisher/DataWriter.hpp>
#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <gondola/msg/azimuth.h>

#include "components/azimuth/reaction_wheel_loop.hpp"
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
using json = nlohmann::json;

constexpr int kDomain = 188;
constexpr double kTimeoutS = 10.0;

// Only pcm runs here; the acs process's outputs are written by the test.
const char* kDeployment = R"(<deployment name="fault-test" domain="188">
  <process name="pcm">
    <task name="frame" rate_hz="120">
      <component name="pivot" type="PivotLoop">
        <param name="g_1">10000</param>
      </component>
    </task>
  </process>
  <process name="acs">
    <task name="fast" rate_hz="13000">
      <component name="plant" type="GondolaPlant"/>
      <component name="az" type="ReactionWheelLoop"/>
    </task>
  </process>
  <connect from="plant.rw_state" to="pivot.rw_state"/>
  <connect from="az.telemetry" to="pivot.az_loop"/>
  <telemetry port="pivot.pivot_command" rate_hz="40"/>
</deployment>
)";

Registry& registry() {
  static Registry r = [] {
    Registry x;
    x.add<azimuth::ReactionWheelLoop>("ReactionWheelLoop", "RW loop");
    x.add<pivot::PivotLoop>("PivotLoop", "pivot loop");
    x.add<sim::GondolaPlant>("GondolaPlant", "plant");
    return x;
  }();
  return r;
}

class FaultOnDds : public ::testing::Test {
 protected:
  void SetUp() override {
    spec_ = parse_deployment(kDeployment, "fault-test.xml");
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

    acs_ = std::make_unique<Participant>(kDomain, "test-acs", "");
    rw_state_ = acs_->writer("plant/rw_state", *find_glue(type_name_of<msg::RwState>()), false);
    az_loop_ = acs_->writer("az/telemetry", *find_glue(type_name_of<msg::AzLoopTelemetry>()), false);
    acs_thread_ = std::thread([this] {
      msg::RwState rw;
      msg::AzLoopTelemetry az;
      uint64_t seq = 0;
      while (!stop_) {
        rw.header().seq(++seq);
        rw.speed_dps(wheel_dps_.load());
        az.header().seq(seq);
        rw_state_->write(&rw);
        az_loop_->write(&az);
        std::this_thread::sleep_for(std::chrono::milliseconds(5));
      }
    });
  }
  void TearDown() override {
    stop_ = true;
    acs_thread_.join();
    bridge_->stop();
    executor_->stop();
  }

  // The next sample of `topic` for which `wanted` holds, as JSON, within `seconds`.
  template <class Wanted>
  static json next_where(TopicSubscription& sub, Wanted wanted, double seconds) {
    const int64_t deadline = monotonic_ns() + static_cast<int64_t>(seconds * 1e9);
    TopicSample s;
    while (monotonic_ns() < deadline)
      if (sub.next(s, 0.5)) {
        json j = json::parse(s.json);
        if (wanted(j)) return j;
      }
    return json();
  }

  Component& pivot() { return *assembly_->component("pivot"); }

  DeploymentSpec spec_;
  std::unique_ptr<Assembly> assembly_;
  std::unique_ptr<RealtimeExecutor> executor_;
  std::unique_ptr<Bridge> bridge_;
  std::unique_ptr<Participant> acs_;
  fdds::DataWriter* rw_state_ = nullptr;
  fdds::DataWriter* az_loop_ = nullptr;
  std::atomic<double> wheel_dps_{1.0};
  std::atomic<bool> stop_{false};
  std::thread acs_thread_;
};

TEST_F(FaultOnDds, AFaultShowsAsAKeyedFatalEventAndOnTheHeartbeatAndResumeBringsItBack) {
  TopicSubscription events(kDomain, "gondola/events", kTimeoutS);
  TopicSubscription heartbeat(kDomain, "gondola/heartbeat", kTimeoutS);
  TopicSubscription timing(kDomain, "gondola/timing", kTimeoutS);
  TopicSubscription command(kDomain, "tlm/pivot/pivot_command", kTimeoutS);
  // Running on sane inputs first: g_1 * 1 deg/s = 10000 counts.
  const json running = next_where(command, [](const json& j) { return j.value("dac_counts", -1) == 10000; }, kTimeoutS);
  ASSERT_FALSE(running.is_null()) << "the pivot never commanded 10000 counts from 1 deg/s";

  wheel_dps_ = 1e308;  // finite, so not an input fault: g_1 times it overflows inside the law
  const json event =
      next_where(events, [](const json& j) { return j.value("key", std::string()) == "command_non_finite"; }, kTimeoutS);
  ASSERT_FALSE(event.is_null()) << "no command_non_finite event on gondola/events";
  EXPECT_EQ(event["component_name"], "pivot");
  EXPECT_EQ(event["severity"], 3);
  EXPECT_THAT(event["text"].get<std::string>(), HasSubstr("pivot command is not finite"));
  EXPECT_EQ(pivot().state(), Lifecycle::fault);

  const json hb = next_where(heartbeat, [](const json& j) { return j.value("components_fault", -1) == 1; }, kTimeoutS);
  ASSERT_FALSE(hb.is_null()) << "no heartbeat counted the fault";
  EXPECT_EQ(hb["process_name"], "pcm");
  EXPECT_EQ(hb["components_safe"], 0);
  EXPECT_EQ(hb["first_fault_component"], "pivot");
  EXPECT_EQ(hb["first_fault_key"], "command_non_finite");
  const json task = next_where(timing, [](const json& j) { return j.value("components_fault", -1) == 1; }, kTimeoutS);
  ASSERT_FALSE(task.is_null());
  EXPECT_EQ(task["task_name"], "frame");
  EXPECT_EQ(task["first_fault_component"], "pivot");
  EXPECT_EQ(task["first_fault_key"], "command_non_finite");
  const json held = next_where(command, [](const json& j) { return j.value("dac_counts", -1) == 0; }, kTimeoutS);
  ASSERT_FALSE(held.is_null()) << "the pivot's command did not go to 0 in fault";

  Commander commander(kDomain);
  wheel_dps_ = 1.0;  // the input is sane again, but the fault stays until the ground resumes it
  std::this_thread::sleep_for(std::chrono::milliseconds(100));
  EXPECT_EQ(pivot().state(), Lifecycle::fault);
  const CommandOutcome resumed = commander.set_parameter("pivot", "resume", "", kTimeoutS);
  EXPECT_EQ(resumed.status, Status::accepted) << resumed.reason;
  EXPECT_EQ(resumed.value, "running");
  const json again = next_where(command, [](const json& j) { return j.value("dac_counts", -1) == 10000; }, kTimeoutS);
  EXPECT_FALSE(again.is_null()) << "the pivot did not command again after resume";
  const json clear = next_where(heartbeat, [](const json& j) { return j.value("components_fault", -1) == 0; }, kTimeoutS);
  ASSERT_FALSE(clear.is_null());
  EXPECT_EQ(clear["first_fault_component"], "");

  const CommandOutcome refused = commander.set_parameter("pivot", "resume", "", kTimeoutS);
  EXPECT_EQ(refused.status, Status::refused);
  EXPECT_THAT(refused.reason, HasSubstr("pivot is running, not in fault or safe"));
  EXPECT_EQ(refused.value, "running");
}

}  // namespace
}  // namespace gondola::dds

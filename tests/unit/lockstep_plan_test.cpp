// What each process of a lockstep run (gondola launch --sim-time) computes from the deployment
// alone: the links between processes, numbered the same everywhere, who reads them at what rate
// and latency, and how far a process may run ahead of those writing to it.
#include "runtime/lockstep_plan.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

namespace gondola {
namespace {

using ::testing::HasSubstr;

// acs (13 kHz) and pcm (120 Hz) feed each other one writer period late; the monitor only listens.
const char* kThreeProcesses = R"(<deployment name="t">
  <process name="acs">
    <task name="fast" rate_hz="13000"><component name="plant" type="P"/></task>
  </process>
  <process name="pcm">
    <task name="frame" rate_hz="120"><component name="modes" type="M"/></task>
  </process>
  <process name="monitor">
    <task name="console" rate_hz="10"><component name="mon" type="L"/></task>
  </process>
  <connect from="plant.pointing" to="modes.pointing" latency_ticks="1"/>
  <connect from="modes.request" to="plant.request" latency_ticks="1"/>
  <connect from="plant.pointing" to="mon.pointing"/>
  <connect from="modes.status" to="mon.status" latency_ticks="2"/>
</deployment>)";

TEST(LockstepPlan, LinksAreNumberedInFileOrderTheSameInEveryProcess) {
  const DeploymentSpec spec = parse_deployment(kThreeProcesses, "t.xml");
  const LockstepPlan acs = lockstep_plan(spec, "acs"), pcm = lockstep_plan(spec, "pcm");
  EXPECT_EQ(acs.link_count, 3);
  EXPECT_EQ(pcm.link_count, 3);
  ASSERT_EQ(acs.out.size(), 1u);
  EXPECT_EQ(acs.out[0].output.str(), "plant.pointing");
  EXPECT_EQ(acs.out[0].index, 0);
  ASSERT_EQ(pcm.in.size(), 1u);
  EXPECT_EQ(pcm.in[0].index, 0);  // the same link, seen from its reader
  ASSERT_EQ(pcm.out.size(), 2u);
  EXPECT_EQ(pcm.out[0].output.str(), "modes.request");
  EXPECT_EQ(pcm.out[1].output.str(), "modes.status");
  EXPECT_EQ(pcm.out[1].index, 2);
  EXPECT_THAT(acs.peers, ::testing::ElementsAre("pcm", "monitor"));
}

TEST(LockstepPlan, ReadersCarryTheirTaskRateAndTheLatencyInWriterPeriods) {
  const LockstepPlan acs = lockstep_plan(parse_deployment(kThreeProcesses, "t.xml"), "acs");
  const auto& readers = acs.out[0].readers;  // plant.pointing, written at 13 kHz
  ASSERT_EQ(readers.size(), 2u);
  EXPECT_EQ(readers[0].process, "pcm");
  EXPECT_DOUBLE_EQ(readers[0].rate.hz(), 120.0);
  EXPECT_EQ(readers[0].latency_ns, 76'923);  // one 13 kHz period, rounded down
  EXPECT_EQ(readers[1].process, "monitor");
  EXPECT_EQ(readers[1].latency_ns, 0);
}

TEST(LockstepPlan, AProcessMayRunAheadByTheLeastLatencyOfEachWriterToIt) {
  const DeploymentSpec spec = parse_deployment(kThreeProcesses, "t.xml");
  EXPECT_EQ(lockstep_plan(spec, "acs").lookahead_ns, (std::map<std::string, int64_t>{{"pcm", 8'333'333}}));
  EXPECT_EQ(lockstep_plan(spec, "pcm").lookahead_ns, (std::map<std::string, int64_t>{{"acs", 76'923}}));
  // The monitor: 0 from acs, and the least of its links from pcm (two frames).
  EXPECT_EQ(lockstep_plan(spec, "monitor").lookahead_ns,
            (std::map<std::string, int64_t>{{"acs", 0}, {"pcm", 16'666'666}}));
  EXPECT_NO_THROW(check_lockstep(spec));
}

TEST(LockstepPlan, ALoopOfLinksWithoutLatencyIsRefusedWithTheLinksNamed) {
  std::string xml = kThreeProcesses;
  for (const std::string late : {R"(to="modes.pointing" latency_ticks="1")", R"(to="plant.request" latency_ticks="1")"})
    xml.replace(xml.find(late), late.size(), late.substr(0, late.find(' ')));
  const DeploymentSpec spec = parse_deployment(xml, "t.xml");
  const LockstepPlan acs = lockstep_plan(spec, "acs");
  EXPECT_EQ(acs.lookahead_ns.at("pcm"), 0);
  try {
    check_lockstep(spec);
    FAIL() << "a loop without latency was accepted";
  } catch (const DeploymentError& e) {
    const std::string what = e.problems().front().where.str() + ": " + e.problems().front().message;
    EXPECT_THAT(what, HasSubstr("t.xml:11: <connect>: on simulated time across processes these links form a loop "
                                "with no latency (plant.pointing -> modes.pointing, modes.request -> plant.request)"));
  }
}

}  // namespace
}  // namespace gondola

// The soak's fault files (soak/fault_plan.hpp): what each kind of fault needs, the errors that
// name the line, and the schedule the cycles draw from their seeds.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <set>

#include "runtime/process/deployment_check.hpp"
#include "runtime/registry.hpp"
#include "soak/fault_plan.hpp"

namespace gondola::soak {
namespace {

using ::testing::HasSubstr;

std::string problems_of(const std::string& xml) {
  try {
    parse_fault_plan(xml, "plan.xml");
  } catch (const DeploymentError& e) {
    return e.what();
  }
  return "";
}

const DeploymentSpec& soak_deployment() {
  static const DeploymentSpec spec =
      process::load_checked_deployment(std::string(GONDOLA_SOURCE_DIR) + "/deploy/soak.xml", all_components());
  return spec;
}

TEST(FaultPlan, EveryKindReadsWithWhatItNeeds) {
  const FaultPlan p = parse_fault_plan(R"(<faults name="k" settle_s="5">
    <fault t_s="10" kind="kill" process="pcm"/>
    <fault t_s="20" kind="stop" process="acs" for_s="2"/>
    <fault t_s="30" kind="link_down" for_s="3"/>
    <fault t_s="40" kind="packet_loss" percent="20" for_s="10"/>
    <fault t_s="60" kind="rogue" count="40"/>
  </faults>)", "plan.xml");
  ASSERT_EQ(p.faults.size(), 5u);
  EXPECT_EQ(p.settle_s, 5);
  EXPECT_EQ(p.faults[0].label(), "kill pcm");
  EXPECT_EQ(p.faults[1].label(), "stop acs 2 s");
  EXPECT_EQ(p.faults[2].label(), "link down 3 s");
  EXPECT_EQ(p.faults[3].label(), "packet loss 20 % 10 s");
  EXPECT_EQ(p.faults[4].label(), "rogue ground x40");
  EXPECT_EQ(p.faults[1].ends_s(), 22);
  EXPECT_EQ(p.faults[3].where.line, 5);
}

TEST(FaultPlan, AFaultMissingWhatItsKindNeedsIsRefusedWithItsLine) {
  EXPECT_THAT(problems_of(R"(<faults>
    <fault t_s="10" kind="stop" process="acs"/></faults>)"),
              HasSubstr("plan.xml:2: <fault>: kind=\"stop\" needs for_s (e.g. for_s=\"2\")"));
  EXPECT_THAT(problems_of(R"(<faults><fault t_s="10" kind="kill"/></faults>)"), HasSubstr("needs process"));
  EXPECT_THAT(problems_of(R"(<faults><fault kind="kill" process="pcm"/></faults>)"), HasSubstr("missing attribute t_s"));
  EXPECT_THAT(problems_of(R"(<faults><fault t_s="1" kind="link_down" for_s="2" process="pcm"/></faults>)"),
              HasSubstr("kind=\"link_down\" takes no process"));
  EXPECT_THAT(problems_of(R"(<faults><fault t_s="1" kind="packet_loss" for_s="2" percent="150"/></faults>)"),
              HasSubstr("percent"));
}

TEST(FaultPlan, UnknownKindsElementsAndAttributesAreNamed) {
  EXPECT_THAT(problems_of(R"(<faults><fault t_s="1" kind="reboot" process="pcm"/></faults>)"),
              HasSubstr("kind=\"reboot\" is not a fault; expected kill, stop, link_down, packet_loss or rogue"));
  EXPECT_THAT(problems_of(R"(<faults><falut t_s="1"/></faults>)"), HasSubstr("<falut>"));
  EXPECT_THAT(problems_of(R"(<faults><fault t_s="1" kind="kill" proces="pcm"/></faults>)"), HasSubstr("proces"));
  EXPECT_THAT(problems_of(R"(<faults/>)"), HasSubstr("nothing to inject"));
  EXPECT_THAT(problems_of(R"(<scenario/>)"), HasSubstr("root element must be <faults>"));
  EXPECT_THAT(problems_of(R"(<faults><cycle every_s="10" jitter_s="10"><fault kind="kill" process="pcm"/></cycle></faults>)"),
              HasSubstr("jitter_s must be less than every_s"));
}

TEST(FaultPlan, ACycleTakesEveryFaultOncePerPassInAnOrderItsSeedRepeats) {
  const std::string xml = R"(<faults settle_s="5">
    <cycle from_s="30" every_s="100" jitter_s="20" seed="7">
      <fault kind="kill" process="pcm"/>
      <fault kind="stop" process="acs" for_s="2"/>
      <fault kind="link_down" for_s="3"/>
    </cycle></faults>)";
  const auto a = schedule(parse_fault_plan(xml, "p.xml"), soak_deployment(), 3600);
  const auto b = schedule(parse_fault_plan(xml, "p.xml"), soak_deployment(), 3600);
  ASSERT_EQ(a.size(), 36u);  // 30 + 35 x 100 + up to 20 + 3 <= 3600
  for (std::size_t i = 0; i < a.size(); ++i) {
    EXPECT_EQ(a[i].label(), b[i].label());
    EXPECT_EQ(a[i].at_s, b[i].at_s);
    EXPECT_GE(a[i].at_s, 30 + 100.0 * i);
    EXPECT_LE(a[i].at_s, 50 + 100.0 * i);
  }
  for (std::size_t pass = 0; pass + 3 <= a.size(); pass += 3) {
    std::set<std::string> kinds;
    for (std::size_t i = pass; i < pass + 3; ++i) kinds.insert(kind_name(a[i].kind));
    EXPECT_EQ(kinds.size(), 3u) << "pass " << pass / 3;
  }
  const auto other = schedule(parse_fault_plan(
      std::string(xml).replace(xml.find("seed=\"7\""), 8, "seed=\"8\""), "p.xml"), soak_deployment(), 3600);
  bool differs = false;
  for (std::size_t i = 0; i < a.size(); ++i) differs = differs || a[i].label() != other[i].label();
  EXPECT_TRUE(differs) << "another seed, another order";
}

std::string schedule_problems(const std::string& xml) {
  try {
    schedule(parse_fault_plan(xml, "p.xml"), soak_deployment(), 100);
  } catch (const DeploymentError& e) {
    return e.what();
  }
  return "";
}

TEST(FaultPlan, TheScheduleRefusesUnknownProcessesAndFaultsTooCloseTogether) {
  EXPECT_THAT(schedule_problems(R"(<faults><fault t_s="20" kind="kill" process="gps"/></faults>)"),
              HasSubstr("p.xml:1: <fault>: process=\"gps\" is not a process of"));
  EXPECT_THAT(schedule_problems(R"(<faults settle_s="10">
      <fault t_s="10" kind="stop" process="pcm" for_s="5"/>
      <fault t_s="20" kind="kill" process="acs"/>
    </faults>)"),
              HasSubstr("kill acs at 20.0 s starts 5.0 s after stop pcm 5 s (p.xml:2: <fault>) ended; the plan's settle_s is 10.0 s"));
  // A cycle's fault naming no process of the deployment is named once, not once per pass.
  const std::string cycle = schedule_problems(R"(<faults><cycle every_s="20">
      <fault kind="kill" process="gps"/></cycle></faults>)");
  EXPECT_EQ(cycle.find("gps"), cycle.rfind("gps")) << cycle;
}

TEST(FaultPlan, FaultsThatWouldNotEndWithinTheSoakAreLeftOut) {
  const auto s = schedule(parse_fault_plan(R"(<faults>
      <fault t_s="10" kind="kill" process="pcm"/>
      <fault t_s="95" kind="packet_loss" percent="10" for_s="10"/>
    </faults>)", "p.xml"), soak_deployment(), 100);
  ASSERT_EQ(s.size(), 1u);
  EXPECT_EQ(s[0].label(), "kill pcm");
}

TEST(FaultPlan, TheShippedPlansReadAndFitTheirSoaks) {
  const auto shorter = schedule(load_fault_plan(std::string(GONDOLA_SOURCE_DIR) + "/deploy/faults/short.xml"),
                                soak_deployment(), 300);
  EXPECT_GE(shorter.size(), 10u);
  const auto hour = schedule(load_fault_plan(std::string(GONDOLA_SOURCE_DIR) + "/deploy/faults/hour.xml"),
                             soak_deployment(), 3600);
  EXPECT_GE(hour.size(), 20u);
  for (const auto* plan : {&shorter, &hour}) {
    std::set<std::string> kinds;
    for (const auto& f : *plan) kinds.insert(kind_name(f.kind));
    EXPECT_EQ(kinds.size(), 5u) << "every kind of fault";
  }
}

}  // namespace
}  // namespace gondola::soak

// Every topic name the rule makes is one the DDS specification's grammar allows (letters, digits,
// '_' and '/'), and the ground tools read the component back from any of them.
#include <gtest/gtest.h>

#include <cctype>
#include <string>

#include "runtime/topic_names.hpp"

namespace gondola {
namespace {

bool in_dds_grammar(const std::string& name) {
  if (name.empty()) return false;
  for (char c : name)
    if (!(std::isalnum(static_cast<unsigned char>(c)) || c == '_' || c == '/')) return false;
  return true;
}

TEST(TopicNames, PortsMapToSlashSeparatedNamesWithTheirKindInFront) {
  EXPECT_EQ(port_topic("az", "telemetry"), "az/telemetry");
  EXPECT_EQ(telemetry_topic("az", "telemetry"), "tlm/az/telemetry");
  EXPECT_EQ(command_topic("modes", "command"), "cmd/modes/command");
  for (const std::string& t : {port_topic("plant", "rw_state"), telemetry_topic("el", "status"),
                               command_topic("pivot", "mode_command"), port_topic("modes", "ack")})
    EXPECT_TRUE(in_dds_grammar(t)) << t;
}

TEST(TopicNames, TheComponentIsReadBackFromEveryKindOfTopic) {
  EXPECT_EQ(component_of_topic("az/telemetry"), "az");
  EXPECT_EQ(component_of_topic("tlm/az/telemetry"), "az");
  EXPECT_EQ(component_of_topic("cmd/modes/command"), "modes");
  EXPECT_EQ(component_of_topic("modes/ack"), "modes");
}

TEST(TopicNames, SystemTopicsAndNamesOfAnotherShapeBelongToNoComponent) {
  EXPECT_EQ(component_of_topic("gondola/heartbeat"), "");
  EXPECT_EQ(component_of_topic("rt/chatter"), "rt");  // two parts: indistinguishable from a port topic
  EXPECT_EQ(component_of_topic("chatter"), "");
  EXPECT_EQ(component_of_topic("a/b/c"), "");
  EXPECT_EQ(component_of_topic("tlm/az"), "");
  EXPECT_EQ(component_of_topic("/x"), "");
}

}  // namespace
}  // namespace gondola

#pragma once
// DDS topic names, from port names by one rule. The DDS specification's topic-name grammar
// allows letters, digits, '_' and '/' (Fast DDS accepts more; Cyclone DDS and others refuse a
// '.'), and component and port names are identifiers, so:
//   a connection crossing processes  "<component>/<port>"        (named after its output port)
//   an output delivering every sample "<component>/<port>"       (acknowledgements: "modes/ack")
//   a telemetry tap                   "tlm/<component>/<port>"
//   a command queue, for the ground   "cmd/<component>/<port>"
//   the system's own                  "gondola/<name>"            (heartbeat, timing, events, ...)
// Hence no component may be named gondola, tlm or cmd (the deployment check refuses them).
#include <array>
#include <string>
#include <string_view>

namespace gondola {

inline std::string port_topic(std::string_view component, std::string_view port) {
  return std::string(component) + "/" + std::string(port);
}
inline std::string telemetry_topic(std::string_view component, std::string_view port) {
  return "tlm/" + port_topic(component, port);
}
inline std::string command_topic(std::string_view component, std::string_view port) {
  return "cmd/" + port_topic(component, port);
}

inline constexpr std::array<std::string_view, 3> kReservedTopicRoots = {"gondola", "tlm", "cmd"};

// The component a topic of ours belongs to ("az" for az/telemetry, tlm/az/telemetry and
// cmd/az/command); empty for the system's gondola/... topics and for names not made by the rule.
inline std::string component_of_topic(std::string_view topic) {
  if (topic.rfind("gondola/", 0) == 0) return {};
  if (topic.rfind("tlm/", 0) == 0 || topic.rfind("cmd/", 0) == 0) topic.remove_prefix(4);
  const auto slash = topic.find('/');
  if (slash == std::string_view::npos || slash == 0 || topic.find('/', slash + 1) != std::string_view::npos) return {};
  return std::string(topic.substr(0, slash));
}

}  // namespace gondola

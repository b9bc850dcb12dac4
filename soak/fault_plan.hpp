#pragma once
// A soak's fault file (deploy/faults/NAME.xml): what goes wrong, and when.
//
//   <faults name="short" settle_s="20">
//     <fault t_s="30" kind="kill" process="pcm"/>                  SIGKILL (the launcher restarts it)
//     <fault t_s="60" kind="stop" process="acs" for_s="2"/>        SIGSTOP, SIGCONT for_s later
//     <fault t_s="90" kind="link_down" for_s="3"/>                 the link between the hosts down, then up
//     <fault t_s="120" kind="packet_loss" percent="20" for_s="10"/> that share of packets dropped both ways
//     <fault t_s="150" kind="rogue" count="40"/>                   malformed and out-of-range commands
//     <cycle from_s="60" every_s="150" jitter_s="20" seed="7">     these, shuffled, again and again
//       <fault kind="kill" process="pcm"/> ...                     until the soak's duration
//     </cycle>
//   </faults>
//
// settle_s: the least time between the end of one fault and the start of the next, so that each
// recovery is seen on its own.
#include <cstdint>
#include <string>
#include <vector>

#include "runtime/deployment.hpp"

namespace gondola::soak {

enum class FaultKind { kill, stop, link_down, packet_loss, rogue };
const char* kind_name(FaultKind kind);
inline constexpr const char* kFaultKinds = "kill, stop, link_down, packet_loss or rogue";

struct Fault {
  double at_s = 0;        // from the start of the soak
  FaultKind kind = FaultKind::kill;
  std::string process;    // kill, stop
  double for_s = 0;       // stop, link_down, packet_loss: how long it lasts
  double percent = 0;     // packet_loss
  int count = 0;          // rogue: how many bad commands
  Where where;
  double ends_s() const { return at_s + for_s; }
  std::string label() const;  // "kill pcm", "packet_loss 20 %", ...
};

struct FaultCycle {
  double from_s = 0, every_s = 0, jitter_s = 0;
  uint64_t seed = 1;
  std::vector<Fault> faults;  // at_s unused
  Where where;
};

struct FaultPlan {
  std::string file, name;
  double settle_s = 20;
  std::vector<Fault> faults;      // at fixed times
  std::vector<FaultCycle> cycles;
};

// Throws DeploymentError with file:line problems.
FaultPlan load_fault_plan(const std::string& path);
FaultPlan parse_fault_plan(const std::string& xml_text, const std::string& file_name);

// Every fault of the plan that starts before duration_s and ends by it, in time order: the fixed
// ones and the cycles' draws (repeatable from their seeds). Throws DeploymentError if a fault
// names a process the deployment does not have, or two faults come closer than settle_s.
std::vector<Fault> schedule(const FaultPlan& plan, const DeploymentSpec& deployment, double duration_s);

}  // namespace gondola::soak

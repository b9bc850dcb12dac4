// libFuzzer: any bytes as a soak's fault file (`gondola soak DEPLOY --faults FILE`): the parser
// either returns a plan or refuses it with a DeploymentError naming what was wrong; a plan it
// returns then schedules over an hour against a two-process deployment, or is refused the same
// way (an unknown process, faults too close together). Nothing else: no other exception, no
// crash, no hang (a cycle's draws end at the duration), no memory error under ASan/UBSan.
// Seeds: deploy/faults/ (scripts/fuzz.sh).
#include <cstddef>
#include <cstdint>
#include <string>

#include "soak/fault_plan.hpp"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, std::size_t size) {
  static const gondola::DeploymentSpec deployment = [] {
    gondola::DeploymentSpec d;
    d.file = "fuzz-deployment.xml";
    for (const char* name : {"acs", "pcm"}) {
      gondola::ProcessSpec p;
      p.name = name;
      d.processes.push_back(p);
    }
    return d;
  }();
  const std::string xml(reinterpret_cast<const char*>(data), size);
  try {
    const gondola::soak::FaultPlan plan = gondola::soak::parse_fault_plan(xml, "fuzz.xml");
    for (const auto& f : gondola::soak::schedule(plan, deployment, 3600))
      if (!(f.at_s >= 0 && f.ends_s() <= 3600)) __builtin_trap();  // the schedule keeps to the soak
  } catch (const gondola::DeploymentError& e) {
    if (e.problems().empty()) __builtin_trap();  // a refusal always says why
  }
  return 0;
}

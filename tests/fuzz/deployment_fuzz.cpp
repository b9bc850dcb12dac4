// libFuzzer: any bytes as a deployment file (`gondola check|run|launch DEPLOY.xml`): the loader
// either returns a deployment or refuses it with a DeploymentError naming what was wrong, and does
// nothing else (no other exception, no crash, no memory error under ASan/UBSan). Seeds: deploy/,
// tests/data/broken/ and tests/data/valid.xml (scripts/fuzz.sh).
#include <cstddef>
#include <cstdint>
#include <string>

#include "runtime/deployment.hpp"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, std::size_t size) {
  const std::string xml(reinterpret_cast<const char*>(data), size);
  try {
    const gondola::DeploymentSpec spec = gondola::parse_deployment(xml, "fuzz.xml");
    // What a loaded deployment promises the rest: every connection's latency is defined.
    for (const auto& c : spec.connections) (void)spec.latency_ns(c);
  } catch (const gondola::DeploymentError& e) {
    if (e.problems().empty()) __builtin_trap();  // a refusal always says why
  }
  return 0;
}

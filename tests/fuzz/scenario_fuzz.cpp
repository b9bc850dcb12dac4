// libFuzzer: any bytes as a scenario file (`gondola run|launch --scenario FILE`): the parser
// either returns a scenario whose values keep to the ranges it promises, or refuses it with a
// DeploymentError naming what was wrong; a scenario it returns is then checked against the real
// deploy/sim.xml and the component types it names (each <param> set on a fresh instance of its
// component, as `gondola run` does before anything starts), and for real time and for a lockstep
// run, each accepting it or refusing it the same way. Nothing else: no other exception, no crash,
// no memory error under ASan/UBSan. Seeds: sim/scenarios/, tests/data/broken-scenarios/.
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <string>

#include "runtime/deployment.hpp"
#include "runtime/registry.hpp"
#include "sim/closed_loop/scenario_file.hpp"

// The component types of deploy/sim.xml, kept in the link (runtime/registry.hpp): the target links
// their libraries, not gondola_components, which would bring the DDS side (README.md).
#define GONDOLA_FUZZ_TYPES(X)                                                                                   \
  X(GondolaPlant) X(ReactionWheelLoop) X(ClosedLoopScorer) X(SkyClock) X(ScenarioPlayer) X(ObservingModes) \
  X(HalfWavePlate) X(PivotLoop) X(ElevationDrive) X(PointingEstimator)
#define GONDOLA_FUZZ_DECLARE(Type) extern "C" void gondola_component_anchor_##Type();
#define GONDOLA_FUZZ_CALL(Type) gondola_component_anchor_##Type();
GONDOLA_FUZZ_TYPES(GONDOLA_FUZZ_DECLARE)

namespace {

void refused(const gondola::DeploymentError& e) {
  if (e.problems().empty()) __builtin_trap();  // a refusal always says why
  for (const auto& p : e.problems())
    if (p.message.empty()) __builtin_trap();
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, std::size_t size) {
  using namespace gondola;
  static const DeploymentSpec deployment = [] {
    GONDOLA_FUZZ_TYPES(GONDOLA_FUZZ_CALL)
    return load_deployment(GONDOLA_SOURCE_DIR "/deploy/sim.xml");
  }();
  const std::string xml(reinterpret_cast<const char*>(data), size);
  closed_loop::Scenario s;
  try {
    s = closed_loop::parse_scenario(xml, "fuzz.xml");
  } catch (const DeploymentError& e) {
    refused(e);
    return 0;
  }
  // What the parser promises of what it accepts (scenario_file.cpp).
  if (!(s.duration_s >= 0.001 && s.duration_s <= 1e7)) __builtin_trap();
  for (const auto& c : s.commands) {
    if (c.at_ns < 0 || c.at_ns > static_cast<int64_t>(1e16) + 1 || c.command.mode() > 3) __builtin_trap();
    for (double v : {c.command.az_deg(), c.command.el_deg(), c.command.center_az_deg(), c.command.amplitude_deg(),
                     c.command.accel_dps2(), c.command.el_step_deg()})
      if (!(std::fabs(v) <= 1e6)) __builtin_trap();  // also false for NaN
  }
  for (const auto& st : s.stalls)
    if (!(st.every_ms >= 0.01 && st.for_ms >= 0.001 && st.for_ms <= st.every_ms)) __builtin_trap();
  for (const auto& d : s.delays)
    if (d.to.component.empty() || d.to.port.empty() || !(d.latency_ms >= 0) || !(d.jitter_ms >= 0)) __builtin_trap();

  const auto accepted_or_refused = [](const auto& check) {
    try {
      check();
    } catch (const DeploymentError& e) {
      refused(e);
    }
  };
  accepted_or_refused([&] { closed_loop::check_scenario(s, deployment, component_registry()); });
  accepted_or_refused([&] { closed_loop::check_scenario_for_real_time(s); });
  accepted_or_refused([&] { closed_loop::check_scenario_for_lockstep(s, deployment); });
  return 0;
}

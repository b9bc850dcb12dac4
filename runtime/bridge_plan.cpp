#include "runtime/bridge_plan.hpp"

#include "runtime/assembly.hpp"
#include "runtime/component.hpp"
#include "runtime/topic_names.hpp"

namespace gondola {

std::vector<PlannedEndpoint> bridge_plan(const Assembly& assembly) {
  std::vector<PlannedEndpoint> plan;
  for (const RemoteEndpoint& r : assembly.remote_endpoints()) plan.push_back({r.topic(), r.outgoing, r.local_port});
  for (const TelemetrySpec& t : assembly.spec().telemetry) {
    Component* c = assembly.component(t.port.component);
    if (!c) continue;  // another process's
    plan.push_back({telemetry_topic(t.port.component, t.port.port), true, c->find_port(t.port.port),
                    static_cast<int64_t>(1e9 / t.rate_hz)});
  }
  for (Component* c : assembly.components()) {
    for (InputBase* in : c->inputs())
      if (in->kind() == InputKind::Queued) plan.push_back({command_topic(c->name(), in->name()), false, in, 0, true});
    for (OutputBase* out : c->outputs())
      if (out->delivery() == Delivery::every) plan.push_back({port_topic(c->name(), out->name()), true, out});
  }
  return plan;
}

}  // namespace gondola

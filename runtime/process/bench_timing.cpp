#include "runtime/process/bench_timing.hpp"

#include <chrono>
#include <thread>

#include "runtime/process/report_json.hpp"
#include "runtime/component.hpp"
#include "runtime/rt_executor.hpp"

namespace gondola::process {

namespace {

class EmptyComponent final : public Component {
 public:
  EmptyComponent() : Component("empty") {}

 protected:
  void on_step(const Tick&) override {}
};

}  // namespace

nlohmann::json run_timing_probe(const TimingProbeOptions& o) {
  EmptyComponent component;
  component.start();
  char rate_text[64];
  std::snprintf(rate_text, sizeof rate_text, "%.6f", o.rate_hz);
  Task task("probe", Rate::parse(rate_text), TaskOptions{o.priority, o.cpu});
  task.add(component);
  RealtimeOptions ro;
  ro.spin_ns = static_cast<int64_t>(o.spin_us * 1000);
  RealtimeExecutor executor(ro);
  executor.add(task);
  executor.start();
  std::this_thread::sleep_for(std::chrono::duration<double>(o.seconds));
  executor.stop();

  const TaskStats& s = task.stats();
  nlohmann::json j;
  j["rate_hz"] = task.rate().hz();
  j["seconds"] = o.seconds;
  j["ticks"] = s.ticks.load();
  j["slips"] = s.slips.load();
  j["expected_ticks"] = static_cast<uint64_t>(o.seconds * o.rate_hz);
  j["realtime"] = executor.realtime();
  if (!executor.realtime()) j["realtime_warning"] = executor.realtime_warning();
  j["priority"] = o.priority;
  j["cpu"] = o.cpu;
  j["spin_us"] = o.spin_us;
  j["lateness_us"] = histogram_us(s.lateness_ns);
  j["exec_us"] = histogram_us(s.exec_ns);
  j["late_by_more_than_a_period"] = s.lateness_ns.fraction_above(task.rate().period_ns());
  j["machine"] = machine_description();
  return j;
}

}  // namespace gondola::process

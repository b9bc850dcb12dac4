// Per-tick cost of the simulated executor stepping N trivial components that each read a port,
// add one and write a port — against a hand-written loop doing the same arithmetic on an array.
// The ratio is the price of the component model (ports with headers, sequence numbers and
// stamps, the executor's release bookkeeping); see README.md for the numbers on this machine.
#include <benchmark/benchmark.h>

#include <memory>
#include <vector>

#include <gondola/msg/header.h>

#include "runtime/component.hpp"
#include "runtime/sim_executor.hpp"

namespace gondola {
namespace {

class Relay final : public Component {
 public:
  explicit Relay(std::string name) : Component(std::move(name)) {}
  Input<msg::Scalar> in{*this, "in", INT64_MAX};
  Output<msg::Scalar> out{*this, "out"};

 protected:
  void on_step(const Tick&) override {
    sample_.value((in.has_value() ? in->value() : 0.0) + 1.0);
    out.write(sample_);
  }

 private:
  msg::Scalar sample_;
};

void BM_SimulatedExecutorChain(benchmark::State& state) {
  const int n = static_cast<int>(state.range(0));
  std::vector<std::unique_ptr<Relay>> chain;
  Task task("fast", Rate::parse("13000"));
  for (int i = 0; i < n; ++i) {
    chain.push_back(std::make_unique<Relay>(std::string("r").append(std::to_string(i))));
    if (i > 0) chain[i - 1]->out.connect(chain[i]->in, Link::same_thread);
    chain.back()->start();
    task.add(*chain.back());
  }
  SimulatedExecutor ex;
  ex.add(task);
  int64_t t = 0;
  for (auto _ : state) {
    t += 76923;
    ex.run_until(t + 1);  // exactly one release per iteration
  }
  benchmark::DoNotOptimize(chain.back()->out.latest().msg.value());
  state.counters["components"] = n;
  state.counters["s_per_component"] =
      benchmark::Counter(static_cast<double>(state.iterations()) * n, benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
}

void BM_HandWrittenChain(benchmark::State& state) {
  const int n = static_cast<int>(state.range(0));
  std::vector<double> values(static_cast<std::size_t>(n), 0.0);
  std::vector<uint64_t> seq(static_cast<std::size_t>(n), 0);
  int64_t t = 0;
  for (auto _ : state) {
    t += 76923;
    double carried = 0.0;
    for (int i = 0; i < n; ++i) {
      values[static_cast<std::size_t>(i)] = carried + 1.0;
      ++seq[static_cast<std::size_t>(i)];
      carried = values[static_cast<std::size_t>(i)];
    }
    benchmark::DoNotOptimize(values.data());
    benchmark::DoNotOptimize(t);
    benchmark::ClobberMemory();
  }
  state.counters["components"] = n;
  state.counters["s_per_component"] =
      benchmark::Counter(static_cast<double>(state.iterations()) * n, benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
}

BENCHMARK(BM_SimulatedExecutorChain)->Arg(1)->Arg(10)->Arg(100);
BENCHMARK(BM_HandWrittenChain)->Arg(1)->Arg(10)->Arg(100);

}  // namespace
}  // namespace gondola

BENCHMARK_MAIN();

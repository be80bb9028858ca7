// Run benchmarks: whole simulations of the shipped scenarios (the paper's cases and the 100-agent
// swarm also to 1000 steps, the swarm on two planner threads too) and of the ten-agent swarm
// (bench/swarm-10.yaml), trace serialised as `jamsim run` writes it (into a sink that only
// counts bytes, so the disk is not timed). Reports steps per second; the swarm also runs with two
// planner threads. Names are run/<scenario>/steps=<n>[/threads=2], and capacity/threads=<1|2> for
// a check of how much of the machine's second core was there.
#include <benchmark/benchmark.h>

#include <algorithm>
#include <filesystem>
#include <string>
#include <thread>
#include <vector>

#include "app/run/simulation.hpp"

namespace jamsim::bench {
namespace {

namespace fs = std::filesystem;

class CountingWriter final : public LineWriter {
 public:
  void write_line(std::string_view line) override { bytes += line.size() + 1; }
  std::size_t bytes = 0;
};

void register_run(const fs::path& file, Step steps, int threads) {
  Scenario s = load_scenario(file.string());
  s.planner.threads = threads;
  std::string name = "run/" + s.name + "/steps=" + std::to_string(steps);
  if (threads > 1) name += "/threads=" + std::to_string(threads);
  benchmark::RegisterBenchmark(
      name.c_str(),
      [s, steps](benchmark::State& state) {
        RunOptions options;
        options.steps = steps;
        std::size_t bytes = 0;
        for (auto _ : state) {
          CountingWriter trace;
          const RunSummary summary = run_simulation(s, options, &trace, nullptr);
          benchmark::DoNotOptimize(summary);
          bytes = trace.bytes;
        }
        state.counters["steps_per_s"] = benchmark::Counter(
            static_cast<double>(steps), benchmark::Counter::kIsIterationInvariantRate);
        state.counters["trace_bytes"] = static_cast<double>(bytes);
      })
      ->Unit(benchmark::kMillisecond)
      ->UseRealTime();
}

// The same fixed arithmetic split over 1 or 2 threads that share nothing. On a shared virtual
// machine the second core is not always there; this says how much of it was while the
// benchmarks ran, so that the planner's 1 -> 2 thread figures can be read against it.
void register_capacity(int threads) {
  benchmark::RegisterBenchmark(("capacity/threads=" + std::to_string(threads)).c_str(),
                               [threads](benchmark::State& state) {
                                 constexpr long kTerms = 40'000'000;
                                 for (auto _ : state) {
                                   std::vector<double> sums(static_cast<std::size_t>(threads));
                                   std::vector<std::thread> crew;
                                   for (int t = 0; t < threads; ++t)
                                     crew.emplace_back([&sums, t, threads] {
                                       double x = 0.0;
                                       for (long i = t; i < kTerms; i += threads)
                                         x += 1.0 / (static_cast<double>(i) + 1.0);
                                       sums[static_cast<std::size_t>(t)] = x;
                                     });
                                   for (std::thread& c : crew) c.join();
                                   benchmark::DoNotOptimize(sums.data());
                                 }
                               })
      ->Unit(benchmark::kMillisecond)
      ->UseRealTime();
}

}  // namespace
}  // namespace jamsim::bench

int main(int argc, char** argv) {
  namespace fs = std::filesystem;
  const fs::path root = JAMSIM_SOURCE_DIR;
  std::vector<fs::path> shipped;
  for (const auto& entry : fs::directory_iterator(root / "scenarios"))
    if (entry.path().extension() == ".yaml") shipped.push_back(entry.path());
  std::sort(shipped.begin(), shipped.end());
  for (const fs::path& p : shipped) {
    const jamsim::Scenario s = jamsim::load_scenario(p.string());
    // The paper's cases also run to 1000 steps, the length the whole-run target names.
    jamsim::bench::register_run(p, s.steps, 1);
    if (s.name.rfind("paper-case-", 0) == 0) jamsim::bench::register_run(p, 1000, 1);
    // Issue 18's swarm target: 1000 steps, on one planner thread and on two.
    if (s.name == "swarm-100-geometric")
      for (const int threads : {1, 2}) jamsim::bench::register_run(p, 1000, threads);
  }
  const fs::path swarm = root / "bench" / "swarm-10.yaml";
  jamsim::bench::register_run(swarm, 100, 1);
  jamsim::bench::register_run(swarm, 100, 2);
  jamsim::bench::register_capacity(1);
  jamsim::bench::register_capacity(2);
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 2;
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}

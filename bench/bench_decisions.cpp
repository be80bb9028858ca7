// Decision benchmarks: one exact decision of either player, by the real planner (1 and 2
// threads) and by the plain baseline, over the paper's graph and a ladder of graphs. Before
// anything is timed, every case the baseline can finish is planned by both and the plans are
// compared; a difference fails the program. Cases too large for a planner (its node cap, or an
// estimate far over it) are left out and listed on stderr.
//
// Own flags (before Google Benchmark's): --cases=quick|full|target, --baseline_nodes=N,
// --planner_nodes=N, --threads_everywhere (time 2 threads on small cases too),
// --parallel_min_work=N (PlannerOptions::parallel_min_work, to tune it), --repeat=N (plan the
// selected cases N times each, untimed: for callgrind), --paired=N (N back-to-back rounds of the
// planner, the baseline, 2 threads and two copies per case; prints the rounds' median ratios,
// see paired_cases). Benchmark names are
// decision/<case>/<planner|baseline|planner_t2|planner_x2>; planner_x2 is two single-thread
// copies of the decision at once (TwoCopies), where planner_t2 is timed.
#include <benchmark/benchmark.h>

#include <algorithm>
#include <barrier>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <functional>
#include <iterator>
#include <optional>
#include <regex>
#include <string>
#include <thread>
#include <utility>
#include <vector>

#include "bench/cases.hpp"
#include "players/game/tie_break.hpp"
#include "players/search/baseline_planner.hpp"
#include "players/search/rolling_horizon.hpp"

namespace jamsim::bench {
namespace {

struct Settings {
  std::string cases = "quick";
  std::uint64_t baseline_nodes = 3'000'000;
  std::uint64_t planner_nodes = 30'000'000;
  std::string filter = ".";
  bool threads_only_large = true;
  std::size_t parallel_min_work = PlannerOptions{}.parallel_min_work;
  int repeat = 0;
  int paired = 0;
};

std::vector<DecisionCase> case_list(const std::string& which) {
  std::vector<DecisionCase> out;
  auto both = [&](DecisionCase c) {
    c.who = Role::attacker;
    out.push_back(c);
    c.who = Role::defender;
    out.push_back(c);
  };
  const std::vector<Family> ladder = {Family::path, Family::cycle, Family::star, Family::complete,
                                      Family::random};
  if (which == "target") {
    for (int m = 4; m <= 6; ++m)
      for (const Family f : ladder)
        for (int b = 1; b <= 3; ++b)
          if (agents_for(f, m) > 0) both({f, m, 3, 3, b, Role::attacker});
    both({Family::random, 15, 3, 3, 2, Role::attacker});
    return out;
  }
  for (int h = 1; h <= 4; ++h)
    for (int b = 1; b <= 3; ++b) {
      both({Family::paper, 2, h, h, b, Role::attacker});
      if (h > 1) both({Family::paper, 2, h, h - 1, b, Role::attacker});  // case 1's asymmetry
    }
  const bool full = which == "full";
  const std::vector<int> ms = full ? std::vector<int>{2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12}
                                   : std::vector<int>{2, 3, 4, 5, 6, 8, 10, 12};
  for (const Family f : ladder)
    for (const int m : ms) {
      if (agents_for(f, m) == 0) continue;
      for (int h = 1; h <= 4; ++h) {
        // The quick set keeps every horizon on the random graphs and h = 3 on the others.
        if (!full && f != Family::random && h != 3) continue;
        for (int b = 1; b <= 3; ++b) both({f, m, h, h, b, Role::attacker});
      }
    }
  for (int m = 4; m <= 6; ++m)
    for (int b = 1; b <= 3; ++b) both({Family::random, m, 3, 2, b, Role::attacker});
  both({Family::random, 15, 3, 3, 2, Role::attacker});
  both({Family::random, 15, 3, 3, 1, Role::attacker});
  return out;
}

// The root's move pairs: the baseline visits about the sum of its powers.
double baseline_estimate(const Snapshot& s) {
  const JamGame game(s);
  std::vector<AttackerMove> attacks;
  if (s.who == Role::defender)
    attacks.push_back({to_mask_action(*s.attacker_now), 0, 0.0});
  else
    game.attacker_moves(s.k, s.spent[0], attacks);
  double pairs = 0.0;
  std::vector<Mask> replies;
  for (const AttackerMove& a : attacks) {
    game.defender_moves(s.k, s.spent[1], a.action, replies);
    pairs += static_cast<double>(replies.size());
  }
  // Later stages have at least the root's budget: use the full branching there.
  std::vector<AttackerMove> all;
  game.attacker_moves(s.k, s.spent[0], all);
  const double full =
      static_cast<double>(all.size()) * (pairs / static_cast<double>(attacks.size()));
  const int h = s.spec->player(s.who).horizon;
  double total = 1.0;
  double level = pairs;
  for (int d = 1; d < h; ++d) {
    total += level;
    level *= full;
  }
  return total;
}

bool same_plan(const Plan& a, const Plan& b) {
  return a.actions == b.actions && a.has_value == b.has_value && ties(a.value, b.value);
}

struct Prepared {
  DecisionCase c;
  Snapshot snapshot;
  std::uint64_t nodes = 0;
  std::uint64_t baseline_nodes = 0;
};

int failures = 0;

// A timed planner: no node cap (the cases were sized when registered).
PlannerOptions timed_options(int threads = 1,
                             std::size_t min_work = PlannerOptions{}.parallel_min_work) {
  PlannerOptions o;
  o.node_limit = UINT64_MAX;
  o.threads = threads;
  o.parallel_min_work = min_work;
  return o;
}

// Two copies of one single-thread decision at once, each on a thread of its own with a planner
// of its own: they share nothing but the snapshot, so 2 x planner / (their time) is what this
// machine gives this very work from a second core (shared caches, memory, a host's other
// guests), which no split of one search over two threads can beat. The second thread lives as
// long as the object, so that its scratch frames are faulted in once, as in a run.
class TwoCopies {
 public:
  explicit TwoCopies(const Snapshot& snapshot)
      : snapshot_(snapshot), mine_(timed_options()), other_([this] { serve(); }) {
    benchmark::DoNotOptimize(mine_.plan(snapshot_, 1).value);
    sync_.arrive_and_wait();  // the other copy is warm too
  }
  TwoCopies(const TwoCopies&) = delete;
  TwoCopies& operator=(const TwoCopies&) = delete;
  ~TwoCopies() {
    stop_ = true;
    sync_.arrive_and_wait();
    other_.join();
  }
  void run() {
    sync_.arrive_and_wait();
    benchmark::DoNotOptimize(mine_.plan(snapshot_, 1).value);
    sync_.arrive_and_wait();
  }

 private:
  void serve() {
    const RollingHorizonPlanner own(timed_options());
    benchmark::DoNotOptimize(own.plan(snapshot_, 1).value);
    sync_.arrive_and_wait();
    for (;;) {
      sync_.arrive_and_wait();  // go, or stop
      if (stop_) return;
      benchmark::DoNotOptimize(own.plan(snapshot_, 1).value);
      sync_.arrive_and_wait();  // done
    }
  }
  const Snapshot& snapshot_;
  const RollingHorizonPlanner mine_;
  std::barrier<> sync_{2};
  bool stop_ = false;  // written before a barrier phase, read after it
  std::thread other_;  // last: it starts once everything it uses exists
};

void register_case(const Settings& cfg, const DecisionCase& c) {
  const std::string name = "decision/" + c.name();
  const std::regex filter(cfg.filter);
  // Matched as Google Benchmark will match them, with the /real_time suffix it appends.
  const bool want_planner = std::regex_search(name + "/planner/real_time", filter);
  const bool want_baseline = std::regex_search(name + "/baseline/real_time", filter);
  const bool want_threads = std::regex_search(name + "/planner_t2/real_time", filter);
  const bool want_copies = std::regex_search(name + "/planner_x2/real_time", filter);
  if (!want_planner && !want_baseline && !want_threads && !want_copies) return;

  auto p = std::make_shared<Prepared>();
  p->c = c;
  p->snapshot = make_snapshot(c);
  PlannerOptions capped;
  capped.node_limit = cfg.planner_nodes;
  Plan plan;
  const auto started = std::chrono::steady_clock::now();
  try {
    plan = RollingHorizonPlanner(capped).plan(p->snapshot, 1);
  } catch (const PlannerLimitError&) {
    std::fprintf(stderr, "skipped %s: the planner exceeds %llu nodes\n", name.c_str(),
                 static_cast<unsigned long long>(cfg.planner_nodes));
    return;
  }
  const double seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
  p->nodes = plan.nodes;

  bool baseline_ok = false;
  if (baseline_estimate(p->snapshot) <= static_cast<double>(cfg.baseline_nodes)) {
    try {
      const Plan reference = BaselinePlanner(cfg.baseline_nodes).plan(p->snapshot, 1);
      p->baseline_nodes = reference.nodes;
      baseline_ok = true;
      if (!same_plan(plan, reference)) {
        ++failures;
        std::fprintf(stderr, "PLANS DIFFER %s: planner value %.17g, baseline %.17g\n", name.c_str(),
                     plan.value, reference.value);
        return;
      }
    } catch (const PlannerLimitError&) {
    }
  }
  if (!baseline_ok) std::fprintf(stderr, "no baseline for %s: over its node cap\n", name.c_str());

  auto run = [p, min_work = cfg.parallel_min_work](benchmark::State& state, int threads,
                                                   bool baseline) {
    const RollingHorizonPlanner planner(timed_options(threads, min_work));
    const BaselinePlanner reference;
    std::uint64_t nodes = 0;
    // A planner's first decision starts its threads and faults in its scratch frames; a run
    // makes thousands of decisions with one planner, so time the decisions after that one.
    if (!baseline) benchmark::DoNotOptimize(planner.plan(p->snapshot, 1).value);
    for (auto _ : state) {
      const Plan result = baseline ? reference.plan(p->snapshot, 1) : planner.plan(p->snapshot, 1);
      nodes = result.nodes;
      benchmark::DoNotOptimize(result.value);
    }
    state.counters["nodes"] = static_cast<double>(nodes);
    state.counters["nodes_per_s"] = benchmark::Counter(
        static_cast<double>(nodes), benchmark::Counter::kIsIterationInvariantRate);
  };
  const double ms = seconds * 1e3;
  auto unit = [ms](benchmark::internal::Benchmark* b) {
    b->Unit(ms < 1.0 ? benchmark::kMicrosecond : benchmark::kMillisecond)->UseRealTime();
  };
  if (want_planner)
    unit(benchmark::RegisterBenchmark((name + "/planner").c_str(),
                                      [run](benchmark::State& s) { run(s, 1, false); }));
  if (want_baseline && baseline_ok)
    unit(benchmark::RegisterBenchmark((name + "/baseline").c_str(),
                                      [run](benchmark::State& s) { run(s, 1, true); }));
  // Two threads only pay where there is work to share.
  if (want_threads && (!cfg.threads_only_large || seconds > 0.02))
    unit(benchmark::RegisterBenchmark((name + "/planner_t2").c_str(),
                                      [run](benchmark::State& s) { run(s, 2, false); }));
  if (want_copies && (!cfg.threads_only_large || seconds > 0.02))
    unit(benchmark::RegisterBenchmark((name + "/planner_x2").c_str(), [p](benchmark::State& s) {
      TwoCopies copies(p->snapshot);
      for (auto _ : s) copies.run();
    }));
}

// --repeat=N: plan each selected case N times on one thread and time nothing. Under
// `valgrind --tool=callgrind` the instruction count per decision is then repeatable, where
// wall-clock timings on a shared machine wander by tens of percent.
int repeat_cases(const Settings& cfg) {
  const std::regex filter(cfg.filter);
  for (const DecisionCase& c : case_list(cfg.cases)) {
    const std::string name = "decision/" + c.name();
    if (!std::regex_search(name + "/planner/real_time", filter)) continue;
    const Snapshot snapshot = make_snapshot(c);
    PlannerOptions options;
    options.node_limit = cfg.planner_nodes;
    options.parallel_min_work = cfg.parallel_min_work;
    const RollingHorizonPlanner planner(options);
    Plan plan;
    try {
      for (int i = 0; i < cfg.repeat; ++i) plan = planner.plan(snapshot, 1);
    } catch (const PlannerLimitError&) {
      std::printf("%s skipped: over %llu nodes\n", name.c_str(),
                  static_cast<unsigned long long>(cfg.planner_nodes));
      continue;
    }
    // Enough of the plan to diff two builds by: the nodes, the value to the bit, the moves.
    std::printf("%s nodes=%llu value=%a", name.c_str(), static_cast<unsigned long long>(plan.nodes),
                plan.value);
    for (std::size_t i = 0; i < plan.actions.size(); ++i) {
      const Action& a = plan.actions[i];
      const Action& o = plan.expected_opponent[i];
      std::printf(" N=%llx S=%llx R=%llx vs N=%llx S=%llx R=%llx",
                  static_cast<unsigned long long>(a.normal.to_mask()),
                  static_cast<unsigned long long>(a.strong.to_mask()),
                  static_cast<unsigned long long>(a.recover.to_mask()),
                  static_cast<unsigned long long>(o.normal.to_mask()),
                  static_cast<unsigned long long>(o.strong.to_mask()),
                  static_cast<unsigned long long>(o.recover.to_mask()));
    }
    std::printf(" x%d\n", cfg.repeat);
  }
  return 0;
}

double median_of(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  const std::size_t n = v.size();
  return n % 2 == 1 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

// "median× (min–max)" of a list of ratios.
std::string ratio_range(const std::vector<double>& v, int digits) {
  if (v.empty()) return "-";
  const auto [lo, hi] = std::minmax_element(v.begin(), v.end());
  char out[96];
  std::snprintf(out, sizeof out, "%.*f× (%.*f–%.*f)", digits, median_of(v), digits, *lo, digits,
                *hi);
  return out;
}

std::string ms_or_dash(const std::vector<double>& seconds) {
  if (seconds.empty()) return "-";
  char out[32];
  const double s = median_of(seconds);
  if (s < 1e-3)
    std::snprintf(out, sizeof out, "%.2f µs", s * 1e6);
  else
    std::snprintf(out, sizeof out, "%.2f ms", s * 1e3);
  return out;
}

// --paired=N: for each selected case, N rounds that each time the planner on 1 thread and, as
// the filter selects them, the baseline, the planner on 2 threads and two single-thread copies
// at once, back to back in an order that turns every round; then the median and range of the
// rounds' ratios. This host drifts by tens of percent over seconds to minutes, which separate
// benchmark runs do not cancel; ratios taken within one round of a few milliseconds do. A round
// times a batch of decisions of each kind, of at least 2 ms, so that the clock's resolution does
// not count. Before anything is timed, the baseline's plan and the two-thread plan are checked
// against the planner's, as the benchmarks check them; a difference fails the program.
int paired_cases(const Settings& cfg) {
  const std::regex filter(cfg.filter);
  std::printf("| case | planner | baseline | baseline/planner | 2 threads | 1→2 threads ");
  std::printf("| 2 copies | rounds |\n|---|---:|---:|---:|---:|---:|---:|---:|\n");
  for (const DecisionCase& c : case_list(cfg.cases)) {
    const std::string name = "decision/" + c.name();
    const bool want_planner = std::regex_search(name + "/planner/real_time", filter);
    const bool want_threads = std::regex_search(name + "/planner_t2/real_time", filter);
    const bool want_copies = std::regex_search(name + "/planner_x2/real_time", filter);
    bool want_baseline = std::regex_search(name + "/baseline/real_time", filter);
    if (!want_planner && !want_threads && !want_copies && !want_baseline) continue;
    const Snapshot snapshot = make_snapshot(c);
    if (baseline_estimate(snapshot) > static_cast<double>(cfg.baseline_nodes))
      want_baseline = false;
    const RollingHorizonPlanner one(timed_options(1, cfg.parallel_min_work));
    const RollingHorizonPlanner two(timed_options(2, cfg.parallel_min_work));
    const BaselinePlanner reference(cfg.baseline_nodes);
    const Plan mine = one.plan(snapshot, 1);
    if (want_baseline) {
      try {
        if (!same_plan(mine, reference.plan(snapshot, 1))) {
          std::fprintf(stderr, "PLANS DIFFER %s: planner and baseline\n", name.c_str());
          return 1;
        }
      } catch (const PlannerLimitError&) {
        want_baseline = false;
      }
    }
    if (want_threads) {
      const Plan shared = two.plan(snapshot, 1);
      if (shared.actions != mine.actions || shared.value != mine.value ||
          shared.nodes != mine.nodes) {
        std::fprintf(stderr, "PLANS DIFFER %s: one and two threads\n", name.c_str());
        return 1;
      }
    }
    std::optional<TwoCopies> copies;
    if (want_copies) copies.emplace(snapshot);
    // What a round times: `once` repeated `batch` times, the time per decision kept per round.
    struct Kind {
      Kind(bool w, std::function<void()> f) : wanted(w), once(std::move(f)) {}
      bool wanted;
      std::function<void()> once;
      int batch = 1;
      std::vector<double> seconds;
    };
    Kind kinds[] = {
        {true, [&] { benchmark::DoNotOptimize(one.plan(snapshot, 1).value); }},
        {want_baseline, [&] { benchmark::DoNotOptimize(reference.plan(snapshot, 1).value); }},
        {want_threads, [&] { benchmark::DoNotOptimize(two.plan(snapshot, 1).value); }},
        {want_copies, [&] { copies->run(); }},
    };
    Kind& single = kinds[0];
    Kind& baseline = kinds[1];
    Kind& threads = kinds[2];
    Kind& pair = kinds[3];
    auto clocked = [](const std::function<void()>& f, int times) {
      const auto start = std::chrono::steady_clock::now();
      for (int i = 0; i < times; ++i) f();
      return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    };
    // One more decision of each kind sizes its batch to at least 2 ms (the checks above started
    // the threads and faulted in the scratch); two threads and two copies do the one-thread
    // batch's work.
    for (Kind& k : kinds)
      if (k.wanted)
        k.batch =
            std::max(1, static_cast<int>(std::ceil(2e-3 / std::max(clocked(k.once, 1), 1e-9))));
    threads.batch = pair.batch = single.batch;
    constexpr std::size_t kKinds = std::size(kinds);
    for (int round = 0; round < cfg.paired; ++round)
      for (std::size_t j = 0; j < kKinds; ++j) {
        Kind& k = kinds[(static_cast<std::size_t>(round) + j) % kKinds];
        if (k.wanted) k.seconds.push_back(clocked(k.once, k.batch) / k.batch);
      }
    auto ratios = [&](const Kind& over, const Kind& under, double factor) {
      std::vector<double> out;
      if (over.wanted && under.wanted)
        for (std::size_t r = 0; r < over.seconds.size(); ++r)
          out.push_back(factor * over.seconds[r] / under.seconds[r]);
      return out;
    };
    std::printf("| %s | %s | %s | %s | %s | %s | %s | %d |\n", c.name().c_str(),
                ms_or_dash(single.seconds).c_str(), ms_or_dash(baseline.seconds).c_str(),
                ratio_range(ratios(baseline, single, 1.0), 0).c_str(),
                ms_or_dash(threads.seconds).c_str(),
                ratio_range(ratios(single, threads, 1.0), 2).c_str(),
                ratio_range(ratios(single, pair, 2.0), 2).c_str(), cfg.paired);
    std::fflush(stdout);
  }
  return 0;
}

}  // namespace
}  // namespace jamsim::bench

int main(int argc, char** argv) {
  jamsim::bench::Settings cfg;
  std::vector<char*> rest;
  for (int i = 0; i < argc; ++i) {
    const std::string arg = argv[i];
    auto value = [&](const char* flag) -> const char* {
      const std::size_t n = std::strlen(flag);
      return arg.compare(0, n, flag) == 0 ? argv[i] + n : nullptr;
    };
    if (const char* v = value("--cases=")) {
      cfg.cases = v;
    } else if (const char* b = value("--baseline_nodes=")) {
      cfg.baseline_nodes = std::stoull(b);
    } else if (const char* n = value("--planner_nodes=")) {
      cfg.planner_nodes = std::stoull(n);
    } else if (const char* r = value("--repeat=")) {
      cfg.repeat = std::stoi(r);
    } else if (const char* pr = value("--paired=")) {
      cfg.paired = std::stoi(pr);
    } else if (const char* w = value("--parallel_min_work=")) {
      cfg.parallel_min_work = std::stoull(w);
    } else if (const char* t = value("--threads_everywhere")) {
      (void)t;
      cfg.threads_only_large = false;
    } else {
      if (const char* f = value("--benchmark_filter=")) cfg.filter = f;
      rest.push_back(argv[i]);
    }
  }
  if (cfg.repeat > 0) return jamsim::bench::repeat_cases(cfg);
  if (cfg.paired > 0) return jamsim::bench::paired_cases(cfg);
  for (const jamsim::bench::DecisionCase& c : jamsim::bench::case_list(cfg.cases))
    jamsim::bench::register_case(cfg, c);
  if (jamsim::bench::failures > 0) {
    std::fprintf(stderr, "%d case(s) where the planner and the baseline disagree\n",
                 jamsim::bench::failures);
    return 1;
  }
  int count = static_cast<int>(rest.size());
  benchmark::Initialize(&count, rest.data());
  if (benchmark::ReportUnrecognizedArguments(count, rest.data())) return 2;
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}

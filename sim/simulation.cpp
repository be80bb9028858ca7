#include "sim/simulation.hpp"

#include <unistd.h>

#include <chrono>
#include <cstdio>

#include "agents/link_layer_process.hpp"
#include "agents/swarm_process.hpp"
#include "players/player_process.hpp"
#include "players/rolling_horizon.hpp"
#include "players/scripted_strategy.hpp"

namespace jamsim {
namespace {

std::unique_ptr<Strategy> make_strategy(const Scenario& s, Role role) {
  const PlayerConfig& p = s.player(role);
  switch (p.strategy) {
    case StrategyKind::none:
      return nullptr;
    case StrategyKind::scripted:
      return std::make_unique<ScriptedStrategy>(p.script);
    case StrategyKind::rolling_horizon:
      return std::make_unique<RollingHorizonStrategy>(s.planner);
    case StrategyKind::external:
      throw UnsupportedError(std::string(to_string(role)) +
                             ".strategy: external is not built yet (see the co-simulation issue)");
  }
  return nullptr;
}

// Shows how far a long run is, on a terminal only; it never touches the trace.
class ProgressProcess final : public Process {
 public:
  explicit ProgressProcess(Step steps) : steps_(steps), started_(Clock::now()) {}
  std::string name() const override { return "progress"; }
  void attach(Kernel& kernel) {
    const ProcessId id = kernel.add(*this);
    kernel.subscribe<LinksSettled>(id);
  }
  void handle(const Event& event, Kernel&) override {
    const auto now = Clock::now();
    if (now - started_ < std::chrono::seconds(2) || now - last_ < std::chrono::milliseconds(500)) return;
    last_ = now;
    shown_ = true;
    std::fprintf(stderr, "\rstep %lld/%lld", static_cast<long long>(event.key.step + 1),
                 static_cast<long long>(steps_));
    std::fflush(stderr);
  }
  void finish(Kernel&) override {
    if (shown_) std::fprintf(stderr, "\n");
  }

 private:
  using Clock = std::chrono::steady_clock;
  Step steps_;
  Clock::time_point started_;
  Clock::time_point last_{};
  bool shown_ = false;
};

}  // namespace

void check_runnable(const Scenario& s, Step steps) {
  for (const Role role : {Role::attacker, Role::defender}) {
    (void)make_strategy(s, role);
    if (s.player(role).strategy != StrategyKind::rolling_horizon) continue;
    const auto first = s.game->player(role).schedule.first_at_or_after(0);
    if (!first || *first >= steps) continue;
    // The first decision with nothing spent yet: its tree bounds what the scenario asks of the
    // planner. Only when the bound is over the limit is the decision tried, before any output.
    Snapshot snap;
    snap.who = role;
    snap.k = *first;
    snap.x = s.x0;
    snap.spec = s.game;
    if (role == Role::defender) snap.attacker_now = Action{};
    if (tree_size_bound(snap) <= static_cast<double>(s.planner.node_limit)) continue;
    const int commit = static_cast<int>(
        s.game->player(role).schedule.commitment_end(*first, s.game->player(role).horizon) - *first + 1);
    try {
      (void)RollingHorizonPlanner(s.planner).plan(snap, commit);
    } catch (const PlannerLimitError& e) {
      throw UnsupportedError(std::string("planner.node_limit: ") + e.what());
    }
  }
}

RunSummary run_simulation(const Scenario& s, const RunOptions& options, LineWriter* trace,
                          LineWriter* series) {
  const Step steps = options.steps.value_or(s.steps);
  Kernel kernel(steps);
  // Subscription order is delivery order among subscribers: the world first, the players next,
  // the recorder last, so a record always describes a settled step.
  LinkLayerProcess links(s.game->link);
  SwarmProcess swarm(s.game->graph, s.x0);
  AttackerProcess attacker(s.game, s.x0, make_strategy(s, Role::attacker), options.timings);
  DefenderProcess defender(s.game, s.x0, make_strategy(s, Role::defender), options.timings);
  Recorder recorder(s, steps, TraceHeader{options.command}, trace, series);
  ProgressProcess progress(steps);
  attacker.set_logger(options.log);
  defender.set_logger(options.log);
  links.attach(kernel);
  swarm.attach(kernel);
  attacker.attach(kernel);
  defender.attach(kernel);
  recorder.attach(kernel);
  if (options.progress && isatty(STDERR_FILENO) != 0) progress.attach(kernel);
  kernel.run();
  return recorder.summary();
}

}  // namespace jamsim

#include "app/run/simulation.hpp"

#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <optional>

#include "agents/process/link_layer_process.hpp"
#include "agents/process/swarm_process.hpp"
#include "app/cosim/cosim_session.hpp"
#include "app/cosim/external_swarm.hpp"
#include "app/cosim/peer_link.hpp"
#include "players/process/player_process.hpp"
#include "players/search/rolling_horizon.hpp"
#include "players/strategies/external_strategy.hpp"
#include "players/strategies/scripted_strategy.hpp"

namespace jamsim {
namespace {

// `session` is null when only checking a scenario: an external player then has no strategy yet.
std::unique_ptr<Strategy> make_strategy(const Scenario& s, Role role, CosimSession* session) {
  const PlayerConfig& p = s.player(role);
  switch (p.strategy) {
    case StrategyKind::none:
      return nullptr;
    case StrategyKind::scripted:
      return std::make_unique<ScriptedStrategy>(p.script);
    case StrategyKind::rolling_horizon:
      return std::make_unique<RollingHorizonStrategy>(s.planner);
    case StrategyKind::external: {
      if (session == nullptr) return nullptr;
      ExternalStrategyOptions options;
      options.reply_timeout = p.external.reply_timeout;
      options.abort_on_error = p.external.on_error == ExternalPeerConfig::OnError::abort;
      options.fallback_rolling_horizon =
          p.external.fallback == ExternalPeerConfig::Fallback::rolling_horizon;
      options.planner = s.planner;
      return std::make_unique<ExternalStrategy>(
          session->channel(to_string(role)), options,
          [session](const FallbackNotice& f) { session->notice(f); });
    }
  }
  return nullptr;
}

// A rolling-horizon player, or an external one that may fall back to the planner.
bool may_plan(const PlayerConfig& p) {
  return p.strategy == StrategyKind::rolling_horizon ||
         (p.strategy == StrategyKind::external &&
          p.external.on_error == ExternalPeerConfig::OnError::fallback &&
          p.external.fallback == ExternalPeerConfig::Fallback::rolling_horizon);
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
    if (now - started_ < std::chrono::seconds(2) || now - last_ < std::chrono::milliseconds(500))
      return;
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
  if (s.dynamics == Scenario::Dynamics::external) {
    try {
      (void)PeerEndpoint::parse(s.swarm_peer.endpoint);
    } catch (const std::invalid_argument& e) {
      throw UnsupportedError(std::string("network.endpoint: ") + e.what());
    }
  }
  for (const Role role : {Role::attacker, Role::defender}) {
    if (s.player(role).strategy == StrategyKind::external) {
      try {
        (void)PeerEndpoint::parse(s.player(role).external.endpoint);
      } catch (const std::invalid_argument& e) {
        throw UnsupportedError(std::string(to_string(role)) + ".endpoint: " + e.what());
      }
    }
    if (!may_plan(s.player(role))) continue;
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
        s.game->player(role).schedule.commitment_end(*first, s.game->player(role).horizon) -
        *first + 1);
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
  std::optional<CosimSession> session;
  if (CosimSession::needed(s)) session.emplace(s, steps);
  CosimSession* cosim = session ? &*session : nullptr;
  LinkLayerProcess links(s.game->link);
  std::optional<SwarmProcess> swarm;
  std::optional<ExternalSwarmProcess> external_swarm;
  if (s.dynamics == Scenario::Dynamics::external)
    external_swarm.emplace(s.game->graph, s.x0, session->channel("swarm"),
                           s.swarm_peer.reply_timeout);
  else
    swarm.emplace(s.game->graph, s.x0);
  AttackerProcess attacker(s.game, s.x0, make_strategy(s, Role::attacker, cosim), options.timings);
  DefenderProcess defender(s.game, s.x0, make_strategy(s, Role::defender, cosim), options.timings);
  Recorder recorder(s, steps, TraceHeader{options.command}, trace, series);
  ProgressProcess progress(steps);
  attacker.set_logger(options.log);
  defender.set_logger(options.log);
  // The session first: its join is the first event of step 0, before any decision.
  if (session) session->attach(kernel);
  links.attach(kernel);
  if (swarm) swarm->attach(kernel);
  if (external_swarm) external_swarm->attach(kernel);
  attacker.attach(kernel);
  defender.attach(kernel);
  recorder.attach(kernel);
  if (options.progress && isatty(STDERR_FILENO) != 0) progress.attach(kernel);
  kernel.run();
  return recorder.summary();
}

}  // namespace jamsim

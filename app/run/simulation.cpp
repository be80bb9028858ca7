#include "app/run/simulation.hpp"

#include <unistd.h>

#include <fmt/format.h>

#include <chrono>
#include <cstdio>
#include <optional>
#include <utility>

#include "agents/process/link_layer_process.hpp"
#include "agents/process/swarm_process.hpp"
#include "app/cosim/cosim_session.hpp"
#include "app/cosim/external_swarm.hpp"
#include "app/cosim/peer_link.hpp"
#include "players/process/player_process.hpp"
#include "players/search/rolling_horizon.hpp"

namespace jamsim {
namespace {

// From the player's registry entry. `session` is null when only checking a scenario: a player
// played by a peer then has no strategy yet.
std::unique_ptr<Strategy> make_strategy(const Scenario& s, Role role, CosimSession* session) {
  const StrategyEntry& entry = *s.player(role).strategy;
  StrategyContext context{s, role, nullptr, {}};
  if (session != nullptr && entry.traits.takes_peer) {
    context.channel = &session->channel(to_string(role));
    context.notice = [session](const FallbackNotice& f) { session->notice(f); };
  }
  return entry.make(context);
}

// A player that plans, or one played by a peer that may fall back to the planner.
bool may_plan(const PlayerConfig& p) {
  return p.strategy->traits.needs_horizon ||
         (p.strategy->traits.takes_peer &&
          p.external.on_error == ExternalPeerConfig::OnError::fallback &&
          p.external.fallback == ExternalPeerConfig::Fallback::rolling_horizon);
}

// A strategy that reports its first decision: the run's files are renamed into place then.
class FirstDecisionWatch final : public Strategy {
 public:
  FirstDecisionWatch(std::unique_ptr<Strategy> inner, std::function<void()> decided)
      : inner_(std::move(inner)), decided_(std::move(decided)) {}
  const char* name() const override { return inner_->name(); }
  Plan decide(const Snapshot& snapshot, int steps) override {
    Plan plan = inner_->decide(snapshot, steps);
    if (decided_) std::exchange(decided_, nullptr)();
    return plan;
  }

 private:
  std::unique_ptr<Strategy> inner_;
  std::function<void()> decided_;
};

// Wraps the strategies of the players that may plan so that `done` runs after the last of their
// first decisions in a run of `steps` steps.
void watch_first_decisions(const Scenario& s, Step steps, std::unique_ptr<Strategy> (&players)[2],
                           const std::function<void()>& done) {
  if (!done) return;
  auto left = std::make_shared<int>(0);
  for (const Role role : {Role::attacker, Role::defender}) {
    const auto first = s.game->player(role).schedule.first_at_or_after(0);
    if (may_plan(s.player(role)) && players[index(role)] != nullptr && first && *first < steps)
      ++*left;
  }
  if (*left == 0) return;
  for (const Role role : {Role::attacker, Role::defender}) {
    const auto first = s.game->player(role).schedule.first_at_or_after(0);
    auto& p = players[index(role)];
    if (!may_plan(s.player(role)) || p == nullptr || !first || *first >= steps) continue;
    p = std::make_unique<FirstDecisionWatch>(std::move(p), [left, done] {
      if (--*left == 0) done();
    });
  }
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
    if (s.player(role).strategy->traits.takes_peer) {
      try {
        (void)PeerEndpoint::parse(s.player(role).external.endpoint);
      } catch (const std::invalid_argument& e) {
        throw UnsupportedError(std::string(to_string(role)) + ".endpoint: " + e.what());
      }
    }
  }
  for (const FirstDecisionBound& b : first_decision_bounds(s, steps)) {
    if (!b.certain) continue;
    // The same test as the planner's before it builds the list, on the same list.
    const std::string at = std::string(to_string(b.role)) + " decision at k=" + std::to_string(b.k);
    const PlannerOptions& planner = s.player(b.role).planner;
    // A restricted decision never builds the whole list (b.moves bounds its own).
    if (planner.method == PlannerMethod::restricted) continue;
    if (b.moves > static_cast<double>(planner.node_limit))
      throw UnsupportedError("planner.node_limit: " + at + ": its " +
                             fmt::format("{:.4g}", b.moves) +
                             " attacker moves are more than planner.node_limit = " +
                             std::to_string(planner.node_limit));
    if (b.move_bytes > static_cast<double>(planner.memory_limit))
      throw UnsupportedError("planner.memory_limit: " + at + ": its " +
                             fmt::format("{:.4g}", b.moves) +
                             " attacker moves would need more than planner.memory_limit = " +
                             std::to_string(planner.memory_limit) + " bytes");
  }
}

std::vector<FirstDecisionBound> first_decision_bounds(const Scenario& s, Step steps) {
  std::vector<FirstDecisionBound> out;
  const auto attacker_first = s.game->player(Role::attacker).schedule.first_at_or_after(0);
  for (const Role role : {Role::attacker, Role::defender}) {
    if (!may_plan(s.player(role))) continue;
    const auto first = s.game->player(role).schedule.first_at_or_after(0);
    if (!first || *first >= steps) continue;
    // The first decision with nothing spent yet: it bounds every first decision of this player,
    // whatever the opponent has spent before it.
    Snapshot snap;
    snap.who = role;
    snap.k = *first;
    snap.x = s.x0;
    snap.spec = s.game;
    FirstDecisionBound b;
    b.role = role;
    b.k = *first;
    const DecisionBound bound = decision_bound(snap, s.player(role).planner);
    b.nodes = bound.nodes;
    b.moves = bound.moves;
    b.move_bytes = b.moves * kPlannerBytesPerMove;
    const auto agents = static_cast<double>(s.game->graph.agents());
    b.bytes = b.move_bytes + b.nodes * (256.0 + 32.0 * agents * static_cast<double>(s.x0.cols()));
    // The attacker has spent nothing before its first decision; before the defender's only when
    // it makes no move before then (a script may).
    const StrategyTraits& a = s.player(Role::attacker).strategy->traits;
    b.certain = role == Role::attacker || a.idle ||
                (!a.takes_script && (!attacker_first || *attacker_first >= *first));
    out.push_back(b);
  }
  return out;
}

bool first_decisions_may_be_refused(const Scenario& s, Step steps) {
  for (const FirstDecisionBound& b : first_decision_bounds(s, steps))
    if (b.nodes > static_cast<double>(s.player(b.role).planner.node_limit) ||
        b.bytes > static_cast<double>(s.player(b.role).planner.memory_limit))
      return true;
  return false;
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
  std::unique_ptr<Strategy> players[2] = {make_strategy(s, Role::attacker, cosim),
                                          make_strategy(s, Role::defender, cosim)};
  watch_first_decisions(s, steps, players, options.on_first_decisions);
  AttackerProcess attacker(s.game, s.x0, std::move(players[index(Role::attacker)]),
                           options.timings);
  DefenderProcess defender(s.game, s.x0, std::move(players[index(Role::defender)]),
                           options.timings);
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

#include "players/process/player_process.hpp"

#include <chrono>
#include <stdexcept>

#include "players/action_check.hpp"

namespace jamsim {

PlayerProcess::PlayerProcess(Role role, std::shared_ptr<const GameSpec> spec, State x0,
                             std::unique_ptr<Strategy> strategy, bool timings)
    : role_(role),
      spec_(std::move(spec)),
      strategy_(std::move(strategy)),
      timings_(timings),
      account_(spec_->player(role).energy),
      x_(std::move(x0)) {}

void PlayerProcess::attach(Kernel& kernel) {
  id_ = kernel.add(*this);
  kernel.subscribe<SwarmUpdated>(id_);
  kernel.subscribe<ActionTaken>(id_);
  kernel.subscribe<DecisionMade>(id_);
}

void PlayerProcess::start(Kernel& kernel) {
  if (strategy_ != nullptr) {
    if (const auto first = game().player(role_).schedule.first_at_or_after(0))
      kernel.send(id_, id_, *first, decide_phase(), DecisionDue{role_});
  }
  kernel.send(id_, id_, 0, act_phase(), ActDue{role_});
}

void PlayerProcess::handle(const Event& event, Kernel& kernel) {
  dispatch<DecisionDue, ActDue, SwarmUpdated, ActionTaken, DecisionMade>(event, [&](const auto& p) {
    using T = std::decay_t<decltype(p)>;
    if constexpr (std::is_same_v<T, DecisionDue>) {
      decide(event.key.step, kernel);
    } else if constexpr (std::is_same_v<T, ActDue>) {
      act(event.key.step, kernel);
    } else if constexpr (std::is_same_v<T, SwarmUpdated>) {
      x_ = p.x_next;
    } else if constexpr (std::is_same_v<T, ActionTaken>) {
      if (p.who == role_) return;
      // Kept as spent before step p.k: a snapshot counts steps 0..k-1 only.
      opponent_spent_ = p.spent - p.cost;
      opponent_last_step_ = p.k;
      opponent_last_cost_ = p.cost;
      if (p.who == Role::attacker) attacker_now_ = p.action;
    } else if constexpr (std::is_same_v<T, DecisionMade>) {
      if (p.who == role_) return;
      // A new decision replaces whatever the opponent had announced from its start on.
      opponent_plan_.erase(opponent_plan_.lower_bound(p.k), opponent_plan_.end());
      for (std::size_t i = 0; i < p.plan.size(); ++i)
        opponent_plan_[p.k + static_cast<Step>(i)] = {p.k, p.plan[i]};
    }
  });
}

Snapshot PlayerProcess::snapshot(Step k) const {
  Snapshot s;
  s.who = role_;
  s.k = k;
  s.x = x_;
  s.spent[static_cast<std::size_t>(index(role_))] = account_.spent();
  s.spent[static_cast<std::size_t>(index(opponent(role_)))] =
      opponent_last_step_ < k ? opponent_spent_ + opponent_last_cost_ : opponent_spent_;
  // Only commitments made at decisions before k are known (MODEL.md section 6): an attacker
  // decision at the same step is seen through its action of step k alone.
  for (auto it = opponent_plan_.lower_bound(k); it != opponent_plan_.end(); ++it)
    if (it->second.first < k) s.opponent_commitments.emplace_back(it->first, it->second.second);
  if (role_ == Role::defender) s.attacker_now = attacker_now_.value_or(Action{});
  s.spec = spec_;
  return s;
}

void PlayerProcess::check_plan(const Plan& plan, Step k, std::size_t steps) const {
  if (plan.actions.size() != steps)
    throw std::logic_error(std::string(strategy_->name()) + " returned " +
                           std::to_string(plan.actions.size()) + " actions for " +
                           std::to_string(steps) + " committed steps");
  double spent = account_.spent();
  for (std::size_t i = 0; i < steps; ++i) {
    const Action& a = plan.actions[i];
    const Step t = k + static_cast<Step>(i);
    if (const auto problem = check_action(game(), role_, a, spent, t))
      throw std::logic_error(
          std::string(strategy_->name()) + " planned an " +
          (problem->kind == ActionProblem::Kind::unaffordable ? "unaffordable" : "invalid") +
          " action for step " + std::to_string(t));
    spent += game().cost(role_, a);
  }
}

void PlayerProcess::decide(Step k, Kernel& kernel) {
  const DecisionSchedule& schedule = game().player(role_).schedule;
  const int horizon = game().player(role_).horizon;
  const Step commit_end = schedule.commitment_end(k, horizon);
  const auto steps = static_cast<std::size_t>(commit_end - k + 1);

  const Snapshot snap = snapshot(k);
  const auto started = std::chrono::steady_clock::now();
  Plan plan = strategy_->decide(snap, static_cast<int>(steps));
  const auto stopped = std::chrono::steady_clock::now();
  check_plan(plan, k, steps);

  commitments_.erase(commitments_.lower_bound(k), commitments_.end());
  for (std::size_t i = 0; i < steps; ++i) commitments_[k + static_cast<Step>(i)] = plan.actions[i];

  DecisionMade made{role_,
                    k,
                    k + horizon - 1,
                    commit_end,
                    strategy_->name(),
                    plan.actions,
                    plan.expected_opponent,
                    plan.has_value,
                    plan.value,
                    plan.nodes,
                    -1.0};
  if (timings_)
    made.elapsed_ms = std::chrono::duration<double, std::milli>(stopped - started).count();
  if (log_ != nullptr && log_->should_log(spdlog::level::debug))
    log_->debug("k={} {} decided with {}: {} steps committed, value {}, {} nodes", k,
                to_string(role_), strategy_->name(), steps, plan.has_value ? plan.value : 0.0,
                plan.nodes);
  kernel.publish(id_, k, decide_phase(), std::move(made));
  if (const auto next = schedule.next_after(k))
    kernel.send(id_, id_, *next, decide_phase(), DecisionDue{role_});
}

void PlayerProcess::act(Step k, Kernel& kernel) {
  Action action;
  if (const auto it = commitments_.find(k); it != commitments_.end()) {
    action = it->second;
    commitments_.erase(commitments_.begin(), std::next(it));
  }
  const double cost = game().cost(role_, action);
  account_.charge(k, cost);
  apply(action, k, kernel);
  kernel.publish(
      id_, k, act_phase(),
      ActionTaken{role_, k, action, cost, account_.spent(), account_.supply(k), account_.wasted()});
  kernel.send(id_, id_, k + 1, act_phase(), ActDue{role_});
}

AttackerProcess::AttackerProcess(std::shared_ptr<const GameSpec> spec, State x0,
                                 std::unique_ptr<Strategy> strategy, bool timings)
    : PlayerProcess(Role::attacker, spec, std::move(x0), std::move(strategy), timings),
      level_(static_cast<std::size_t>(spec->graph.edge_count()), JamLevel::none) {}

void AttackerProcess::apply(const Action& action, Step k, Kernel& kernel) {
  for (int e = 0; e < game().graph.edge_count(); ++e) {
    const JamLevel level = action.strong.test(e)   ? JamLevel::strong
                           : action.normal.test(e) ? JamLevel::normal
                                                   : JamLevel::none;
    auto& current = level_[static_cast<std::size_t>(e)];
    if (level == current) continue;
    current = level;
    kernel.publish(id(), k, act_phase(), JamChanged{e, level, game().link.jam_power(level)});
  }
}

DefenderProcess::DefenderProcess(std::shared_ptr<const GameSpec> spec, State x0,
                                 std::unique_ptr<Strategy> strategy, bool timings)
    : PlayerProcess(Role::defender, std::move(spec), std::move(x0), std::move(strategy), timings) {}

void DefenderProcess::apply(const Action& action, Step k, Kernel& kernel) {
  // Every recovered edge is paid for; those that were not down-and-recoverable are waste.
  const Action attack = attacker_now().value_or(Action{});
  const EdgeSet useful = game().link.recoverable_edges(attack.normal, attack.strong);
  account().add_waste(game().cost_recover * (action.recover - useful).count());
  for (int e = 0; e < game().graph.edge_count(); ++e) {
    const bool on = action.recover.test(e);
    if (on == boosted_.test(e)) continue;
    if (on)
      boosted_.set(e);
    else
      boosted_.reset(e);
    kernel.publish(id(), k, act_phase(), RecoveryChanged{e, on, game().link.tx_power(on)});
  }
}

}  // namespace jamsim

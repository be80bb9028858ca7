// The rules of one decision's game (MODEL.md section 7), apart from any search over it: legal
// moves in ascending mask order, what a stage does to the state, its payoff, the rich test, and
// which moves are known. Search algorithms (players/search/rolling_horizon.*,
// players/search/baseline_planner.*) use it and nothing else of the model, so every planner plays
// exactly the same game.
#pragma once

#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "players/snapshot.hpp"

namespace jamsim {

// Why this game does not fit the planner's 64-bit masks (more masked edges, or nodes or edges in
// node mode, than they hold); nullopt when it does. JamGame throws std::invalid_argument with it;
// which methods can still plan is planner_refusal's (players/search/rolling_horizon.hpp).
std::optional<std::string> exact_planner_refusal(const GameSpec& spec);

struct AttackerMove {
  MaskAction action;  // edges jammed (and nodes, in node mode)
  int count;          // |N| + |S|, in nodes in node mode
  double cost;
};

// Every attacker move within a budget, ascending by (mask(S), mask(N)) (node masks in node mode).
using AttackerMoveList = std::vector<AttackerMove>;

// What decides that list for a budget: for each number of strong jams that fits, how many normal
// jams fit beside it. Budgets with equal keys have equal lists, so a list can be reused across
// decisions whose budgets differ (players/search/rolling_horizon.cpp keeps a few).
std::vector<int> attacker_move_key(const GameSpec& spec, double budget);
std::shared_ptr<const AttackerMoveList> build_attacker_moves(const GameSpec& spec,
                                                             const std::vector<int>& key);
// The moves of build_attacker_moves() whose units (edges, or nodes in node mode) all lie in
// `universe`, in its order: the restricted planner's candidates.
AttackerMoveList attacker_moves_within(const GameSpec& spec, const std::vector<int>& key,
                                       Mask universe);

struct StageOutcome {
  Mask active;
  double z;
  double c;
  double attacker_payoff;  // a z - b c
};

class JamGame {
 public:
  explicit JamGame(const Snapshot& snapshot);
  // With the move list already built: `moves` must be the list of attacker_move_key(spec,
  // attacker_budget(snapshot)).
  JamGame(const Snapshot& snapshot, std::shared_ptr<const AttackerMoveList> moves);
  // No attacker move in the window can cost more than the budget at its last step.
  static double attacker_budget(const Snapshot& snapshot);

  const GameSpec& spec() const { return *spec_; }
  // The scenario itself, for caches that must know it is the same one and keep it alive.
  const std::shared_ptr<const GameSpec>& shared_spec() const { return spec_; }
  Role deciding() const { return who_; }
  Step root() const { return k_; }
  Step window_end() const { return end_; }  // e_p = k + h^p - 1
  // d_q: the opponent's first decision whose result the decider does not know; nullopt when it
  // makes no decision in the window (then every opponent move in the window is known).
  std::optional<Step> opponent_free_from() const { return d_q_; }
  // f_q = min(d_q + h^q - 1, e_p).
  Step opponent_horizon_end() const { return f_q_; }
  // end_q(t): the end of the zero-sum game that fixes the opponent's free move at stage t.
  Step opponent_game_end(Step t) const { return t <= f_q_ ? f_q_ : end_; }

  // The move of `who` at stage t when it is known to the decider (MODEL.md section 7), else
  // nullopt.
  std::optional<MaskAction> known_move(Role who, Step t) const;

  // Attacker moves affordable at stage t after `spent`, ascending by (mask(S), mask(N)) (node
  // masks in node mode); the empty move is always first.
  void attacker_moves(Step t, double spent, std::vector<AttackerMove>& out) const;
  // Every attacker move within the window's largest budget, in the same order: attacker_moves()
  // is the affordable part of it.
  const std::vector<AttackerMove>& all_attacker_moves() const { return *all_attacker_moves_; }
  // Free defender moves: every affordable subset of the edges a boost would bring up, ascending.
  void defender_moves(Step t, double spent, const MaskAction& attack, std::vector<Mask>& out) const;

  // Rich at stage t (rule 1 of section 8): can afford acting on everything at t and forever after.
  bool rich(Role who, Step t, double spent) const;

  // The active set and payoff of stage t, and X[t+1] written into `next`.
  StageOutcome stage(const State& x, const MaskAction& attack, Mask recover, State& next) const;
  // X[t+1] alone, as stage() writes it: without z and c, which a plan's path does not need (c
  // cost a quarter of a one-node decision).
  void step(const State& x, const MaskAction& attack, Mask recover, State& next) const;

  double attacker_cost(const MaskAction& a) const { return spec_->attacker_cost(a); }
  double defender_cost(Mask recover) const { return spec_->cost_recover * popcount(recover); }
  bool affordable(Role who, double spent, Step t, double cost) const {
    return spec_->player(who).energy.affordable(spent, t, cost);
  }

 private:
  // Shared, so a game outlives the snapshot it was built from.
  std::shared_ptr<const GameSpec> spec_;
  Role who_;
  Step k_;
  Step end_;
  std::optional<Step> d_q_;
  Step f_q_;
  std::vector<std::pair<Step, MaskAction>> known_;  // opponent's known moves, by step
  std::optional<MaskAction> attacker_now_;
  std::shared_ptr<const AttackerMoveList> all_attacker_moves_;  // within the window's budget
  mutable std::vector<double> group_index_;  // c of each active mask, filled lazily (m <= 20)
  mutable std::vector<char> group_known_;
};

}  // namespace jamsim

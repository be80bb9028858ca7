#include "players/search/greedy_planner.hpp"

#include <cstdint>
#include <optional>
#include <vector>

#include "players/game/equilibrium_path.hpp"
#include "players/game/jam_game.hpp"
#include "players/game/tie_break.hpp"

namespace jamsim {
namespace {

struct StageChoice {
  double value = 0.0;  // the attacker's payoff of the stage
  MaskAction attack;
  Mask recover = 0;
};

class OneStage {
 public:
  explicit OneStage(const JamGame& game) : game_(game) {}

  // Stage t alone: the attacker's move is known or chosen by the attacker against the defender's
  // replies; the defender's is known (to an attacker deciding) or its reply minimising the stage
  // payoff. With one stage the decider's game and the opponent's zero-sum game are the same
  // max-min, so both deciders solve it alike.
  StageChoice solve(const State& x, double spent_a, double spent_d, Step t) {
    attacks_.clear();
    const std::optional<MaskAction> known_attack = game_.known_move(Role::attacker, t);
    if (known_attack)
      attacks_.push_back({*known_attack, 0, game_.attacker_cost(*known_attack)});
    else
      game_.attacker_moves(t, spent_a, attacks_);
    const std::optional<MaskAction> known_defence = game_.known_move(Role::defender, t);
    std::vector<Candidate> values;
    std::vector<Mask> replies;
    for (const AttackerMove& a : attacks_) {
      const auto [reply, value] = defender_choice(x, spent_d, t, a.action, known_defence);
      values.push_back({value, a.count, a.cost});
      replies.push_back(reply);
    }
    const std::size_t pick =
        known_attack ? 0
                     : choose(values, /*maximise=*/true, game_.rich(Role::attacker, t, spent_a));
    return {values[pick].value, attacks_[pick].action, replies[pick]};
  }

  std::uint64_t nodes() const { return nodes_; }

 private:
  std::pair<Mask, double> defender_choice(const State& x, double spent_d, Step t,
                                          const MaskAction& attack,
                                          const std::optional<MaskAction>& known) {
    if (known) return {known->recover, payoff(x, attack, known->recover)};
    game_.defender_moves(t, spent_d, attack, moves_);
    std::vector<Candidate> values;
    for (const Mask r : moves_)
      values.push_back({payoff(x, attack, r), popcount(r), game_.defender_cost(r)});
    const std::size_t pick =
        choose(values, /*maximise=*/false, game_.rich(Role::defender, t, spent_d));
    return {moves_[pick], values[pick].value};
  }

  double payoff(const State& x, const MaskAction& attack, Mask recover) {
    ++nodes_;
    return game_.stage(x, attack, recover, next_).attacker_payoff;
  }

  const JamGame& game_;
  std::vector<AttackerMove> attacks_;
  std::vector<Mask> moves_;
  State next_;
  std::uint64_t nodes_ = 0;
};

}  // namespace

Plan greedy_plan(const Snapshot& snapshot, int steps) {
  const JamGame game(snapshot);
  OneStage stage(game);
  Plan plan = follow_equilibrium_path(game, snapshot, steps,
                                      [&](const State& x, double spent_a, double spent_d, Step t) {
                                        return stage.solve(x, spent_a, spent_d, t);
                                      });
  plan.nodes = stage.nodes();
  plan.created = plan.nodes;
  return plan;
}

}  // namespace jamsim

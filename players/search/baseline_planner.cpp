#include "players/search/baseline_planner.hpp"

#include <string>
#include <vector>

#include "players/game/equilibrium_path.hpp"
#include "players/game/tie_break.hpp"

namespace jamsim {
namespace {

struct Outcome {
  double value = 0.0;  // attacker's payoff summed from this stage to the game's end
  MaskAction attack;
  Mask recover = 0;
};

class Enumeration {
 public:
  Enumeration(const JamGame& game, std::uint64_t limit) : game_(game), limit_(limit) {}

  // The game from stage t to `end`: the decider's own game when `own`, else a zero-sum
  // continuation game in which both players move freely.
  Outcome solve(const State& x, double spent_a, double spent_d, Step t, Step end, bool own) {
    if (t > end) return {};
    if (++nodes_ > limit_)
      throw PlannerLimitError("the baseline exceeds its limit of " + std::to_string(limit_) +
                              " nodes");
    const Role decider = game_.deciding();
    const Step q_end = game_.opponent_game_end(t);
    const bool q_elsewhere = own && q_end != end;

    std::vector<AttackerMove> attacks;
    bool attacker_chooses = true;
    if (own) {
      if (auto known = game_.known_move(Role::attacker, t)) {
        attacks.push_back({*known, 0, game_.attacker_cost(*known)});
        attacker_chooses = false;
      } else if (decider == Role::defender && q_elsewhere) {
        // The attacker's move is its choice in its own zero-sum game to q_end.
        const MaskAction a = solve(x, spent_a, spent_d, t, q_end, false).attack;
        attacks.push_back({a, 0, game_.attacker_cost(a)});
        attacker_chooses = false;
      }
    }
    if (attacker_chooses) game_.attacker_moves(t, spent_a, attacks);
    const std::optional<MaskAction> known_defence =
        own ? game_.known_move(Role::defender, t) : std::nullopt;
    const bool defender_elsewhere = decider == Role::attacker && q_elsewhere && !known_defence;

    std::vector<Candidate> attack_values;
    std::vector<Mask> replies;
    for (const AttackerMove& a : attacks) {
      Mask reply = 0;
      double value = 0.0;
      if (known_defence) {
        reply = known_defence->recover;
        value = pair_value(x, spent_a, spent_d, t, a.action, reply, end, own);
      } else if (defender_elsewhere) {
        reply = defender_choice(x, spent_a, spent_d, t, a.action, q_end, false).first;
        value = pair_value(x, spent_a, spent_d, t, a.action, reply, end, own);
      } else {
        const auto choice = defender_choice(x, spent_a, spent_d, t, a.action, end, own);
        reply = choice.first;
        value = choice.second;
      }
      attack_values.push_back({value, a.count, a.cost});
      replies.push_back(reply);
    }
    const std::size_t pick = attacker_chooses ? choose(attack_values, /*maximise=*/true,
                                                       game_.rich(Role::attacker, t, spent_a))
                                              : 0;
    return {attack_values[pick].value, attacks[pick].action, replies[pick]};
  }

  std::uint64_t nodes() const { return nodes_; }

 private:
  // Stage payoff of the pair plus the value of the game from the state it leads to.
  double pair_value(const State& x, double spent_a, double spent_d, Step t,
                    const MaskAction& attack, Mask recover, Step end, bool own) {
    State next;
    const StageOutcome out = game_.stage(x, attack, recover, next);
    return out.attacker_payoff + solve(next, spent_a + game_.attacker_cost(attack),
                                       spent_d + game_.defender_cost(recover), t + 1, end, own)
                                     .value;
  }

  // The defender's reply to `attack` (it minimises the attacker's value) and that value.
  std::pair<Mask, double> defender_choice(const State& x, double spent_a, double spent_d, Step t,
                                          const MaskAction& attack, Step end, bool own) {
    std::vector<Mask> moves;
    game_.defender_moves(t, spent_d, attack, moves);
    std::vector<Candidate> values;
    for (const Mask r : moves)
      values.push_back({pair_value(x, spent_a, spent_d, t, attack, r, end, own), popcount(r),
                        game_.defender_cost(r)});
    const std::size_t pick =
        choose(values, /*maximise=*/false, game_.rich(Role::defender, t, spent_d));
    return {moves[pick], values[pick].value};
  }

  const JamGame& game_;
  std::uint64_t limit_;
  std::uint64_t nodes_ = 0;
};

}  // namespace

Plan BaselinePlanner::plan(const Snapshot& snapshot, int steps) const {
  const JamGame game(snapshot);
  Enumeration search(game, node_limit_);
  Plan plan = follow_equilibrium_path(
      game, snapshot, steps, [&](const State& x, double spent_a, double spent_d, Step t) {
        return search.solve(x, spent_a, spent_d, t, game.window_end(), true);
      });
  plan.nodes = search.nodes();
  return plan;
}

}  // namespace jamsim

// The paper's example h^A = 3, h^D = 2, T^A = T^D = 1 (equations (in0)-(in3) of section III-A),
// enumerated directly, compared with the planner on random small states. This route shares only
// the game's rules (legal moves, one stage, the tie rules) with the planner: no shared search.
#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <random>

#include "players/game/jam_game.hpp"
#include "players/game/tie_break.hpp"
#include "players/search/rolling_horizon.hpp"
#include "support/random_game.hpp"
#include "support/snapshots.hpp"

namespace jamsim {
namespace {

struct Node {
  State x;
  double sa;
  double sd;
  Step t;
};

// The paper's game for one decision, written stage by stage as the equations read.
class PaperEquations {
 public:
  explicit PaperEquations(const Snapshot& s) : game_(s), s_(s) {}

  Node child(const Node& n, const MaskAction& a, Mask r) const {
    Node c{State(), n.sa + game_.attacker_cost(a), n.sd + game_.defender_cost(r), n.t + 1};
    game_.stage(n.x, a, r, c.x);
    return c;
  }
  double u(const Node& n, const MaskAction& a, Mask r) const {
    State next;
    return game_.stage(n.x, a, r, next).attacker_payoff;
  }
  std::vector<AttackerMove> attacks(const Node& n) const {
    std::vector<AttackerMove> m;
    game_.attacker_moves(n.t, n.sa, m);
    return m;
  }
  // argmin / argmax of `value` over the defender's free moves against `a`, with its tie rules.
  Mask defender_pick(const Node& n, const MaskAction& a, const std::function<double(Mask)>& value,
                     bool minimise_attacker_value) const {
    std::vector<Mask> moves;
    game_.defender_moves(n.t, n.sd, a, moves);
    std::vector<Candidate> c;
    for (const Mask r : moves) c.push_back({value(r), popcount(r), game_.defender_cost(r)});
    return moves[choose(c, !minimise_attacker_value, game_.rich(Role::defender, n.t, n.sd))];
  }
  std::size_t attacker_pick(const Node& n, const std::vector<AttackerMove>& moves,
                            const std::function<double(const MaskAction&)>& value) const {
    std::vector<Candidate> c;
    for (const AttackerMove& m : moves) c.push_back({value(m.action), m.count, m.cost});
    return choose(c, true, game_.rich(Role::attacker, n.t, n.sa));
  }

  // Step 3: D*_3(a) in argmax -U^A_3, then A*_3 in argmax U^A_3(D*_3). Returns U^A_3.
  double step3(const Node& n) const {
    const auto moves = attacks(n);
    auto value = [&](const MaskAction& a) {
      const Mask r = defender_pick(
          n, a, [&](Mask rr) { return u(n, a, rr); }, true);
      return u(n, a, r);
    };
    return value(moves[attacker_pick(n, moves, value)].action);
  }
  // Step 2 as the defender sees it (its horizon ends here): D'_2 myopic, A'_2 from -U^D_2.
  Mask d2_prime(const Node& n, const MaskAction& a) const {
    return defender_pick(
        n, a, [&](Mask r) { return u(n, a, r); }, true);
  }
  MaskAction a2_prime(const Node& n) const {
    const auto moves = attacks(n);
    return moves[attacker_pick(n, moves,
                               [&](const MaskAction& a) { return u(n, a, d2_prime(n, a)); })]
        .action;
  }
  // Step 2 for the attacker: A*_2 in argmax U^A_2(D'_2), U^A_2 running on to step 3.
  std::pair<MaskAction, double> a2_star(const Node& n) const {
    const auto moves = attacks(n);
    auto value = [&](const MaskAction& a) {
      const Mask r = d2_prime(n, a);
      return u(n, a, r) + step3(child(n, a, r));
    };
    const MaskAction best = moves[attacker_pick(n, moves, value)].action;
    return {best, value(best)};
  }
  // Step 1: D'_1(a) in argmax U^D_1(A'_2, D'_2), over the defender's two steps.
  Mask d1_prime(const Node& n, const MaskAction& a) const {
    return defender_pick(
        n, a,
        [&](Mask r) {
          const Node c = child(n, a, r);
          const MaskAction a2 = a2_prime(c);
          return u(n, a, r) + u(c, a2, d2_prime(c, a2));
        },
        true);
  }
  // (in0): A*_1 in argmax U^A(D'_1).
  std::tuple<MaskAction, Mask, double> attacker_decision() const {
    const Node root{s_.x, s_.spent[0], s_.spent[1], s_.k};
    const auto moves = attacks(root);
    auto value = [&](const MaskAction& a) {
      const Mask r = d1_prime(root, a);
      return u(root, a, r) + a2_star(child(root, a, r)).second;
    };
    const MaskAction best = moves[attacker_pick(root, moves, value)].action;
    return {best, d1_prime(root, best), value(best)};
  }
  // (in1) for the defender deciding at k with the attacker's stage-k move seen.
  std::pair<Mask, double> defender_decision() const {
    const Node root{s_.x, s_.spent[0], s_.spent[1], s_.k};
    const MaskAction a = to_mask_action(*s_.attacker_now);
    double value = 0.0;
    const Mask r = defender_pick(
        root, a,
        [&](Mask rr) {
          const Node c = child(root, a, rr);
          const MaskAction a2 = a2_prime(c);
          return u(root, a, rr) + u(c, a2, d2_prime(c, a2));
        },
        true);
    const Node c = child(root, a, r);
    const MaskAction a2 = a2_prime(c);
    value = u(root, a, r) + u(c, a2, d2_prime(c, a2));
    return {r, -value};
  }

 private:
  JamGame game_;
  const Snapshot& s_;
};

Snapshot random_state(std::mt19937& rng, Role who) {
  test::GameSetup g;
  g.attacker = {test::uniform(rng, 0.5, 3), test::uniform(rng, 0.5, 2.5), 3, 1};
  g.defender = {test::uniform(rng, 0.5, 3), test::uniform(rng, 0.5, 2), 2, 1};
  g.b = test::pick(rng, 0, 1) == 0 ? 0.0 : 0.7;
  g.cost_strong = std::vector<double>{1.5, 2, 3}[static_cast<std::size_t>(test::pick(rng, 0, 2))];
  const int n = test::pick(rng, 3, 4);
  const auto spec = test::make_game(g, test::random_graph(rng, n, 4));
  const Step k = test::pick(rng, 0, 4);
  std::vector<double> x;
  for (int i = 0; i < n; ++i) x.push_back(test::uniform(rng, -3, 3));
  // Spend some of what was supplied before k, as a run would have.
  const double sa =
      test::uniform(rng, 0, spec->player(Role::attacker).energy.supply(k - 1 < 0 ? 0 : k - 1));
  const double sd =
      test::uniform(rng, 0, spec->player(Role::defender).energy.supply(k - 1 < 0 ? 0 : k - 1));
  Snapshot s = test::make_snapshot(spec, who, k, x, k == 0 ? 0 : sa, k == 0 ? 0 : sd);
  if (who == Role::defender) {
    // Some affordable attacker move of step k.
    const JamGame game(s);
    std::vector<AttackerMove> moves;
    game.attacker_moves(k, s.spent[0], moves);
    s.attacker_now = to_action(
        moves[static_cast<std::size_t>(test::pick(rng, 0, static_cast<int>(moves.size()) - 1))]
            .action,
        s.spec->graph.edge_count(), s.spec->graph.agents());
  }
  return s;
}

bool close(double u, double v) {
  return std::abs(u - v) <= 1e-9 * std::max({1.0, std::abs(u), std::abs(v)});
}

TEST(PaperEquations, AttackerDecisionMatchesThePlannerOnRandomStates) {
  std::mt19937 rng(20240611);
  for (int trial = 0; trial < 150; ++trial) {
    const Snapshot s = random_state(rng, Role::attacker);
    const auto [attack, reply, value] = PaperEquations(s).attacker_decision();
    const Plan p = RollingHorizonPlanner().plan(s, 1);
    ASSERT_EQ(to_mask_action(p.actions[0]), attack) << "trial " << trial;
    ASSERT_EQ(p.expected_opponent[0].recover.to_mask(), reply) << "trial " << trial;
    ASSERT_TRUE(close(p.value, value)) << "trial " << trial << ": " << p.value << " vs " << value;
  }
}

TEST(PaperEquations, DefenderDecisionMatchesThePlannerOnRandomStates) {
  std::mt19937 rng(7);
  for (int trial = 0; trial < 150; ++trial) {
    const Snapshot s = random_state(rng, Role::defender);
    const auto [reply, value] = PaperEquations(s).defender_decision();
    const Plan p = RollingHorizonPlanner().plan(s, 1);
    ASSERT_EQ(p.actions[0].recover.to_mask(), reply) << "trial " << trial;
    ASSERT_TRUE(close(p.value, value)) << "trial " << trial << ": " << p.value << " vs " << value;
  }
}

}  // namespace
}  // namespace jamsim

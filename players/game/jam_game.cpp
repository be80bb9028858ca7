#include "players/game/jam_game.hpp"

#include <algorithm>
#include <stdexcept>
#include <string>

namespace jamsim {
namespace {

// Every subset of `universe` with at most `limit` members, ascending as integers.
void bounded_subsets(Mask universe, int limit, std::vector<Mask>& out) {
  out.clear();
  if (limit < 0) return;
  if (limit >= popcount(universe)) {
    Mask s = 0;
    do {
      out.push_back(s);
      s = (s - universe) & universe;  // next submask in increasing order
    } while (s != 0);
    return;
  }
  const std::vector<int> bits = mask_to_list(universe);
  auto grow = [&](auto&& self, std::size_t from, Mask current, int left) -> void {
    out.push_back(current);
    if (left == 0) return;
    for (std::size_t i = from; i < bits.size(); ++i)
      self(self, i + 1, current | bit(bits[i]), left - 1);
  };
  grow(grow, 0, 0, limit);
  std::sort(out.begin(), out.end());
}

std::vector<std::pair<Step, MaskAction>> mask_actions(
    const std::vector<std::pair<Step, Action>>& actions) {
  std::vector<std::pair<Step, MaskAction>> out;
  out.reserve(actions.size());
  for (const auto& [k, a] : actions) out.emplace_back(k, to_mask_action(a));
  return out;
}

std::optional<MaskAction> mask_action(const std::optional<Action>& a) {
  if (!a) return std::nullopt;
  return to_mask_action(*a);
}

// The snapshot's spec, once it is known to fit the planner's 64-bit masks.
const std::shared_ptr<const GameSpec>& fitting(const Snapshot& s) {
  if (const std::optional<std::string> why = exact_planner_refusal(*s.spec))
    throw std::invalid_argument(*why);
  return s.spec;
}

}  // namespace

std::optional<std::string> exact_planner_refusal(const GameSpec& g) {
  if (g.fits_masks()) return std::nullopt;
  return "the planner's game plays in 64-bit masks: at most 64 edges named by masks (and 64 agents "
         "and 64 edges in node mode); this graph has " +
         std::to_string(g.graph.agents()) + " agents and " + std::to_string(g.graph.edge_count()) +
         " edges. Methods restricted and greedy play a larger graph on a local view of it "
         "(players/search/local_game.hpp)";
}

namespace {

// How many unit actions of `unit` cost fit in `budget` (with the energy tolerance).
int fits(double budget, double unit) {
  if (budget + kEnergyTolerance < 0.0) return -1;
  return static_cast<int>((budget + kEnergyTolerance) / unit);
}

}  // namespace

std::vector<int> attacker_move_key(const GameSpec& g, double budget) {
  const int units = g.attack_units();
  std::vector<int> key;
  const int strong = std::min(units, fits(budget, g.cost_strong));
  for (int s = 0; s <= strong; ++s)
    key.push_back(std::min(units - s, fits(budget - g.cost_strong * s, g.cost_normal)));
  return key;
}

AttackerMoveList attacker_moves_within(const GameSpec& g, const std::vector<int>& key,
                                       Mask universe) {
  AttackerMoveList out;
  std::vector<Mask> strong_sets;
  std::vector<Mask> normal_sets;
  bounded_subsets(universe, static_cast<int>(key.size()) - 1, strong_sets);
  for (const Mask s : strong_sets) {
    bounded_subsets(universe & ~s, key[static_cast<std::size_t>(popcount(s))], normal_sets);
    for (const Mask n : normal_sets) {
      AttackerMove mv;
      if (g.mode == AttackMode::node) {
        mv.action = g.node_attack(n, s);
      } else {
        mv.action.normal = n;
        mv.action.strong = s;
      }
      mv.count = popcount(n) + popcount(s);
      mv.cost = g.attacker_cost(mv.action);
      out.push_back(mv);
    }
  }
  return out;
}

std::shared_ptr<const AttackerMoveList> build_attacker_moves(const GameSpec& g,
                                                             const std::vector<int>& key) {
  const int units = g.attack_units();
  return std::make_shared<const AttackerMoveList>(attacker_moves_within(g, key, low_bits(units)));
}

double JamGame::attacker_budget(const Snapshot& s) {
  const GameSpec& g = *s.spec;
  const Step end = s.k + g.player(s.who).horizon - 1;
  const double spent_a = s.spent[static_cast<std::size_t>(index(Role::attacker))];
  return g.player(Role::attacker).energy.supply(end) - spent_a;
}

JamGame::JamGame(const Snapshot& s)
    : JamGame(s,
              build_attacker_moves(*fitting(s), attacker_move_key(*s.spec, attacker_budget(s)))) {}

JamGame::JamGame(const Snapshot& s, std::shared_ptr<const AttackerMoveList> moves)
    : spec_(fitting(s)),
      who_(s.who),
      k_(s.k),
      known_(mask_actions(s.opponent_commitments)),
      attacker_now_(mask_action(s.attacker_now)),
      all_attacker_moves_(std::move(moves)) {
  const GameSpec& g = *spec_;
  end_ = k_ + g.player(who_).horizon - 1;
  const PlayerSpec& q = g.player(opponent(who_));
  d_q_ = q.schedule.first_at_or_after(k_);
  f_q_ = d_q_ ? std::min(*d_q_ + q.horizon - 1, end_) : end_;
}

std::optional<MaskAction> JamGame::known_move(Role who, Step t) const {
  if (who == who_) return std::nullopt;
  if (who == Role::attacker && t == k_ && attacker_now_) return attacker_now_;
  if (d_q_ && t >= *d_q_) return std::nullopt;
  const auto it = std::lower_bound(known_.begin(), known_.end(), t,
                                   [](const auto& entry, Step step) { return entry.first < step; });
  if (it != known_.end() && it->first == t) return it->second;
  return MaskAction{};
}

void JamGame::attacker_moves(Step t, double spent, std::vector<AttackerMove>& out) const {
  out.clear();
  const EnergyParams& e = spec_->player(Role::attacker).energy;
  for (const AttackerMove& mv : *all_attacker_moves_)
    if (e.affordable(spent, t, mv.cost)) out.push_back(mv);
}

void JamGame::defender_moves(Step t, double spent, const MaskAction& attack,
                             std::vector<Mask>& out) const {
  const Mask down = spec_->link.recoverable_mask(attack.normal, attack.strong);
  const double budget = spec_->player(Role::defender).energy.supply(t) - spent;
  const int limit = fits(budget, spec_->cost_recover);
  bounded_subsets(down, std::min(popcount(down), limit), out);
  if (out.empty()) out.push_back(0);  // the empty move is always affordable
}

bool JamGame::rich(Role who, Step t, double spent) const {
  const GameSpec& g = *spec_;
  const EnergyParams& e = g.player(who).energy;
  double all = 0.0;
  if (who == Role::defender)
    all = g.cost_recover * g.graph.edge_count();
  else
    all = g.cost_normal * (g.mode == AttackMode::node ? g.graph.agents() : g.graph.edge_count());
  return e.rho + kEnergyTolerance >= all && spent + all <= e.supply(t) + kEnergyTolerance;
}

void JamGame::step(const State& x, const MaskAction& attack, Mask recover, State& next) const {
  const GameSpec& g = *spec_;
  consensus_step(g.graph, g.link.active(attack.normal, attack.strong, recover), x, next);
}

StageOutcome JamGame::stage(const State& x, const MaskAction& attack, Mask recover,
                            State& next) const {
  const GameSpec& g = *spec_;
  StageOutcome out;
  out.active = g.link.active(attack.normal, attack.strong, recover);
  consensus_step(g.graph, out.active, x, next);
  out.z = disagreement(next);
  // The table is allocated on the first stage, not with the game: a planner that asks for a
  // stage or two per decision should not clear 2^m entries every decision.
  if (group_index_.empty() && g.graph.mask_width() <= 20) {
    group_index_.assign(std::size_t{1} << g.graph.mask_width(), 0.0);
    group_known_.assign(std::size_t{1} << g.graph.mask_width(), 0);
  }
  if (!group_index_.empty()) {
    const auto i = static_cast<std::size_t>(out.active);
    if (group_known_[i] == 0) {
      group_index_[i] = g.graph.group_index(out.active);
      group_known_[i] = 1;
    }
    out.c = group_index_[i];
  } else {
    out.c = g.graph.group_index(out.active);
  }
  out.attacker_payoff = g.attacker_payoff(out.z, out.c);
  return out;
}

}  // namespace jamsim

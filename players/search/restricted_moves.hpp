// The attacker move list of planner.method restricted (docs/planner.md, "Restricted"): the
// `moves` most promising moves of the exact planner's list, in that list's order, built without
// listing the whole of it.
#pragma once

#include <cstdint>
#include <memory>
#include <vector>

#include "players/game/jam_game.hpp"
#include "players/snapshot.hpp"

namespace jamsim {

// Each attack unit's score at the decision (edges in edge mode, agents in node mode): an edge
// (i, j) scores w_ij |x_i - x_j|^2 (what its update would remove of the disagreement), doubled when
// it lies in a cut of the graph the attacker can afford to jam whole (a bridge, or an edge at an
// agent of degree at most the units it can jam); an agent the sum over its edges.
std::vector<double> attack_unit_scores(const Snapshot& snapshot);

// The units restricted's moves are drawn from (see below), best first, ties by index: at most
// `moves`, fewer when the moves over them would pass 16 x `moves`.
std::vector<int> best_attack_units(const Snapshot& snapshot, std::uint64_t moves);

// The `moves` most promising moves of the decision's list, ascending as the exact list is (so the
// tie rules see them in the exact planner's order). They are drawn from the moves over the
// best-scoring units (at most `moves` units, fewer when their moves would pass 16 x `moves`); they
// rank by their one-stage value against the defender's best reply at X[k], ties to the earlier
// move of the list, taken in turns over their costs, cheapest first, so that each cost keeps its
// best moves whatever a stage affords; the empty move is always among them. Null when `moves`
// covers the whole list: the exact planner's list is then the one to use. With `always`, the list
// is built even then (the tests compare it with the exact one).
std::shared_ptr<const AttackerMoveList> restricted_attacker_moves(const Snapshot& snapshot,
                                                                  std::uint64_t moves,
                                                                  bool always = false);

}  // namespace jamsim

// A decision on a graph wider than the planner's 64-bit masks, played on a local view of it
// (docs/planner.md, "Past 64 edges"). The view numbers the edges the decision can touch first (the
// edges the decider's candidate moves use and those of the opponent's known moves, ascending),
// then every other edge; its masks name only the first ones, and the others are held up at every
// stage, as they are in the run: no one jams or boosts them in the window, and a valid scenario
// has no edge down when quiet. So the view's game is the decision's game restricted to moves over
// those edges: same agents, states, weights, energies, horizons and rules, and a plan found in it
// is a plan of the decision once its edges are renamed back.
#pragma once

#include <vector>

#include "players/snapshot.hpp"

namespace jamsim {

struct LocalView {
  Snapshot snapshot;        // the view's decision: its graph narrowed, its link model masked
  std::vector<int> global;  // the view's edge i is the decision's edge global[i]
};

// `units`: the decision's edges the decider's candidate moves may use, best first. The edges of
// the opponent's known moves are always in the view; the units fill the rest of its 64 in their
// order. Edge mode only. Throws Error (run_failed) when the known moves alone pass 64 edges.
LocalView local_view(const Snapshot& snapshot, const std::vector<int>& units);

// `plan`, found on the view, in the decision's edges.
Plan to_decision_edges(Plan plan, const LocalView& view);

}  // namespace jamsim

// A decision on a graph wider than the planner's 64-bit masks, played on a local view of it
// (docs/planner.md, "Past 64 edges"). The view numbers the edges the decision can touch first (the
// edges of the opponent's known moves and those the decider's candidate moves use, ascending),
// then every other edge; its masks name only the first ones, and the others are held up at every
// stage, as they are in the run: no one jams or boosts them in the window, and a valid scenario
// has no edge down when quiet. In node mode it also numbers the agents it may attack first (the
// opponent's known targets and the best candidates, every edge at them masked). So the view's game
// is the decision's game restricted to moves over those units: same agents, states, weights,
// energies, horizons and rules, and a plan found in it is a plan of the decision once its edges
// and agents are renamed back.
#pragma once

#include <vector>

#include "players/snapshot.hpp"

namespace jamsim {

struct LocalView {
  Snapshot snapshot;              // the view's decision: its graph narrowed, its link model masked
  std::vector<int> global;        // the view's edge i is the decision's edge global[i]
  std::vector<int> global_agent;  // the view's agent i is the decision's agent global_agent[i]
};

// `units`: the decision's attack units (edges, or agents in node mode) the decider's candidate
// moves may use, best first. The opponent's known moves are always in the view; the units fill the
// rest of its 64 edges (and 64 agents) in their order, a unit that does not fit skipped. Throws
// Error (run_failed) when the known moves alone pass 64 edges or agents. In edge mode the agents
// keep their numbers.
LocalView local_view(const Snapshot& snapshot, const std::vector<int>& units);

// `plan`, found on the view, in the decision's edges and agents.
Plan to_decision_edges(Plan plan, const LocalView& view);

}  // namespace jamsim

// The plain floor every other method must beat (planner.method greedy, docs/planner.md): at each
// committed step, a one-stage best response to what the decider knows of the opponent's move
// there, whatever the decider's horizon. It plays by JamGame's rules and the tie rules of
// MODEL.md section 8, so with h = 1 it is the exact planner.
#pragma once

#include "players/snapshot.hpp"

namespace jamsim {

// The decider's moves for steps k .. k + steps - 1, each chosen over a window of one stage: the
// opponent's move at a stage is the one the decider knows, else its choice in the one-stage
// zero-sum game. `nodes` counts the (attack, reply) pairs valued.
Plan greedy_plan(const Snapshot& snapshot, int steps);

}  // namespace jamsim

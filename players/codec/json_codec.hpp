// One JSON encoding of the model's values, shared by the trace (app/trace/recorder.cpp) and the
// co-simulation protocol (the `decide`, `welcome` and `step` messages), so the two say the same
// thing by construction (docs/trace.md, docs/protocol.md).
#pragma once

#include <nlohmann/json.hpp>

#include "agents/action.hpp"
#include "agents/consensus.hpp"
#include "agents/mask.hpp"
#include "players/game_spec.hpp"
#include "players/role.hpp"
#include "players/schedule.hpp"
#include "sim/step.hpp"

namespace jamsim::codec {

using Json = nlohmann::ordered_json;

// A set as its members, ascending: [0, 3].
Json set_json(const EdgeSet& s);
// One number per agent when the state is one-dimensional, else one list per agent.
Json state_json(const State& x);
// {"k", and "normal"/"strong" (+ "normal_nodes"/"strong_nodes" in node mode) or "recover"}.
Json action_json(Role who, Step k, const Action& a, AttackMode mode);
// {"period","offset"}, {"steps"} or {"never": true}.
Json schedule_json(const DecisionSchedule& s);

}  // namespace jamsim::codec

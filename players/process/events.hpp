// The events of the attacker and defender processes: their own timers, their actions with the
// energy account after them, and their decisions. Plain data, like every payload.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "agents/action.hpp"
#include "players/role.hpp"
#include "sim/step.hpp"

namespace jamsim {

// Self-addressed timers: a player schedules these for itself.
struct DecisionDue {
  Role who;
};
struct ActDue {
  Role who;
};

// A player's action of step k, with its energy account after it.
struct ActionTaken {
  Role who;
  Step k;
  Action action;
  double cost;
  double spent;   // cumulative, including this step
  double supply;  // kappa + rho * k
  double wasted;  // cumulative (defender)
};

struct DecisionMade {
  Role who;
  Step k;
  Step window_end;  // k + h - 1
  Step commit_end;  // last step this decision commits
  std::string strategy;
  std::vector<Action> plan;               // actions for k .. commit_end
  std::vector<Action> expected_opponent;  // the opponent's moves the plan expects (may be empty)
  bool has_value = false;
  double value = 0.0;
  std::uint64_t nodes = 0;
  double elapsed_ms = -1.0;  // only with --timings
};

}  // namespace jamsim

// The phases of one step, MODEL.md section 5; their numeric order is their delivery order. The
// co-simulation join has a phase of its own before them, so that peers have joined before the
// attacker's first decision whatever order the processes were added in.
#pragma once

#include <cstdint>

namespace jamsim {

enum class Phase : std::uint8_t {
  join = 0,
  attacker_decide = 1,
  attacker_act = 2,
  defender_decide = 3,
  defender_act = 4,
  settle = 5,
  measure = 6,
};

}  // namespace jamsim

// Simulated time: an integer step, so "at the same time" is exact equality.
#pragma once

#include <cstdint>

namespace jamsim {

using Step = std::int64_t;

}  // namespace jamsim

// The strategies a scenario may name, in one table: the loader's word list (and so its "expected
// one of" message), the name <-> StrategyKind map and to_string all read it. A new strategy adds
// its row here and its factory in app/run/simulation.cpp.
#pragma once

#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "app/scenario/scenario.hpp"

namespace jamsim {

struct StrategyName {
  const char* name;  // as written in a scenario
  StrategyKind kind;
};

// In the order the loader's message lists them.
const std::vector<StrategyName>& strategy_names();

// The names alone, in the same order.
std::vector<std::string> strategy_words();

std::optional<StrategyKind> strategy_kind(std::string_view name);

}  // namespace jamsim

#include "app/scenario/strategy_names.hpp"

namespace jamsim {

const std::vector<StrategyName>& strategy_names() {
  static const std::vector<StrategyName> names = {
      {"rolling-horizon", StrategyKind::rolling_horizon},
      {"scripted", StrategyKind::scripted},
      {"none", StrategyKind::none},
      {"external", StrategyKind::external},
  };
  return names;
}

std::vector<std::string> strategy_words() {
  std::vector<std::string> words;
  for (const StrategyName& s : strategy_names()) words.emplace_back(s.name);
  return words;
}

std::optional<StrategyKind> strategy_kind(std::string_view name) {
  for (const StrategyName& s : strategy_names())
    if (name == s.name) return s.kind;
  return std::nullopt;
}

const char* to_string(StrategyKind kind) {
  for (const StrategyName& s : strategy_names())
    if (s.kind == kind) return s.name;
  return "?";
}

}  // namespace jamsim

// A name-to-factory registry of strategies: the scenario loader checks a player's `strategy`
// against it (and lists its names when one is unknown), and the run builds the player's Strategy
// from the entry the loader found. Adding a strategy is one file (the strategy and its factory)
// plus one registration line (docs/architecture.md, "Adding a strategy").
//
// Generic over what a factory is given (`Context`), so that players/ knows nothing of the
// scenario or the co-simulation that the application's factories read.
#pragma once

#include <deque>
#include <functional>
#include <memory>
#include <stdexcept>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "players/snapshot.hpp"

namespace jamsim {

// Which keys of a player's section a strategy takes, beyond strategy, energy, cost, horizon and
// the schedule (docs/scenario.md).
struct StrategyTraits {
  bool idle = false;           // never decides: energy and cost may be left out (none)
  bool needs_horizon = false;  // plans over `horizon`, which is then required (rolling-horizon)
  bool takes_script = false;   // plays the `script` key, which is then required (scripted)
  bool takes_peer = false;     // played by a process that connects: the peer keys (external)
};

template <class Context>
class StrategyRegistry {
 public:
  // Null for a strategy that plays no move (none), or one that cannot be built for `Context`
  // (an external player while a scenario is only checked).
  using Factory = std::function<std::unique_ptr<Strategy>(const Context&)>;

  struct Entry {
    std::string name;  // as written in a scenario
    StrategyTraits traits;
    Factory make;
  };

  // Throws std::invalid_argument for an empty or already registered name. Register before any
  // scenario is loaded: the registry is not locked.
  const Entry& add(Entry entry) {
    if (entry.name.empty()) throw std::invalid_argument("a strategy needs a name");
    if (find(entry.name) != nullptr)
      throw std::invalid_argument("strategy " + entry.name + " is registered already");
    return entries_.emplace_back(std::move(entry));
  }

  // Null when no strategy has this name. An entry's address is stable: a scenario keeps it.
  const Entry* find(std::string_view name) const {
    for (const Entry& e : entries_)
      if (e.name == name) return &e;
    return nullptr;
  }

  // In the order of registration: the order the loader's "expected one of" message lists them.
  std::vector<std::string> names() const {
    std::vector<std::string> out;
    for (const Entry& e : entries_) out.push_back(e.name);
    return out;
  }

  // The names of the strategies with a trait, joined by " or " ("external").
  std::string names_with(bool StrategyTraits::*trait) const {
    std::string out;
    for (const Entry& e : entries_)
      if (e.traits.*trait) out += (out.empty() ? "" : " or ") + e.name;
    return out;
  }

 private:
  std::deque<Entry> entries_;  // a deque: adding never moves an entry
};

}  // namespace jamsim

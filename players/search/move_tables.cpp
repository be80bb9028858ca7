#include "players/search/move_tables.hpp"

#include <algorithm>
#include <utility>

namespace jamsim {

std::shared_ptr<const MoveTable> make_move_table(const LinkModel& link,
                                                 std::shared_ptr<const AttackerMoveList> moves) {
  auto table = std::make_shared<MoveTable>();
  table->moves = std::move(moves);
  const AttackerMoveList& all = *table->moves;
  for (const AttackerMove& mv : all) table->links.push_back(MoveLinks::of(link, mv.action));
  // Strongest first (dearest, then largest masks): a good attack found early prunes the rest.
  table->by_cost.resize(all.size());
  for (std::size_t i = 0; i < all.size(); ++i)
    table->by_cost[i] = static_cast<std::uint32_t>(all.size() - 1 - i);
  std::stable_sort(table->by_cost.begin(), table->by_cost.end(),
                   [&](std::uint32_t a, std::uint32_t b) { return all[a].cost > all[b].cost; });
  return table;
}

std::shared_ptr<const MoveTable> MoveTables::get(const std::shared_ptr<const GameSpec>& spec,
                                                 double budget) {
  std::vector<int> key = attacker_move_key(*spec, budget);
  const std::lock_guard<std::mutex> hold(lock_);
  if (spec != spec_) {
    entries_.clear();
    spec_ = spec;
  }
  for (const auto& [k, table] : entries_)
    if (k == key) return table;
  std::shared_ptr<const MoveTable> table =
      make_move_table(spec->link, build_attacker_moves(*spec, key));
  const AttackerMoveList& all = *table->moves;
  // A run meets few keys (the budget cycles with the attacker's spending); a bound keeps an
  // unusual one from growing without limit.
  // So does a cap on the moves kept: a decision's list is bounded by planner.node_limit, and
  // sixteen of the largest kept would hold many times what one decision may.
  while (!entries_.empty() &&
         (entries_.size() >= kMaxEntries || kept_moves() + all.size() > kMaxKeptMoves))
    entries_.erase(entries_.begin());
  entries_.emplace_back(std::move(key), table);
  return table;
}

}  // namespace jamsim

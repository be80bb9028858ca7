// The attacker's move lists of a planner's decisions, with what the search needs of each move:
// the links it leaves up under any reply, and the search order. Cached across decisions.
#pragma once

#include <cstdint>
#include <memory>
#include <mutex>
#include <utility>
#include <vector>

#include "players/game/jam_game.hpp"

namespace jamsim {

// The links one attacker move leaves up. Each edge's state depends on its own jamming level and
// boost alone, so under a reply r the active set is (plain & ~r) | (boosted & r), for any r:
// four operations where the link model's general form takes twenty.
struct MoveLinks {
  Mask down = 0;     // what a boost brings up
  Mask plain = 0;    // active with no boost
  Mask boosted = 0;  // active with every edge boosted
  int down_count = 0;

  static MoveLinks of(const LinkModel& link, const MaskAction& a) {
    const Mask down = link.recoverable_mask(a.normal, a.strong);
    return {down, link.active(a.normal, a.strong, 0), link.active(a.normal, a.strong, ~Mask{0}),
            popcount(down)};
  }
  Mask active(Mask r) const { return (plain & ~r) | (boosted & r); }
};

// What the search needs of one attacker move list: the list, the links of each move, and the
// search order.
struct MoveTable {
  std::shared_ptr<const AttackerMoveList> moves;
  std::vector<MoveLinks> links;        // per move
  std::vector<std::uint32_t> by_cost;  // move indices, dearest first, larger masks first
};

// The table of a move list (ascending by (mask(S), mask(N)), as build_attacker_moves() orders
// it, or any sublist of such a list): its links and its search order.
std::shared_ptr<const MoveTable> make_move_table(const LinkModel& link,
                                                 std::shared_ptr<const AttackerMoveList> moves);

// The move tables of one planner's recent decisions, by the key of their budget. The lists are
// pure functions of (scenario, key), so reusing one cannot change a plan.
class MoveTables {
 public:
  // The table of the moves within `budget` (by its key) in `spec`'s scenario.
  std::shared_ptr<const MoveTable> get(const std::shared_ptr<const GameSpec>& spec, double budget);

 private:
  std::size_t kept_moves() const {
    std::size_t n = 0;
    for (const auto& entry : entries_) n += entry.second->moves->size();
    return n;
  }
  static constexpr std::size_t kMaxEntries = 16;
  static constexpr std::size_t kMaxKeptMoves = std::size_t{1} << 20;
  std::mutex lock_;
  std::shared_ptr<const GameSpec> spec_;  // held, so that its address cannot be reused
  std::vector<std::pair<std::vector<int>, std::shared_ptr<const MoveTable>>> entries_;
};

}  // namespace jamsim

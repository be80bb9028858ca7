// The planner's hash tables: the children of a node (ChildSet, merging pairs that reach the same
// state), a value per active set (MaskValues), and the c of each active set across decisions
// (GroupIndexCache). Slots are stamped rather than cleared, so starting afresh costs nothing.
#pragma once

#include <algorithm>
#include <bit>
#include <cstddef>
#include <cstdint>
#include <memory>
#include <utility>
#include <vector>

#include "players/game_spec.hpp"
#include "players/search/windows.hpp"

namespace jamsim::search {

// Energies are merged on equality, as doubles; +0.0 folds -0.0 so that equal means equal bits.
inline std::uint64_t bits(double v) {
  return std::bit_cast<std::uint64_t>(v + 0.0);
}

// A child of a node: the state an (attacker, defender) pair leads to. Pairs reaching the same
// (active set, spent_A, spent_D) reach the same state, so they share one child and one subtree;
// at the window's last stage only the active set matters. What is known of its value w (stage
// payoff plus the child's value) grows as searches with different windows need more.
struct Child {
  Mask active = 0;
  double spent_a = 0.0;
  double spent_d = 0.0;
  double payoff = 0.0;
  bool seen = false;   // state and payoff computed
  bool exact = false;  // w known
  double w = 0.0;
  double w_max = kInf;      // w <= w_max
  double w_min = -kInf;     // w >= w_min
  std::uint32_t batch = 0;  // request slot in the current round, + 1
};

// Children of one node in one game, with an index by key and their states. Slots are stamped
// instead of cleared, so reusing the set for the next node costs nothing.
class ChildSet {
 public:
  void reset(std::size_t state_size) {
    children.clear();
    state_size_ = state_size;
    if (slots_.empty()) slots_.assign(64, Slot{});
    if (++stamp_ == 0) {
      std::fill(slots_.begin(), slots_.end(), Slot{});
      stamp_ = 1;
    }
    mask_ = slots_.size() - 1;
  }
  std::uint32_t find_or_add(Mask active, double spent_a, double spent_d, bool key_energies) {
    const std::uint64_t a = key_energies ? bits(spent_a) : 0;
    const std::uint64_t d = key_energies ? bits(spent_d) : 0;
    const std::uint64_t h = hash(active, a, d);
    for (std::size_t i = h & mask_;; i = (i + 1) & mask_) {
      Slot& s = slots_[i];
      if (s.stamp != stamp_) {
        s = {active, a, d, stamp_, static_cast<std::uint32_t>(children.size())};
        Child c;
        c.active = active;
        c.spent_a = spent_a;
        c.spent_d = spent_d;
        children.push_back(c);
        if (states_.size() < children.size() * state_size_)
          states_.resize(2 * children.size() * state_size_);
        if (2 * children.size() > slots_.size()) grow();
        return static_cast<std::uint32_t>(children.size() - 1);
      }
      if (s.active == active && s.a == a && s.d == d) return s.index;
    }
  }
  double* state(std::uint32_t child) { return states_.data() + child * state_size_; }
  std::size_t bytes() const {
    return children.capacity() * sizeof(Child) + slots_.capacity() * sizeof(Slot) +
           states_.capacity() * sizeof(double);
  }
  std::vector<Child> children;

 private:
  struct Slot {
    Mask active = 0;
    std::uint64_t a = 0;
    std::uint64_t d = 0;
    std::uint32_t stamp = 0;
    std::uint32_t index = 0;
  };
  static std::uint64_t hash(Mask active, std::uint64_t a, std::uint64_t d) {
    std::uint64_t h = active * 0x9E3779B97F4A7C15ull ^
                      (a + 0x632BE59BD9B4E019ull) * 0xC2B2AE3D27D4EB4Full ^
                      (d + 0x165667B19E3779F9ull) * 0xD6E8FEB86659FD93ull;
    return h ^ (h >> 29);
  }
  void grow() {
    std::vector<Slot> old;
    old.swap(slots_);
    slots_.assign(old.size() * 2, Slot{});
    mask_ = slots_.size() - 1;
    for (const Slot& s : old) {
      if (s.stamp != stamp_) continue;
      std::size_t i = hash(s.active, s.a, s.d) & mask_;
      while (slots_[i].stamp == stamp_) i = (i + 1) & mask_;
      slots_[i] = s;
    }
  }
  std::vector<Slot> slots_;
  std::vector<double> states_;
  std::size_t state_size_ = 0;
  std::uint32_t stamp_ = 0;
  std::size_t mask_ = 0;
};

// A value per active set, computed the first time it is asked for: the leaves of one last-stage
// node (a leaf is worth its stage payoff, which depends on the active set alone) and the c of
// every active set met. Stamped slots, so that starting afresh costs nothing. On up to 10 edges
// a slot per mask (16 KiB): the lookup is one load, where hashing and probing were on the path
// to every attack's first bound; on more edges, open addressing.
class MaskValues {
 public:
  void reset(int edges) {
    direct_ = edges <= kDirectBits;
    if (direct_ && table_.empty()) table_.assign(std::size_t{1} << kDirectBits, Direct{});
    if (!direct_ && slots_.empty()) resize(64);
    if (++stamp_ == 0) {
      std::fill(slots_.begin(), slots_.end(), Slot{});
      std::fill(table_.begin(), table_.end(), Direct{});
      stamp_ = 1;
    }
    count_ = 0;
  }
  std::size_t size() const { return count_; }
  std::size_t bytes() const {
    return table_.capacity() * sizeof(Direct) + slots_.capacity() * sizeof(Slot);
  }
  // The value of `active`, computed by `value(active)` the first time it is asked for.
  template <class F>
  double get(Mask active, F&& value) {
    if (direct_) {
      Direct& d = table_[static_cast<std::size_t>(active)];
      if (d.stamp == stamp_) return d.value;
      d = {value(active), stamp_};
      ++count_;
      return d.value;
    }
    for (std::size_t i = home(active);; i = (i + 1) & mask_) {
      const Slot& s = slots_[i];
      if (s.stamp != stamp_) break;
      if (s.active == active) return s.value;
    }
    const double v = value(active);
    if (2 * (count_ + 1) > slots_.size()) resize(2 * slots_.size());
    std::size_t i = home(active);
    while (slots_[i].stamp == stamp_) i = (i + 1) & mask_;
    slots_[i] = {active, v, stamp_};
    ++count_;
    return v;
  }

 private:
  static constexpr int kDirectBits = 10;
  struct Direct {
    double value = 0.0;
    std::uint32_t stamp = 0;
  };
  struct Slot {
    Mask active = 0;
    double value = 0.0;
    std::uint32_t stamp = 0;
  };
  std::size_t home(Mask active) const {
    return static_cast<std::size_t>((active * 0x9E3779B97F4A7C15ull) >> shift_);
  }
  void resize(std::size_t size) {
    std::vector<Slot> old;
    old.swap(slots_);
    slots_.assign(size, Slot{});
    mask_ = size - 1;
    shift_ = 64 - std::countr_zero(size);
    for (const Slot& s : old) {
      if (s.stamp != stamp_) continue;
      std::size_t i = home(s.active);
      while (slots_[i].stamp == stamp_) i = (i + 1) & mask_;
      slots_[i] = s;
    }
  }
  bool direct_ = false;
  std::vector<Direct> table_;  // by mask, on up to kDirectBits edges
  std::vector<Slot> slots_;
  std::size_t mask_ = 0;
  int shift_ = 64;
  std::size_t count_ = 0;
  std::uint32_t stamp_ = 0;
};

// c of each active set met, by open addressing. c depends on the graph and the active set
// alone, so the values stay true from one decision to the next while the scenario is the same:
// a run meets the same active sets decision after decision, and Graph::group_index is costly.
class GroupIndexCache {
 public:
  // Keeps what is cached when `spec` is the scenario it was computed for; holding the pointer
  // keeps that scenario alive, so a new one can never reuse its address. A long run on a large
  // graph starts afresh past 2^18 entries rather than growing without end.
  void use(const std::shared_ptr<const GameSpec>& spec) {
    if (spec == spec_ && values_.size() < (std::size_t{1} << 18)) return;
    spec_ = spec;
    values_.reset(spec->graph.mask_width());
  }
  template <class F>
  double get(Mask active, F&& compute) {
    return values_.get(active, std::forward<F>(compute));
  }
  std::size_t bytes() const { return values_.bytes(); }

 private:
  std::shared_ptr<const GameSpec> spec_;
  MaskValues values_;
};

}  // namespace jamsim::search

// A set of edges (or of nodes, in node mode) of any size: element e stands for edge e. A set has a
// capacity (the graph's edge count, or node count) but is compared as the set of its members, so
// a default set (capacity 0) equals and mixes with an empty set of any capacity. The total order is
// the integer order of the members' bits (highest element decides): for sets within 64 elements it
// is exactly the order of their 64-bit Mask, which the planner's tie rules and every trace use.
#pragma once

#include <algorithm>
#include <boost/dynamic_bitset.hpp>
#include <compare>
#include <cstddef>
#include <cstdint>
#include <stdexcept>
#include <vector>

#include "agents/mask.hpp"

namespace jamsim {

class EdgeSet {
 public:
  EdgeSet() = default;
  // The empty set of `size` elements' capacity.
  explicit EdgeSet(int size) : bits_(static_cast<std::size_t>(size)) {}
  static EdgeSet all(int size) {
    EdgeSet s(size);
    s.bits_.set();
    return s;
  }
  // Bits at or above `size` are dropped.
  static EdgeSet from_mask(Mask m, int size) {
    EdgeSet s(size);
    for_each_bit(m, [&](int i) {
      if (i < size) s.bits_.set(static_cast<std::size_t>(i));
    });
    return s;
  }
  // Precondition: every item in [0, size).
  static EdgeSet from_list(const std::vector<int>& items, int size) {
    EdgeSet s(size);
    for (const int i : items) s.set(i);
    return s;
  }
  // Precondition: no member at or above 64 (a capacity above 64 is fine when those bits are clear).
  Mask to_mask() const {
    if (bits_.num_blocks() == 0) return 0;
    if (bits_.find_next(63) != Bits::npos) throw std::logic_error("EdgeSet::to_mask past 64 bits");
    std::vector<std::uint64_t> blocks(bits_.num_blocks());
    boost::to_block_range(bits_, blocks.begin());
    return blocks[0];
  }
  std::vector<int> to_list() const {
    std::vector<int> out;
    out.reserve(static_cast<std::size_t>(count()));
    for_each([&](int i) { out.push_back(i); });
    return out;
  }

  int size() const { return static_cast<int>(bits_.size()); }
  bool test(int i) const {
    const auto u = static_cast<std::size_t>(i);
    return u < bits_.size() && bits_.test(u);
  }
  // Grows the capacity to hold i.
  void set(int i) {
    const auto u = static_cast<std::size_t>(i);
    if (u >= bits_.size()) bits_.resize(u + 1);
    bits_.set(u);
  }
  void reset(int i) {
    if (static_cast<std::size_t>(i) < bits_.size()) bits_.reset(static_cast<std::size_t>(i));
  }
  int count() const { return static_cast<int>(bits_.count()); }
  bool any() const { return bits_.any(); }
  bool none() const { return bits_.none(); }
  bool is_subset_of(const EdgeSet& other) const {
    if (bits_.size() == other.bits_.size()) return bits_.is_subset_of(other.bits_);
    return (*this - other).none();
  }

  // Members, ascending.
  template <class F>
  void for_each(F&& f) const {
    for (std::size_t i = bits_.find_first(); i != Bits::npos; i = bits_.find_next(i))
      f(static_cast<int>(i));
  }

  EdgeSet& operator|=(const EdgeSet& o) {
    widen_to(o.bits_.size());
    if (o.bits_.size() == bits_.size()) {
      bits_ |= o.bits_;
    } else {
      o.for_each([&](int i) { bits_.set(static_cast<std::size_t>(i)); });
    }
    return *this;
  }
  EdgeSet& operator&=(const EdgeSet& o) {
    if (o.bits_.size() == bits_.size()) {
      bits_ &= o.bits_;
    } else {
      for_each([&](int i) {
        if (!o.test(i)) bits_.reset(static_cast<std::size_t>(i));
      });
    }
    return *this;
  }
  // And-not: the members not in `o`.
  EdgeSet& operator-=(const EdgeSet& o) {
    if (o.bits_.size() == bits_.size()) {
      bits_ -= o.bits_;
    } else {
      o.for_each([&](int i) { reset(i); });
    }
    return *this;
  }
  friend EdgeSet operator|(EdgeSet a, const EdgeSet& b) { return a |= b; }
  friend EdgeSet operator&(EdgeSet a, const EdgeSet& b) { return a &= b; }
  friend EdgeSet operator-(EdgeSet a, const EdgeSet& b) { return a -= b; }

  friend bool operator==(const EdgeSet& a, const EdgeSet& b) {
    if (a.bits_.size() == b.bits_.size()) return a.bits_ == b.bits_;
    return compare(a, b) == 0;
  }
  // Integer order of the members' bits, whatever the capacities.
  friend std::strong_ordering operator<=>(const EdgeSet& a, const EdgeSet& b) {
    const int c = compare(a, b);
    return c < 0 ? std::strong_ordering::less
                 : (c > 0 ? std::strong_ordering::greater : std::strong_ordering::equal);
  }

 private:
  using Bits = boost::dynamic_bitset<std::uint64_t>;

  void widen_to(std::size_t size) {
    if (size > bits_.size()) bits_.resize(size);
  }
  // boost's operator< is the integer order for equal sizes only (from the highest block down);
  // unequal capacities are compared at the larger one.
  static int compare(const EdgeSet& a, const EdgeSet& b) {
    if (a.bits_.size() == b.bits_.size())
      return a.bits_ < b.bits_ ? -1 : (b.bits_ < a.bits_ ? 1 : 0);
    const std::size_t size = std::max(a.bits_.size(), b.bits_.size());
    Bits x = a.bits_;
    Bits y = b.bits_;
    x.resize(size);
    y.resize(size);
    return x < y ? -1 : (y < x ? 1 : 0);
  }

  Bits bits_;
};

}  // namespace jamsim

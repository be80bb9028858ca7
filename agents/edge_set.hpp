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

// Up to 64 elements' capacity the members live in one inline word (no heap: a set is made per
// event and per step, and the planner's graphs are that small); past 64, in a dynamic bitset.
class EdgeSet {
 public:
  EdgeSet() = default;
  // The empty set of `size` elements' capacity.
  explicit EdgeSet(int size) : size_(size) {
    if (!inline_()) big_.resize(static_cast<std::size_t>(size));
  }
  static EdgeSet all(int size) {
    EdgeSet s(size);
    if (s.inline_())
      s.word_ = low_bits(size);
    else
      s.big_.set();
    return s;
  }
  // Bits at or above `size` are dropped.
  static EdgeSet from_mask(Mask m, int size) {
    EdgeSet s(size);
    if (s.inline_()) {
      s.word_ = m & low_bits(size);
    } else {
      for_each_bit(m, [&](int i) { s.big_.set(static_cast<std::size_t>(i)); });
    }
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
    if (inline_()) return word_;
    if (big_.find_next(63) != Bits::npos) throw std::logic_error("EdgeSet::to_mask past 64 bits");
    Mask m = 0;
    for_each([&](int i) { m |= bit(i); });
    return m;
  }
  std::vector<int> to_list() const {
    std::vector<int> out;
    out.reserve(static_cast<std::size_t>(count()));
    for_each([&](int i) { out.push_back(i); });
    return out;
  }

  int size() const { return size_; }
  bool test(int i) const {
    if (i < 0 || i >= size_) return false;
    return inline_() ? ((word_ >> i) & 1U) != 0 : big_.test(static_cast<std::size_t>(i));
  }
  // Grows the capacity to hold i.
  void set(int i) {
    widen_to(i + 1);
    if (inline_())
      word_ |= bit(i);
    else
      big_.set(static_cast<std::size_t>(i));
  }
  void reset(int i) {
    if (i < 0 || i >= size_) return;
    if (inline_())
      word_ &= ~bit(i);
    else
      big_.reset(static_cast<std::size_t>(i));
  }
  int count() const { return inline_() ? popcount(word_) : static_cast<int>(big_.count()); }
  bool any() const { return inline_() ? word_ != 0 : big_.any(); }
  bool none() const { return !any(); }
  bool is_subset_of(const EdgeSet& other) const {
    if (inline_() && other.inline_()) return (word_ & ~other.word_) == 0;
    if (size_ == other.size_) return big_.is_subset_of(other.big_);
    return (*this - other).none();
  }

  // Members, ascending.
  template <class F>
  void for_each(F&& f) const {
    if (inline_()) {
      for_each_bit(word_, f);
      return;
    }
    for (std::size_t i = big_.find_first(); i != Bits::npos; i = big_.find_next(i))
      f(static_cast<int>(i));
  }

  EdgeSet& operator|=(const EdgeSet& o) {
    widen_to(o.size_);
    if (inline_()) {
      word_ |= o.word_;  // o's capacity is at most this one's: inline too
    } else if (o.size_ == size_) {
      big_ |= o.big_;
    } else {
      o.for_each([&](int i) { big_.set(static_cast<std::size_t>(i)); });
    }
    return *this;
  }
  EdgeSet& operator&=(const EdgeSet& o) {
    if (inline_() && o.inline_()) {
      word_ &= o.word_;
    } else if (o.size_ == size_) {
      big_ &= o.big_;
    } else {
      for_each([&](int i) {
        if (!o.test(i)) reset(i);
      });
    }
    return *this;
  }
  // And-not: the members not in `o`.
  EdgeSet& operator-=(const EdgeSet& o) {
    if (inline_() && o.inline_()) {
      word_ &= ~o.word_;
    } else if (o.size_ == size_) {
      big_ -= o.big_;
    } else {
      o.for_each([&](int i) { reset(i); });
    }
    return *this;
  }
  friend EdgeSet operator|(EdgeSet a, const EdgeSet& b) { return a |= b; }
  friend EdgeSet operator&(EdgeSet a, const EdgeSet& b) { return a &= b; }
  friend EdgeSet operator-(EdgeSet a, const EdgeSet& b) { return a -= b; }

  friend bool operator==(const EdgeSet& a, const EdgeSet& b) {
    if (a.inline_() && b.inline_()) return a.word_ == b.word_;
    if (a.size_ == b.size_) return a.big_ == b.big_;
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

  bool inline_() const { return size_ <= kMaxMaskBits; }
  void widen_to(int size) {
    if (size <= size_) return;
    if (size > kMaxMaskBits) {
      if (inline_()) {
        big_ = Bits(static_cast<std::size_t>(size), word_);
        word_ = 0;
      } else {
        big_.resize(static_cast<std::size_t>(size));
      }
    }
    size_ = size;
  }
  // The members in a bitset of `size` bits (at least the capacity).
  Bits as_bits(std::size_t size) const {
    if (!inline_()) {
      Bits b = big_;
      b.resize(size);
      return b;
    }
    return Bits(size, word_);
  }
  // boost's operator< is the integer order for equal sizes only (from the highest block down);
  // unequal capacities are compared at the larger one.
  static int compare(const EdgeSet& a, const EdgeSet& b) {
    if (a.inline_() && b.inline_()) return a.word_ < b.word_ ? -1 : (b.word_ < a.word_ ? 1 : 0);
    if (a.size_ == b.size_) return a.big_ < b.big_ ? -1 : (b.big_ < a.big_ ? 1 : 0);
    const auto size = static_cast<std::size_t>(std::max(a.size_, b.size_));
    const Bits x = a.as_bits(size);
    const Bits y = b.as_bits(size);
    return x < y ? -1 : (y < x ? 1 : 0);
  }

  int size_ = 0;
  Mask word_ = 0;  // the members while size_ <= 64
  Bits big_;       // the members past 64 (big_.size() == size_), else empty
};

}  // namespace jamsim

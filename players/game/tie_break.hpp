// The tie rules of MODEL.md section 8, implemented once. Candidates are given in ascending mask
// order ((mask(S), mask(N)) for the attacker, mask(R) for the defender), so "smallest mask" is
// "first in the list" once the other rules have spoken.
#pragma once

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <vector>

namespace jamsim {

inline constexpr double kTieTolerance = 1e-9;

// Purely relative: decisions do not change when every value is scaled; two exact zeros tie.
inline bool ties(double u, double v) {
  return std::abs(u - v) <= kTieTolerance * std::max(std::abs(u), std::abs(v));
}

struct Candidate {
  double value;  // summed value from this stage to the game's end, in the chooser's favour or not
  int count;     // |N| + |S| (nodes in node mode) or |R|
  double cost;   // this stage's cost
};

// Index of the chosen candidate. `maximise` is the chooser's sense on `value`; `rich` is whether
// it can afford to act on everything forever (rule 1). Requires a non-empty list.
inline std::size_t choose(const std::vector<Candidate>& c, bool maximise, bool rich) {
  double best = c.front().value;
  for (const Candidate& x : c) best = maximise ? std::max(best, x.value) : std::min(best, x.value);
  int best_count = -1;
  for (const Candidate& x : c) {
    if (!ties(x.value, best)) continue;
    if (best_count < 0 || (rich ? x.count > best_count : x.count < best_count))
      best_count = x.count;
  }
  double best_cost = 0.0;
  bool have_cost = false;
  for (const Candidate& x : c) {
    if (!ties(x.value, best) || x.count != best_count) continue;
    if (!have_cost || x.cost < best_cost) best_cost = x.cost;
    have_cost = true;
  }
  for (std::size_t i = 0; i < c.size(); ++i) {
    const Candidate& x = c[i];
    if (ties(x.value, best) && x.count == best_count && ties(x.cost, best_cost)) return i;
  }
  return 0;  // unreachable: the best candidate itself passes every filter
}

// choose() over candidates given in rank order (ascending mask order) by value(i) and count(i),
// when a candidate's cost is a function of its count, as the defender's is (cost_recover per
// edge): candidates of one count then cost the same, the cost rule never splits them, and two
// passes do what choose() does in four. Returns what choose() returns. Requires n > 0.
template <class Value, class Count>
std::size_t choose_by_count(std::size_t n, bool maximise, bool rich, const Value& value,
                            const Count& count) {
  double best = value(0);
  if (std::isnan(best)) return 0;  // nothing ties with a NaN best; later NaNs never become it
  for (std::size_t i = 1; i < n; ++i) {
    const double v = value(i);
    if (maximise ? best < v : v < best) best = v;
  }
  int best_count = -1;
  std::size_t pick = 0;
  for (std::size_t i = 0; i < n; ++i) {
    if (!ties(value(i), best)) continue;
    const int k = count(i);
    if (best_count < 0 || (rich ? k > best_count : k < best_count)) {
      best_count = k;
      pick = i;
    }
  }
  return pick;
}

// choose() without building the list, for the planner's hot loop: candidate i of n, in any
// order, has value(i), count(i), cost(i), and rank(i), its place in ascending mask order. Every
// rule but the last is a function of the set of candidates, and "first in the list" is the
// smallest rank, so this returns the i of the candidate that choose() returns from the list in
// rank order. That holds for NaN values too (choose() skips them unless the first candidate is
// one, and then picks it); counts and costs must be finite. Requires n > 0.
template <class Value, class Count, class Cost, class Rank>
std::size_t choose_ranked(std::size_t n, bool maximise, bool rich, const Value& value,
                          const Count& count, const Cost& cost, const Rank& rank) {
  std::size_t front = 0;
  bool have = false;
  double best = 0.0;
  for (std::size_t i = 0; i < n; ++i) {
    if (rank(i) < rank(front)) front = i;
    const double v = value(i);
    if (std::isnan(v)) continue;
    if (!have || (maximise ? v > best : v < best)) best = v;
    have = true;
  }
  if (!have || std::isnan(value(front))) return front;  // nothing ties with a NaN best
  int best_count = -1;
  double best_cost = 0.0;
  for (std::size_t i = 0; i < n; ++i) {
    if (!ties(value(i), best)) continue;
    const int k = count(i);
    if (best_count < 0 || (rich ? k > best_count : k < best_count)) {
      best_count = k;
      best_cost = cost(i);
    } else if (k == best_count) {
      best_cost = std::min(best_cost, cost(i));
    }
  }
  std::size_t pick = n;
  for (std::size_t i = 0; i < n; ++i)
    if (count(i) == best_count && ties(value(i), best) && ties(cost(i), best_cost) &&
        (pick == n || rank(i) < rank(pick)))
      pick = i;
  return pick;
}

}  // namespace jamsim

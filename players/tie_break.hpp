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

}  // namespace jamsim

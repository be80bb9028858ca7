// When a player decides (MODEL.md section 5): periodically at offset + j * period, at an
// explicit list of steps, or never (strategy `none`). A decision at k commits the player up to its
// next decision; after the last one, to the end of that decision's window.
#pragma once

#include <optional>
#include <vector>

#include "sim/step.hpp"

namespace jamsim {

class DecisionSchedule {
 public:
  enum class Kind { periodic, explicit_steps, never };

  static DecisionSchedule periodic(Step period, Step offset);
  // Strictly increasing, non-negative steps (the loader checks; this throws otherwise).
  static DecisionSchedule explicit_steps(std::vector<Step> steps);
  static DecisionSchedule never() { return DecisionSchedule(Kind::never, 1, 0, {}); }

  Kind kind() const { return kind_; }
  Step period() const { return period_; }
  Step offset() const { return offset_; }
  const std::vector<Step>& steps() const { return steps_; }

  bool due(Step k) const;
  std::optional<Step> first_at_or_after(Step k) const;
  std::optional<Step> next_after(Step k) const { return first_at_or_after(k + 1); }
  // Last step committed by a decision at k (which must be due).
  Step commitment_end(Step k, int horizon) const;

 private:
  DecisionSchedule(Kind kind, Step period, Step offset, std::vector<Step> steps)
      : kind_(kind), period_(period), offset_(offset), steps_(std::move(steps)) {}

  Kind kind_;
  Step period_;
  Step offset_;
  std::vector<Step> steps_;
};

}  // namespace jamsim

#include "players/schedule.hpp"

#include <algorithm>
#include <stdexcept>

namespace jamsim {

DecisionSchedule DecisionSchedule::periodic(Step period, Step offset) {
  if (period < 1 || offset < 0) throw std::invalid_argument("period >= 1 and offset >= 0 required");
  return DecisionSchedule(Kind::periodic, period, offset, {});
}

DecisionSchedule DecisionSchedule::explicit_steps(std::vector<Step> steps) {
  for (std::size_t i = 0; i < steps.size(); ++i) {
    if (steps[i] < 0) throw std::invalid_argument("decision steps must be non-negative");
    if (i > 0 && steps[i] <= steps[i - 1])
      throw std::invalid_argument("decision steps must be strictly increasing");
  }
  return DecisionSchedule(Kind::explicit_steps, 1, 0, std::move(steps));
}

bool DecisionSchedule::due(Step k) const {
  switch (kind_) {
    case Kind::periodic:
      return k >= offset_ && (k - offset_) % period_ == 0;
    case Kind::explicit_steps:
      return std::binary_search(steps_.begin(), steps_.end(), k);
    case Kind::never:
      return false;
  }
  return false;
}

std::optional<Step> DecisionSchedule::first_at_or_after(Step k) const {
  switch (kind_) {
    case Kind::periodic: {
      if (k <= offset_) return offset_;
      const Step j = (k - offset_ + period_ - 1) / period_;
      return offset_ + j * period_;
    }
    case Kind::explicit_steps: {
      const auto it = std::lower_bound(steps_.begin(), steps_.end(), k);
      if (it == steps_.end()) return std::nullopt;
      return *it;
    }
    case Kind::never:
      return std::nullopt;
  }
  return std::nullopt;
}

Step DecisionSchedule::commitment_end(Step k, int horizon) const {
  if (const auto next = next_after(k)) return *next - 1;
  return k + horizon - 1;
}

}  // namespace jamsim

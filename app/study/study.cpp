#include "app/study/study.hpp"

#include <stdexcept>

#include "app/study/canonical.hpp"

namespace jamsim::study {

std::int64_t Axis::size() const {
  if (!is_range) return static_cast<std::int64_t>(values.size());
  return (to - from) / step + 1;  // the parser keeps from <= to and the count within kMaxRuns
}

Value Axis::value(std::int64_t i) const {
  if (i < 0 || i >= size()) throw std::out_of_range("axis value index out of range");
  if (!is_range) return values[static_cast<std::size_t>(i)];
  return Value{canonical_integer(from + i * step), range_where};
}

std::int64_t Study::grid_points() const {
  std::int64_t n = 1;
  for (const Axis& a : grid) n *= a.size();
  return n;
}

std::int64_t Study::zip_points() const {
  return zip.empty() ? 1 : zip.front().size();
}

std::int64_t Study::run_count() const {
  return grid_points() * zip_points() * replications;
}

}  // namespace jamsim::study

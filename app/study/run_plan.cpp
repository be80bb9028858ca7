#include "app/study/run_plan.hpp"

#include <stdexcept>
#include <utility>

#include "app/study/draws.hpp"
#include "app/study/run_seed.hpp"

namespace jamsim::study {

RunPlan::RunPlan(Study study, ListLengths list_lengths)
    : study_(std::move(study)),
      list_lengths_(std::move(list_lengths)),
      count_(study_.run_count()) {}

const Axis& RunPlan::axis(std::size_t i) const {
  return i < study_.grid.size() ? study_.grid[i] : study_.zip[i - study_.grid.size()];
}

std::vector<std::int64_t> RunPlan::indices(std::int64_t id) const {
  if (id < 0 || id >= count_)
    throw std::out_of_range("run id " + std::to_string(id) + " is not in 0.." +
                            std::to_string(count_ - 1));
  std::int64_t rest = id / study_.replications;
  const std::int64_t zip_index = rest % study_.zip_points();
  rest /= study_.zip_points();
  std::vector<std::int64_t> out(study_.grid.size() + study_.zip.size(), zip_index);
  for (std::size_t i = study_.grid.size(); i-- > 0;) {
    const std::int64_t size = study_.grid[i].size();
    out[i] = rest % size;
    rest /= size;
  }
  return out;
}

RunPoint RunPlan::run(std::int64_t id) const {
  const std::vector<std::int64_t> at = indices(id);
  RunPoint p;
  p.id = id;
  p.replication = id % study_.replications;
  for (std::size_t i = 0; i < at.size(); ++i)
    p.axes.push_back(KeyValue{axis(i).key, axis(i).value(at[i]).canonical});
  p.seed = run_seed(study_.seed, p.axes, p.replication);
  for (const RandomKey& k : study_.random) {
    const auto length = list_lengths_.find(k.key);
    p.drawn.push_back(KeyValue{
        k.key, draw(k, p.seed,
                    length == list_lengths_.end() ? std::nullopt
                                                  : std::optional<std::size_t>(length->second))});
  }
  return p;
}

std::vector<Override> RunPlan::overrides(const RunPoint& point) const {
  const std::vector<std::int64_t> at = indices(point.id);
  if (point.axes.size() != at.size() || point.drawn.size() != study_.random.size())
    throw std::invalid_argument("the run point is not one of this study's");
  std::vector<Override> out;
  for (const Setting& s : study_.set)
    out.push_back(Override{s.key, s.value.canonical, s.value.where.origin});
  for (std::size_t i = 0; i < at.size(); ++i)
    out.push_back(
        Override{point.axes[i].key, point.axes[i].value, axis(i).value(at[i]).where.origin});
  for (std::size_t i = 0; i < point.drawn.size(); ++i)
    out.push_back(
        Override{point.drawn[i].key, point.drawn[i].value, study_.random[i].where.origin});
  return out;
}

}  // namespace jamsim::study

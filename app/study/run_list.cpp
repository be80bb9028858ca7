#include "app/study/run_list.hpp"

#include <ios>

namespace jamsim::study {

std::string run_list_line(const RunPoint& point) {
  std::string line = std::to_string(point.id);
  for (const KeyValue& kv : point.axes) line += " " + kv.key + "=" + kv.value;
  return line + " replication=" + std::to_string(point.replication) +
         " seed=" + std::to_string(point.seed) + "\n";
}

void write_run_list(std::ostream& out, const RunPlan& plan) {
  for (std::int64_t id = 0; id < plan.run_count(); ++id) {
    out << run_list_line(plan.run(id));
    if (!out) throw std::ios_base::failure("writing the run list failed");
  }
  out.flush();
  if (!out) throw std::ios_base::failure("writing the run list failed");
}

}  // namespace jamsim::study

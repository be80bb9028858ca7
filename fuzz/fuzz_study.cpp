// The study file (app/study): any text is either a Study or an InputError naming the file; a
// Study's plan gives every run a point, and checking it against a scenario (which applies each
// value as an override) refuses only with InputErrors. Anything else is a finding.
#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "app/errors/input_error.hpp"
#include "app/scenario/scenario.hpp"
#include "app/study/check_study.hpp"
#include "app/study/list_lengths.hpp"
#include "app/study/run_list.hpp"
#include "app/study/run_plan.hpp"
#include "app/study/study_file.hpp"

#include "base_scenario.hpp"

namespace {

// The base every fuzzed study is checked and planned against.
const std::string& kBase = jamsim::fuzzing::base_scenario();

void plan_some_runs(const jamsim::study::Study& study, const jamsim::study::ListLengths& lengths) {
  const jamsim::study::RunPlan plan(study, lengths);
  const std::int64_t n = plan.run_count();
  for (const std::int64_t id : {std::int64_t{0}, n / 2, n - 1}) {
    const jamsim::study::RunPoint point = plan.run(id);
    (void)jamsim::study::run_list_line(point);
    try {
      (void)jamsim::parse_scenario(kBase, "base.yaml", plan.overrides(point));
    } catch (const jamsim::InputError&) {
      // An invalid point: a row of its own in a study.
    }
  }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size > 64 * 1024) return -1;
  const std::string text(reinterpret_cast<const char*>(data), size);
  try {
    const jamsim::study::Study study = jamsim::study::parse_study(text, "fuzz/study.yaml");
    const jamsim::study::ListLengths lengths = jamsim::study::list_lengths(study, kBase);
    jamsim::study::check_study(
        study,
        [](const std::vector<jamsim::Override>& o) {
          (void)jamsim::parse_scenario(kBase, "base.yaml", o);
        },
        lengths);
    plan_some_runs(study, lengths);
  } catch (const jamsim::InputError&) {
    // A refusal with a location is the promised outcome for a bad study file.
  }
  return 0;
}

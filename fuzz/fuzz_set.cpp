// `--set KEY=VALUE` (app/scenario/overrides.hpp): any argument is either refused with an
// InputError or applied; an applied override either loads or is refused like the file, and the
// resolved text of one that loads loads too, to a scenario with the same steps and x0.
// Anything else (another exception, a crash, a hang, a resolved text that does not load) is a
// finding.
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <string>
#include <vector>

#include "app/errors/input_error.hpp"
#include "app/scenario/overrides.hpp"
#include "app/scenario/scenario.hpp"

#include "base_scenario.hpp"

namespace {

const std::string& kBase = jamsim::fuzzing::base_scenario();

}  // namespace

// One argument per line of the input, applied in order.
extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size > 16 * 1024) return -1;
  const std::string text(reinterpret_cast<const char*>(data), size);
  std::vector<jamsim::Override> overrides;
  try {
    std::size_t from = 0;
    while (from <= text.size() && overrides.size() < 8) {
      const std::size_t end = std::min(text.find('\n', from), text.size());
      overrides.push_back(jamsim::parse_set_argument(text.substr(from, end - from)));
      from = end + 1;
    }
  } catch (const jamsim::InputError&) {
    return 0;
  }
  jamsim::Scenario loaded;
  try {
    loaded = jamsim::parse_scenario(kBase, "base.yaml", overrides);
  } catch (const jamsim::InputError&) {
    return 0;
  }
  const std::string resolved = jamsim::resolved_scenario_text(kBase, "base.yaml", overrides);
  const jamsim::Scenario again = jamsim::parse_scenario(resolved, "resolved.yaml");
  if (again.steps != loaded.steps || again.x0 != loaded.x0) std::abort();
  return 0;
}

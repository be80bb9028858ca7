// The scenario reader and loader (app/scenario): any text is either a Scenario or an InputError
// naming the file; anything else (another exception, a crash, a hang) is a finding.
#include <cstddef>
#include <cstdint>
#include <string>

#include "app/errors/input_error.hpp"
#include "app/scenario/scenario.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  // Scenarios are small; a bigger input only slows the search down.
  if (size > 64 * 1024) return -1;
  const std::string text(reinterpret_cast<const char*>(data), size);
  try {
    (void)jamsim::parse_scenario(text, "fuzz.yaml");
  } catch (const jamsim::InputError&) {
    // A refusal with a location is the promised outcome for bad input.
  }
  return 0;
}

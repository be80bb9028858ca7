// Overrides of a scenario's keys (docs/scenario.md, "Overrides"): a `--set KEY=VALUE` read from the
// command line, and the file with its overrides written out as one scenario. The loader applies
// them to the file's YAML tree before the grammar reads it (scenario_overrides.cpp).
#pragma once

#include <string>
#include <vector>

#include "app/scenario/override.hpp"

namespace jamsim {

// "KEY=VALUE", split at the first '='; its origin is "--set KEY=VALUE". Throws InputError
// (syntax) for an argument with no '=', an empty key or an empty part of the key path.
Override parse_set_argument(const std::string& argument);

// The scenario file `text` with the overrides applied, as one YAML document that loads to the
// same Scenario as parse_scenario(text, path, overrides) (comments and layout are not kept).
// Throws InputError when the file is not a YAML map or an override cannot be applied; the
// grammar is not checked, so the text of an invalid point can be written and read back.
std::string resolved_scenario_text(const std::string& text, const std::string& path,
                                   const std::vector<Override>& overrides);

}  // namespace jamsim

// The canonical JSON text (canonical.hpp) of a located YAML value of a study file, or an
// InputError naming its line when it has none: a number that is not finite, an explicit tag, a
// map key that is not a string, a key given twice, nesting deeper than kMaxValueDepth.
#pragma once

#include <string>

#include "app/scenario/yaml_reader.hpp"

namespace jamsim::study {

// Deep enough for any scenario value (the deepest, a script entry, is three levels); a bound,
// because an alias may refer to its own list (`&a [*a]`), which yaml-cpp builds as a cycle.
inline constexpr int kMaxValueDepth = 32;

std::string canonical_json(const yaml::Reader& r, const yaml::Val& v);

}  // namespace jamsim::study

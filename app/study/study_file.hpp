// The study file (docs/studies.md): YAML, strict like a scenario. Both functions return a complete
// Study or throw one InputError naming the study file, the line, the column and the key; the
// checks that need the scenario itself (key paths, types) are check_study's (check_study.hpp).
#pragma once

#include <string>

#include "app/study/study.hpp"

namespace jamsim::study {

Study load_study(const std::string& path);
// `path` names the file in messages and origins, and is the folder `scenario` is relative to.
Study parse_study(const std::string& text, const std::string& path);

}  // namespace jamsim::study

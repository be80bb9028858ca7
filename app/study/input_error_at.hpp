// Throws the InputError of a results file, a manifest or an option, built in one place where
// gcc 12 at -O3 would otherwise report a bogus -Wrestrict inside InputError's message
// (gcc bug 105329; tests/app/cli/test_error_kinds.cpp meets the same).
#pragma once

#include <cstdint>
#include <string>

namespace jamsim::study {

[[noreturn]] void throw_input_error(const std::string& file, std::int64_t line, std::int64_t column,
                                    const std::string& key, const std::string& message);

}  // namespace jamsim::study

#include "app/study/input_error_at.hpp"

// gcc 12 at -O3 reports a bogus -Wrestrict inside InputError's message formatting when it is
// inlined here (gcc bug 105329: std::string operator+ on a literal); the one place the study code
// builds an InputError silences it, for gcc only.
#if defined(__GNUC__) && !defined(__clang__)
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wrestrict"
#endif
#include "app/errors/input_error.hpp"

namespace jamsim::study {

void throw_input_error(const std::string& file, std::int64_t line, std::int64_t column,
                       const std::string& key, const std::string& message) {
  throw InputError(file, static_cast<int>(line), static_cast<int>(column), key, message);
}

}  // namespace jamsim::study

#if defined(__GNUC__) && !defined(__clang__)
#pragma GCC diagnostic pop
#endif

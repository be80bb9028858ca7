// Canonical JSON text of a study's values (docs/studies.md, "Canonical values"): the one spelling
// of a value that its seed, its column in the results file and its override are made from, so
// `3`, `3.0` and `+3` are one point. No spaces; integers as integers (any number of digits); other
// numbers in the shortest form that reads back to the same double, and a double with an integer
// value below 2^53 as that integer; strings as JSON strings (UTF-8 kept, controls escaped); maps
// with their keys sorted by bytes.
#pragma once

#include <cstdint>
#include <string>
#include <string_view>

namespace jamsim::study {

std::string canonical_integer(std::int64_t x);
// A decimal integer literal ([+-]digits), of any length, without its sign's '+' and leading zeros.
std::string canonical_integer_literal(std::string_view literal);
// x must be finite.
std::string canonical_number(double x);
// s must be UTF-8.
std::string canonical_string(std::string_view s);

}  // namespace jamsim::study

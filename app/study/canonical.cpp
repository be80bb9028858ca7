#include "app/study/canonical.hpp"

#include <charconv>
#include <cmath>
#include <nlohmann/json.hpp>
#include <stdexcept>
#include <system_error>

namespace jamsim::study {

std::string canonical_integer(std::int64_t x) {
  return std::to_string(x);
}

std::string canonical_integer_literal(std::string_view literal) {
  bool negative = false;
  if (!literal.empty() && (literal[0] == '+' || literal[0] == '-')) {
    negative = literal[0] == '-';
    literal.remove_prefix(1);
  }
  while (literal.size() > 1 && literal[0] == '0') literal.remove_prefix(1);
  if (literal == "0") negative = false;  // -0 is 0
  std::string out(negative ? "-" : "");
  out += literal;
  return out;
}

std::string canonical_number(double x) {
  if (!std::isfinite(x)) throw std::invalid_argument("canonical_number: not finite");
  // Below 2^53 every integer is a double and back, so 3.0 and 3 are written (and seeded) alike.
  constexpr double kExact = 9007199254740992.0;
  if (x == std::trunc(x) && std::fabs(x) < kExact)
    return canonical_integer(static_cast<std::int64_t>(x));
  char buf[64];
  // Without a format, to_chars writes the shortest text that reads back to x (C++17 [charconv]).
  const auto res = std::to_chars(buf, buf + sizeof buf, x);
  if (res.ec != std::errc()) throw std::runtime_error("canonical_number: to_chars failed");
  return std::string(buf, res.ptr);
}

std::string canonical_string(std::string_view s) {
  // nlohmann's escaping: \" \\ \b \f \n \r \t, \u00xx for the other controls, UTF-8 as it is.
  return nlohmann::json(std::string(s))
      .dump(-1, ' ', false, nlohmann::json::error_handler_t::strict);
}

}  // namespace jamsim::study

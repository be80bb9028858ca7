// UTF-8 at the boundary. Scenario text is refused when it is not UTF-8 (yaml_reader), while a
// path is legal with any bytes on Linux, so it is escaped where it reaches a JSON trace (nlohmann's
// dump throws on invalid UTF-8).
#pragma once

#include <cstddef>
#include <cstdio>
#include <string>
#include <string_view>

namespace jamsim {

// The offset of the first byte that does not start or continue a well-formed UTF-8 sequence
// (RFC 3629: no overlong forms, no surrogates U+D800..U+DFFF, nothing above U+10FFFF), or npos.
inline std::size_t first_invalid_utf8(std::string_view s) {
  std::size_t i = 0;
  while (i < s.size()) {
    const auto b0 = static_cast<unsigned char>(s[i]);
    if (b0 < 0x80) {
      ++i;
      continue;
    }
    // The length of the sequence and the range of its second byte (Table 3-7 of Unicode 15):
    // the narrowed ranges after E0, ED, F0 and F4 are what refuse overlongs, surrogates and
    // code points above U+10FFFF.
    std::size_t len = 0;
    unsigned char lo = 0x80;
    unsigned char hi = 0xBF;
    if (b0 >= 0xC2 && b0 <= 0xDF) {
      len = 2;
    } else if (b0 >= 0xE0 && b0 <= 0xEF) {
      len = 3;
      if (b0 == 0xE0) lo = 0xA0;
      if (b0 == 0xED) hi = 0x9F;
    } else if (b0 >= 0xF0 && b0 <= 0xF4) {
      len = 4;
      if (b0 == 0xF0) lo = 0x90;
      if (b0 == 0xF4) hi = 0x8F;
    } else {
      return i;  // a continuation byte, C0/C1 (always overlong) or F5..FF
    }
    if (i + len > s.size()) return i;
    const auto b1 = static_cast<unsigned char>(s[i + 1]);
    if (b1 < lo || b1 > hi) return i;
    for (std::size_t j = 2; j < len; ++j) {
      const auto bj = static_cast<unsigned char>(s[i + j]);
      if (bj < 0x80 || bj > 0xBF) return i;
    }
    i += len;
  }
  return std::string_view::npos;
}

inline bool is_valid_utf8(std::string_view s) {
  return first_invalid_utf8(s) == std::string_view::npos;
}

// Valid UTF-8 is returned as it is. Otherwise each byte that is not part of a well-formed sequence
// becomes \xNN and each backslash \\, so the result is valid UTF-8 and the escaping can be undone.
inline std::string escape_invalid_utf8(std::string_view s) {
  if (is_valid_utf8(s)) return std::string(s);
  std::string out;
  while (!s.empty()) {
    const std::size_t bad = first_invalid_utf8(s);
    const std::string_view good = s.substr(0, bad == std::string_view::npos ? s.size() : bad);
    for (const char c : good) {
      if (c == '\\') out += '\\';
      out += c;
    }
    if (bad == std::string_view::npos) break;
    char buf[8];
    std::snprintf(buf, sizeof buf, "\\x%02x",
                  static_cast<unsigned int>(static_cast<unsigned char>(s[bad])));
    out += buf;
    s.remove_prefix(bad + 1);
  }
  return out;
}

}  // namespace jamsim

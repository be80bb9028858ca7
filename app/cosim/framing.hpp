// The co-simulation's framing (internal to app/cosim; docs/protocol.md, "Transport and framing"):
// one JSON object a line, ended by "\n" (a "\r" before it dropped, blank lines skipped), at most
// kMaxPeerLine bytes without the newline; and the fatal error line jamsim writes as its last word.
// Socket-free, so the transport (line_link.hpp, listener.hpp) and the join (peer_link.cpp) share
// it.
#pragma once

#include <optional>
#include <string>

#include <nlohmann/json.hpp>

#include "app/cosim/peer_link.hpp"

namespace jamsim::cosim {

inline const std::string kLineTooLong =
    "sent a line longer than 1 MiB (" + std::to_string(kMaxPeerLine) + " bytes) without a newline";

// The next non-blank line in `buf` (its newline and a trailing CR removed), taken out of it.
inline std::optional<std::string> take_line(std::string& buf) {
  for (;;) {
    const std::size_t nl = buf.find('\n');
    if (nl == std::string::npos) return std::nullopt;
    std::string line = buf.substr(0, nl);
    buf.erase(0, nl + 1);
    if (!line.empty() && line.back() == '\r') line.pop_back();
    if (line.find_first_not_of(" \t") != std::string::npos) return line;
  }
}

inline std::string error_line(const std::string& message) {
  nlohmann::ordered_json j;
  j["type"] = "error";
  j["message"] = message;
  j["fatal"] = true;
  return j.dump();
}

}  // namespace jamsim::cosim

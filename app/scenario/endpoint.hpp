// Where a co-simulation peer connects: the endpoint grammar of the scenario's `endpoint` keys
// (docs/scenario.md), shared by the loader and the transport so that the two cannot differ.
#pragma once

#include <cstdint>
#include <string>

namespace jamsim {

struct PeerEndpoint {
  enum class Kind { tcp, unix_socket };
  Kind kind = Kind::tcp;
  std::string host;  // tcp: an IP address or "localhost"
  std::uint16_t port = 0;
  std::string path;  // unix
  std::string text;  // as written in the scenario

  // Throws std::invalid_argument for anything but "tcp://HOST:PORT" and "unix:PATH".
  static PeerEndpoint parse(const std::string& text);
};

}  // namespace jamsim

#include "app/scenario/endpoint.hpp"

#include "app/scenario/yaml_reader.hpp"

#include <algorithm>
#include <stdexcept>

namespace jamsim {

PeerEndpoint PeerEndpoint::parse(const std::string& text) {
  PeerEndpoint ep;
  ep.text = text;
  const std::string tcp = "tcp://";
  const std::string local = "unix:";
  if (text.rfind(tcp, 0) == 0) {
    const std::string rest = text.substr(tcp.size());
    const std::size_t colon = rest.rfind(':');
    if (colon == std::string::npos || colon == 0)
      throw std::invalid_argument("expected tcp://HOST:PORT, got '" + yaml::clip(text) + "'");
    ep.kind = Kind::tcp;
    ep.host = rest.substr(0, colon);
    if (ep.host.size() >= 2 && ep.host.front() == '[' && ep.host.back() == ']')
      ep.host = ep.host.substr(1, ep.host.size() - 2);
    const std::string port = rest.substr(colon + 1);
    int p = 0;
    const bool digits =
        !port.empty() && port.size() <= 5 &&
        std::all_of(port.begin(), port.end(), [](char c) { return c >= '0' && c <= '9'; });
    if (digits) p = std::stoi(port);
    if (!digits || p < 1 || p > 65535)
      throw std::invalid_argument("the port of '" + yaml::clip(text) +
                                  "' must be an integer in 1..65535");
    ep.port = static_cast<std::uint16_t>(p);
    return ep;
  }
  if (text.rfind(local, 0) == 0) {
    if (text.size() == local.size())
      throw std::invalid_argument("unix: needs a socket path, as in unix:/tmp/x");
    ep.kind = Kind::unix_socket;
    ep.path = text.substr(local.size());
    return ep;
  }
  throw std::invalid_argument("expected \"tcp://127.0.0.1:PORT\" or \"unix:PATH\", got '" +
                              yaml::clip(text) + "'");
}

}  // namespace jamsim

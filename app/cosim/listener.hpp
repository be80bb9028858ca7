// The co-simulation's transport, listening side (internal to app/cosim): one endpoint's listening
// socket, TCP or a Unix stream socket made private before anyone can connect, and the socket
// file it leaves to remove at the end.
#pragma once

#include <optional>
#include <string>

#include "app/cosim/line_link.hpp"

namespace jamsim::cosim {

struct Listener {
  std::string endpoint;
  std::optional<Acceptor> acceptor;
  bool tcp = false;
  std::string created_path;  // a Unix socket file to remove at the end

  // Binds and listens at the endpoint. Throws std::exception saying why it cannot; a socket
  // file it created before failing is still in created_path, so close() removes it.
  void open(asio::io_context& io);
  // Stops accepting; the socket file stays until close().
  void stop_accepting();
  // Stops accepting and removes the Unix socket file this listener created.
  void close();
};

}  // namespace jamsim::cosim

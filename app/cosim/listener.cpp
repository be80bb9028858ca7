#include "app/cosim/listener.hpp"

#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <filesystem>
#include <stdexcept>

namespace jamsim::cosim {
namespace {

// A socket in a directory anyone may write to could be replaced by another user's, who would
// then read the peers' tokens: refused, unless the sticky bit keeps others from removing or
// renaming our files there (as in /tmp) and the directory is root's or ours.
void check_socket_directory(const std::string& path) {
  const std::string parent = std::filesystem::path(path).parent_path().string();
  const std::string dir = parent.empty() ? std::string(".") : parent;
  struct stat st {};
  if (::stat(dir.c_str(), &st) != 0)
    throw std::runtime_error("cannot inspect the directory " + dir + ": " + std::strerror(errno));
  if ((st.st_mode & S_IWOTH) == 0) return;
  const bool sticky = (st.st_mode & S_ISVTX) != 0;
  if (sticky && (st.st_uid == 0 || st.st_uid == ::geteuid())) return;
  throw std::runtime_error("the directory " + dir + " is writable by anyone" +
                           (sticky ? " and owned by another user" : " without the sticky bit") +
                           ": another user could replace the socket; use a private directory");
}

void bind_tcp(Acceptor& acc, const PeerEndpoint& ep) {
  ErrorCode ec;
  const asio::ip::address addr = ep.host == "localhost"
                                     ? asio::ip::address(asio::ip::address_v4::loopback())
                                     : asio::ip::make_address(ep.host, ec);
  if (ec) throw std::runtime_error("the host must be an IP address or localhost");
  const Proto::endpoint where{asio::ip::tcp::endpoint(addr, ep.port)};
  acc.open(where.protocol());
  acc.set_option(asio::socket_base::reuse_address(true));
  acc.bind(where);
}

}  // namespace

void Listener::open(asio::io_context& io) {
  const PeerEndpoint ep = PeerEndpoint::parse(endpoint);
  Acceptor acc(io);
  if (ep.kind == PeerEndpoint::Kind::tcp) {
    tcp = true;
    bind_tcp(acc, ep);
  } else {
    namespace fs = std::filesystem;
    check_socket_directory(ep.path);
    std::error_code fec;
    const fs::file_status st = fs::symlink_status(ep.path, fec);
    // A socket file left by an earlier run would make bind fail; anything else is not ours.
    if (fs::is_socket(st))
      fs::remove(ep.path, fec);
    else if (fs::exists(st))
      throw std::runtime_error(ep.path + " exists and is not a socket");
    const Proto::endpoint where{asio::local::stream_protocol::endpoint(ep.path)};
    acc.open(where.protocol());
    acc.bind(where);
    created_path = ep.path;
    // Before listen(), so no one connects while the socket is still open to others.
    if (::chmod(ep.path.c_str(), S_IRUSR | S_IWUSR) != 0)
      throw std::runtime_error("cannot make " + ep.path +
                               " private (mode 0600): " + std::strerror(errno));
  }
  acc.listen();
  acceptor.emplace(std::move(acc));
}

void Listener::stop_accepting() {
  if (!acceptor) return;
  ErrorCode ec;
  acceptor->close(ec);
}

void Listener::close() {
  if (acceptor) {
    stop_accepting();
    acceptor.reset();
  }
  if (!created_path.empty()) {
    std::error_code fec;
    if (std::filesystem::is_socket(std::filesystem::symlink_status(created_path, fec)))
      std::filesystem::remove(created_path, fec);
    created_path.clear();
  }
}

}  // namespace jamsim::cosim

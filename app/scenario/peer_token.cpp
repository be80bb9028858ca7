#include "app/scenario/peer_token.hpp"

#include <boost/asio/ip/address.hpp>
#include <cerrno>
#include <cstring>
#include <fstream>
#include <iterator>
#include <stdexcept>

namespace jamsim {

std::string token_problem(const std::string& token) {
  if (token.empty()) return "a token must not be empty";
  if (token.size() > kMaxTokenBytes)
    return "a token is at most " + std::to_string(kMaxTokenBytes) + " bytes; this one has " +
           std::to_string(token.size());
  for (const char ch : token) {
    const auto c = static_cast<unsigned char>(ch);
    if (c <= 0x20 || c >= 0x7f)
      return "a token is printable ASCII without spaces (as from `openssl rand -hex 32`)";
  }
  return "";
}

std::string read_token_file(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in)
    throw std::runtime_error("cannot read the token file " + path + ": " + std::strerror(errno));
  // Read one byte past the longest token with its line end, so a huge file costs nothing.
  std::string text(kMaxTokenBytes + 3, '\0');
  in.read(text.data(), static_cast<std::streamsize>(text.size()));
  if (in.bad()) throw std::runtime_error("cannot read the token file " + path);
  text.resize(static_cast<std::size_t>(in.gcount()));
  if (!text.empty() && text.back() == '\n') {
    text.pop_back();
    if (!text.empty() && text.back() == '\r') text.pop_back();
  }
  if (text.size() > kMaxTokenBytes)
    throw std::runtime_error("the token file " + path + " holds more than " +
                             std::to_string(kMaxTokenBytes) + " bytes (a token is one line)");
  return text;
}

bool same_token(std::string_view expected, std::string_view given) {
  // Every byte of `expected` is visited and folded in, whatever `given` holds; volatile keeps
  // the compiler from ending the loop at the first difference.
  volatile unsigned char diff = expected.size() == given.size() ? 0 : 1;
  for (std::size_t i = 0; i < expected.size(); ++i) {
    const auto g = i < given.size() ? static_cast<unsigned char>(given[i]) : 0;
    diff = static_cast<unsigned char>(diff | (static_cast<unsigned char>(expected[i]) ^ g));
  }
  return diff == 0;
}

bool is_loopback_host(const std::string& host) {
  if (host == "localhost") return true;
  boost::system::error_code ec;
  const boost::asio::ip::address addr = boost::asio::ip::make_address(host, ec);
  if (ec) return false;
  if (addr.is_v6() && addr.to_v6().is_v4_mapped())
    return boost::asio::ip::make_address_v4(boost::asio::ip::v4_mapped, addr.to_v6()).is_loopback();
  return addr.is_loopback();
}

}  // namespace jamsim

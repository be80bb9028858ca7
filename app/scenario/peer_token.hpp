// The tokens that admit a co-simulation peer (docs/protocol.md, "Tokens"): what a token may be,
// where it is read from, how a hello's token is compared, and which endpoints need one. A token
// is a secret: no message of these functions ever quotes it.
#pragma once

#include <cstddef>
#include <string>
#include <string_view>

namespace jamsim {

inline constexpr std::size_t kMaxTokenBytes = 1024;

// Empty when `token` may be a token (1..kMaxTokenBytes bytes of printable ASCII without spaces),
// else why not, without quoting it.
std::string token_problem(const std::string& token);

// Reads the token of a `token: {file: PATH}` key: the file's bytes without one trailing "\n" or
// "\r\n". Throws std::runtime_error (naming the path, never the contents) when the file cannot
// be read or is longer than a token may be.
std::string read_token_file(const std::string& path);

// Whether `given` equals `expected`, in a time that depends on the length of `expected` only,
// so that timing a wrong guess tells nothing about how much of it was right.
bool same_token(std::string_view expected, std::string_view given);

// True for "localhost" and loopback IP addresses (127.0.0.0/8, ::1, ::ffff:127.0.0.0/104);
// false for every other host, including one that is not an IP address.
bool is_loopback_host(const std::string& host);

}  // namespace jamsim

// The co-simulation's hello (app/cosim/hello.hpp, parse_hello): a peer may send any first line; it
// is admitted as one of the endpoint's waiting peers, or refused with a message. The first byte
// picks the endpoint's seats: one or two peers, with or without a token, some already joined or
// failed. Oracle: an admitted hello names a waiting seat and sent its token if it has one; a
// refusal blames a waiting seat or no one; a message is printable ASCII of bounded length and
// never holds the scenario's token. The token has a backslash before a letter, which no text
// quoted by printable() can hold (it writes a backslash as two, or as \xNN), so a token in a
// message is a leak even when the peer sent the token itself.
#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "app/cosim/hello.hpp"

namespace {

using jamsim::cosim::HelloSeat;
using State = HelloSeat::State;

const std::string kToken = "fuzz\\token-7f3a";
const char* const kRoles[] = {"attacker", "defender", "swarm"};

std::vector<HelloSeat> seats_of(std::uint8_t pick) {
  std::vector<HelloSeat> seats;
  const int count = 1 + (pick & 1);
  for (int i = 0; i < count; ++i) {
    const unsigned bits = static_cast<unsigned>(pick >> (1 + 3 * i)) & 7u;
    HelloSeat s;
    s.role = kRoles[(static_cast<unsigned>(i) + (bits & 1u)) % 3];
    if (i == 1 && s.role == seats[0].role) s.role = kRoles[2];
    if ((bits & 2u) != 0) s.token = kToken;
    s.state = (bits & 4u) == 0 ? State::waiting : (i == 0 ? State::joined : State::failed);
    seats.push_back(s);
  }
  return seats;
}

// The token the line sends; the line is JSON, or it would not have been admitted.
std::string token_sent(const std::string& line) {
  const auto j = nlohmann::ordered_json::parse(line);
  const auto token = j.find("token");
  return token == j.end() ? std::string() : token->get<std::string>();
}

bool printable_ascii(const std::string& text) {
  for (const char c : text)
    if (c < 0x20 || c > 0x7e) return false;
  return true;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size < 1 || size > 64 * 1024) return -1;
  const std::vector<HelloSeat> seats = seats_of(data[0]);
  const std::string line(reinterpret_cast<const char*>(data + 1), size - 1);
  const jamsim::cosim::HelloOutcome out = jamsim::cosim::parse_hello(line, "unix:/fuzz", seats);
  if (const auto* h = std::get_if<jamsim::cosim::Hello>(&out)) {
    if (h->seat >= seats.size() || seats[h->seat].state != State::waiting) __builtin_trap();
    if (token_sent(line) != seats[h->seat].token) __builtin_trap();
    if (h->protocol < 1 || h->protocol > 2 || h->name.size() > 103 || !printable_ascii(h->name))
      __builtin_trap();
    return 0;
  }
  const auto& no = std::get<jamsim::cosim::HelloRefusal>(out);
  if (no.blamed && (*no.blamed >= seats.size() || seats[*no.blamed].state != State::waiting))
    __builtin_trap();
  if (no.message.empty() || no.message.size() > 1024 || !printable_ascii(no.message))
    __builtin_trap();
  if (no.message.find(kToken) != std::string::npos) __builtin_trap();
  return 0;
}

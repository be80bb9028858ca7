#include "app/cosim/hello.hpp"

#include <cstdint>
#include <nlohmann/json.hpp>

#include "app/scenario/peer_token.hpp"
#include "players/strategies/external_strategy.hpp"
#include "players/strategies/peer_channel.hpp"

namespace jamsim::cosim {
namespace {

using Json = nlohmann::ordered_json;
using State = HelloSeat::State;

// The waiting seat a hello's role names, or the refusal when it names none. A seat that has
// joined or failed is not blamed (the connection cannot be it); otherwise the endpoint's only
// waiting peer is, since at such an endpoint a wrong role can only be that peer's mistake.
std::variant<std::size_t, HelloRefusal> claimed(const std::string& said,
                                                const std::string& endpoint,
                                                std::span<const HelloSeat> seats) {
  std::optional<std::size_t> named;
  const HelloSeat* done = nullptr;
  for (std::size_t i = 0; i < seats.size(); ++i)
    if (seats[i].role == said) {
      if (seats[i].state != State::waiting)
        done = &seats[i];
      else
        named = i;
    }
  if (named) return *named;
  if (done != nullptr)
    return HelloRefusal{"hello.role: the " + printable(said, 20) + " peer has already " +
                            (done->state == State::joined ? "joined" : "failed to join"),
                        std::nullopt};
  std::string roles;
  for (const HelloSeat& s : seats)
    if (s.state == State::waiting) roles += (roles.empty() ? "" : " or ") + s.role;
  return HelloRefusal{"hello.role: expected " + (roles.empty() ? std::string("no one") : roles) +
                          " at " + endpoint + ", got \"" + printable(said, 40) + "\"",
                      only_waiting(seats)};
}

std::string unknown_key(const Json& j) {
  for (const auto& item : j.items())
    if (item.key() != "type" && item.key() != "protocol" && item.key() != "role" &&
        item.key() != "name" && item.key() != "token")
      return "hello." + printable(item.key(), 40) +
             ": unknown key (expected one of: type, protocol, role, name, token)";
  return "";
}

// Why a well-formed hello from `who` cannot be admitted (empty: it can), and its version.
std::string admission_problem(const Json& j, const HelloSeat& who, int& version) {
  const auto protocol = j.find("protocol");
  if (protocol == j.end())
    return "hello.protocol: required key is missing (jamsim speaks protocol " +
           std::to_string(kProtocolVersion) + ")";
  if (!protocol->is_number_integer() || protocol->get<std::int64_t>() < kOldestProtocolVersion ||
      protocol->get<std::int64_t>() > kProtocolVersion)
    return "hello.protocol: jamsim speaks protocols " + std::to_string(kOldestProtocolVersion) +
           " to " + std::to_string(kProtocolVersion) + ", the peer asked for " +
           printable(protocol->dump(), 40);
  version = protocol->get<int>();
  const auto token = j.find("token");
  if (token != j.end() && version < 2)
    return "hello.token: unknown key in protocol 1 (a token needs protocol 2)";
  if (token != j.end() && !token->is_string()) return "hello.token: expected a string";
  if (who.token.empty())
    return token == j.end() ? ""
                            : "hello.token: this peer has no token in the scenario (a peer "
                              "sending one would believe itself protected when it is not)";
  if (token == j.end())
    return "hello.token: required: this endpoint admits the " + who.role +
           " peer with a token only" +
           (version < 2 ? " (the peer speaks protocol 1, which has none)" : "");
  // Never quoted: a near miss of a secret is a secret too.
  if (!same_token(who.token, token->get_ref<const std::string&>()))
    return "hello.token: wrong token";
  return "";
}

// The checks after the peer is known (or known to be unknown): in the order of parse_hello().
HelloOutcome judge(const Json& j, bool has_role, std::optional<std::size_t> who,
                   std::span<const HelloSeat> seats) {
  const auto type = j.find("type");
  if (type != j.end() && *type == "error") {
    const auto msg = j.find("message");
    return HelloRefusal{
        "reported an error instead of a hello: " + (msg != j.end() && msg->is_string()
                                                        ? printable(msg->get<std::string>(), 300)
                                                        : std::string("(no message)")),
        who};
  }
  if (type == j.end() || *type != "hello")
    return HelloRefusal{"hello.type: expected \"hello\" (the first message)", who};
  if (std::string why = unknown_key(j); !why.empty()) return HelloRefusal{std::move(why), who};
  if (!has_role || !who)
    return HelloRefusal{"hello.role: required: attacker, defender or swarm", who};
  Hello hello;
  hello.seat = *who;
  hello.protocol = kProtocolVersion;
  if (std::string why = admission_problem(j, seats[*who], hello.protocol); !why.empty())
    return HelloRefusal{std::move(why), who};
  if (const auto nm = j.find("name"); nm != j.end()) {
    if (!nm->is_string()) return HelloRefusal{"hello.name: expected a string", who};
    hello.name = printable(nm->get<std::string>(), 100);
  }
  return hello;
}

}  // namespace

std::optional<std::size_t> only_waiting(std::span<const HelloSeat> seats) {
  std::optional<std::size_t> found;
  for (std::size_t i = 0; i < seats.size(); ++i) {
    if (seats[i].state != State::waiting) continue;
    if (found) return std::nullopt;
    found = i;
  }
  return found;
}

HelloOutcome parse_hello(const std::string& line, const std::string& endpoint,
                         std::span<const HelloSeat> seats) {
  Json j;
  try {
    j = Json::parse(line);
  } catch (const Json::parse_error& err) {
    // Neither the line nor the parser's message (which quotes what it last read) is shown: a
    // hello may hold a token.
    return HelloRefusal{"hello: malformed JSON at byte " + std::to_string(err.byte) +
                            " (the line is not quoted: it may hold a token)",
                        only_waiting(seats)};
  } catch (const Json::out_of_range&) {
    // A number too large for a double (1e400): the parser throws this instead of a parse_error.
    return HelloRefusal{
        "hello: a number out of range (the line is not quoted: it may hold a token)",
        only_waiting(seats)};
  }
  if (!j.is_object()) return HelloRefusal{"hello: expected a JSON object", only_waiting(seats)};
  // Who it says it is first, so that any later fault is blamed on the right peer.
  std::optional<std::size_t> who = only_waiting(seats);
  const auto role = j.find("role");
  const bool has_role = role != j.end() && role->is_string();
  if (has_role) {
    std::variant<std::size_t, HelloRefusal> named =
        claimed(role->get<std::string>(), endpoint, seats);
    if (auto* refused = std::get_if<HelloRefusal>(&named)) return std::move(*refused);
    who = std::get<std::size_t>(named);
  }
  return judge(j, has_role, who, seats);
}

}  // namespace jamsim::cosim

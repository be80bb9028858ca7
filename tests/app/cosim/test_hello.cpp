// The join's hello without sockets (app/cosim/hello.hpp): every refusal with its exact message and
// the peer it blames, every admission with what it records, and the order of the checks.
// tests/app/cosim/test_cosim.cpp covers the same hellos end to end, from a real peer process.
#include "app/cosim/hello.hpp"

#include <gtest/gtest.h>

#include <string>
#include <vector>

namespace jamsim::cosim {
namespace {

using State = HelloSeat::State;

const std::string kEndpoint = "unix:/tmp/a.sock";
const std::string kToken = "s3cret-Token_42";

std::vector<HelloSeat> attacker_alone(const std::string& token = "") {
  return {HelloSeat{"attacker", token, State::waiting}};
}

std::vector<HelloSeat> attacker_and_defender() {
  return {HelloSeat{"attacker", "", State::waiting}, HelloSeat{"defender", "", State::waiting}};
}

HelloRefusal refused(const std::string& line, const std::vector<HelloSeat>& seats) {
  HelloOutcome out = parse_hello(line, kEndpoint, seats);
  if (auto* no = std::get_if<HelloRefusal>(&out)) return *no;
  ADD_FAILURE() << "admitted: " << line;
  return {};
}

Hello admitted(const std::string& line, const std::vector<HelloSeat>& seats) {
  HelloOutcome out = parse_hello(line, kEndpoint, seats);
  if (auto* yes = std::get_if<Hello>(&out)) return *yes;
  ADD_FAILURE() << "refused: " << std::get<HelloRefusal>(out).message;
  return {};
}

void expect_refusal(const std::string& line, const std::vector<HelloSeat>& seats,
                    const std::string& message, std::optional<std::size_t> blamed) {
  const HelloRefusal no = refused(line, seats);
  EXPECT_EQ(no.message, message) << line;
  EXPECT_EQ(no.blamed, blamed) << line;
}

TEST(Hello, VersionTwoWithTheRightTokenIsAdmittedWithItsName) {
  const Hello h = admitted(
      R"({"type":"hello","protocol":2,"role":"attacker","name":"greedy","token":"s3cret-Token_42"})",
      attacker_alone(kToken));
  EXPECT_EQ(h.seat, 0u);
  EXPECT_EQ(h.name, "greedy");
  EXPECT_EQ(h.protocol, 2);
}

TEST(Hello, VersionOneWithoutATokenIsAdmittedWhereNoneIsNeeded) {
  const Hello h =
      admitted(R"({"type":"hello","protocol":1,"role":"defender"})", attacker_and_defender());
  EXPECT_EQ(h.seat, 1u);
  EXPECT_EQ(h.name, "");
  EXPECT_EQ(h.protocol, 1);
}

TEST(Hello, NameIsQuotedPrintablyAndClipped) {
  const Hello h = admitted(R"({"type":"hello","protocol":2,"role":"attacker","name":"a\u0001)" +
                               std::string(200, 'x') + R"("})",
                           attacker_alone());
  // 100 bytes kept, then the clip mark (docs/protocol.md: "at most 100 characters kept").
  EXPECT_EQ(h.name, "a\\x01" + std::string(95, 'x') + "...");
}

TEST(Hello, MalformedJsonIsReportedByItsByteWithoutQuotingTheLine) {
  expect_refusal(R"({"type":"hello","token":"s3cret-Token_42)", attacker_alone(kToken),
                 "hello: malformed JSON at byte 41 (the line is not quoted: it may hold a token)",
                 0);
}

TEST(Hello, MalformedJsonWhereSeveralWaitBlamesNoOne) {
  expect_refusal("{oops", attacker_and_defender(),
                 "hello: malformed JSON at byte 2 (the line is not quoted: it may hold a token)",
                 std::nullopt);
}

TEST(Hello, NumberOutOfRangeIsARefusalNotAnException) {
  // Found by fuzz_hello: nlohmann's parser throws out_of_range, not parse_error, on 1e400.
  expect_refusal("1e400", attacker_alone(),
                 "hello: a number out of range (the line is not quoted: it may hold a token)", 0);
  expect_refusal(R"({"type":"hello","protocol":1e400,"role":"attacker"})", attacker_and_defender(),
                 "hello: a number out of range (the line is not quoted: it may hold a token)",
                 std::nullopt);
}

TEST(Hello, NonObjectIsRefused) {
  expect_refusal("[1, 2]", attacker_alone(), "hello: expected a JSON object", 0);
  expect_refusal("\"hello\"", attacker_and_defender(), "hello: expected a JSON object",
                 std::nullopt);
}

TEST(Hello, WrongRoleAtAOnePeerEndpointFailsThatPeer) {
  expect_refusal(R"({"type":"hello","protocol":2,"role":"defender"})", attacker_alone(),
                 "hello.role: expected attacker at unix:/tmp/a.sock, got \"defender\"", 0);
}

TEST(Hello, WrongRoleWhereSeveralWaitIsTurnedAwayWithoutBlame) {
  expect_refusal(R"({"type":"hello","protocol":2,"role":"swarm"})", attacker_and_defender(),
                 "hello.role: expected attacker or defender at unix:/tmp/a.sock, got \"swarm\"",
                 std::nullopt);
}

TEST(Hello, RoleIsQuotedPrintably) {
  expect_refusal(R"({"type":"hello","role":"\u00ff"})", attacker_alone(),
                 "hello.role: expected attacker at unix:/tmp/a.sock, got \"\\xc3\\xbf\"", 0);
}

TEST(Hello, SecondHelloForAJoinedOrFailedPeerIsTurnedAwayWithoutBlame) {
  std::vector<HelloSeat> seats = attacker_and_defender();
  seats[0].state = State::joined;
  expect_refusal(R"({"type":"hello","protocol":2,"role":"attacker"})", seats,
                 "hello.role: the attacker peer has already joined", std::nullopt);
  seats[0].state = State::failed;
  expect_refusal(R"({"type":"hello","protocol":2,"role":"attacker"})", seats,
                 "hello.role: the attacker peer has already failed to join", std::nullopt);
}

TEST(Hello, NoWaitingPeerLeftIsSaid) {
  std::vector<HelloSeat> seats = attacker_alone();
  seats[0].state = State::joined;
  expect_refusal(R"({"type":"hello","protocol":2,"role":"swarm"})", seats,
                 "hello.role: expected no one at unix:/tmp/a.sock, got \"swarm\"", std::nullopt);
}

TEST(Hello, AnErrorInsteadOfAHelloIsReportedWithItsMessage) {
  expect_refusal(R"({"type":"error","message":"no GPU"})", attacker_alone(),
                 "reported an error instead of a hello: no GPU", 0);
  expect_refusal(R"({"type":"error"})", attacker_alone(),
                 "reported an error instead of a hello: (no message)", 0);
}

TEST(Hello, AnotherTypeIsRefused) {
  expect_refusal(R"({"type":"plan","protocol":2,"role":"attacker"})", attacker_alone(),
                 "hello.type: expected \"hello\" (the first message)", 0);
  expect_refusal(R"({"protocol":2,"role":"attacker"})", attacker_alone(),
                 "hello.type: expected \"hello\" (the first message)", 0);
}

TEST(Hello, UnknownKeyIsNamed) {
  expect_refusal(
      R"({"type":"hello","protocol":2,"role":"attacker","colour":"red"})", attacker_alone(),
      "hello.colour: unknown key (expected one of: type, protocol, role, name, token)", 0);
}

TEST(Hello, MissingRoleIsRequired) {
  expect_refusal(R"({"type":"hello","protocol":2})", attacker_alone(),
                 "hello.role: required: attacker, defender or swarm", 0);
  expect_refusal(R"({"type":"hello","protocol":2,"role":7})", attacker_and_defender(),
                 "hello.role: required: attacker, defender or swarm", std::nullopt);
}

TEST(Hello, MissingProtocolIsRequired) {
  expect_refusal(R"({"type":"hello","role":"attacker"})", attacker_alone(),
                 "hello.protocol: required key is missing (jamsim speaks protocol 2)", 0);
}

TEST(Hello, ProtocolOutsideTheServedVersionsIsRefused) {
  for (const std::string v : {"3", "0", "1.0", "\"2\"", "-1"})
    expect_refusal(R"({"type":"hello","protocol":)" + v + R"(,"role":"attacker"})",
                   attacker_alone(),
                   "hello.protocol: jamsim speaks protocols 1 to 2, the peer asked for " + v, 0);
}

TEST(Hello, TokenInProtocolOneIsRefused) {
  expect_refusal(R"({"type":"hello","protocol":1,"role":"attacker","token":"s3cret-Token_42"})",
                 attacker_alone(kToken),
                 "hello.token: unknown key in protocol 1 (a token needs protocol 2)", 0);
}

TEST(Hello, TokenMustBeAString) {
  expect_refusal(R"({"type":"hello","protocol":2,"role":"attacker","token":42})",
                 attacker_alone(kToken), "hello.token: expected a string", 0);
}

TEST(Hello, TokenWhereTheScenarioGivesNoneIsRefused) {
  expect_refusal(R"({"type":"hello","protocol":2,"role":"attacker","token":"x"})", attacker_alone(),
                 "hello.token: this peer has no token in the scenario (a peer sending one would "
                 "believe itself protected when it is not)",
                 0);
}

TEST(Hello, MissingTokenIsRequiredWhereTheScenarioGivesOne) {
  expect_refusal(R"({"type":"hello","protocol":2,"role":"attacker"})", attacker_alone(kToken),
                 "hello.token: required: this endpoint admits the attacker peer with a token only",
                 0);
  expect_refusal(R"({"type":"hello","protocol":1,"role":"attacker"})", attacker_alone(kToken),
                 "hello.token: required: this endpoint admits the attacker peer with a token only "
                 "(the peer speaks protocol 1, which has none)",
                 0);
}

TEST(Hello, WrongTokenIsRefusedWithoutQuotingEitherToken) {
  for (const std::string guess : {"s3cret-Token_41", "s3cret-Token_42x", "", "s"}) {
    const HelloRefusal no =
        refused(R"({"type":"hello","protocol":2,"role":"attacker","token":")" + guess + R"("})",
                attacker_alone(kToken));
    EXPECT_EQ(no.message, "hello.token: wrong token");
    EXPECT_EQ(no.blamed, 0u);
  }
}

TEST(Hello, NameMustBeAString) {
  expect_refusal(R"({"type":"hello","protocol":2,"role":"attacker","name":["x"]})",
                 attacker_alone(), "hello.name: expected a string", 0);
}

TEST(Hello, RoleIsJudgedBeforeEverythingElse) {
  // A wrong role with a wrong type and an unknown key: the role decides who is blamed and why.
  expect_refusal(R"({"type":"plan","colour":1,"role":"swarm"})", attacker_and_defender(),
                 "hello.role: expected attacker or defender at unix:/tmp/a.sock, got \"swarm\"",
                 std::nullopt);
}

TEST(Hello, TheFirstFaultInCheckOrderIsReported) {
  // An unknown key comes before the version, the version before the token, the token before the
  // name.
  expect_refusal(R"({"type":"hello","protocol":9,"role":"attacker","x":1})", attacker_alone(),
                 "hello.x: unknown key (expected one of: type, protocol, role, name, token)", 0);
  expect_refusal(R"({"type":"hello","protocol":9,"role":"attacker","token":5})",
                 attacker_alone(kToken),
                 "hello.protocol: jamsim speaks protocols 1 to 2, the peer asked for 9", 0);
  expect_refusal(R"({"type":"hello","protocol":2,"role":"attacker","token":"no","name":1})",
                 attacker_alone(kToken), "hello.token: wrong token", 0);
}

TEST(Hello, OnlyWaitingNamesTheEndpointsSingleWaitingPeer) {
  std::vector<HelloSeat> seats = attacker_and_defender();
  EXPECT_EQ(only_waiting(seats), std::nullopt);
  seats[0].state = State::joined;
  EXPECT_EQ(only_waiting(seats), 1u);
  seats[1].state = State::failed;
  EXPECT_EQ(only_waiting(seats), std::nullopt);
}

}  // namespace
}  // namespace jamsim::cosim

// Co-simulation with real second processes (tests/peers/peer.py, examples/*.py) over Unix sockets
// and loopback TCP: an external player that plays a script gives the scripted run's trace, an
// external swarm that runs consensus gives the built-in swarm's, and every kind of misbehaving
// peer ends the run as its policy says, within its timeouts, with the trace closed and intact up
// to the failure. The protocol's validation is also tested without processes.
#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <netinet/in.h>
#include <signal.h>
#include <spawn.h>
#include <sys/socket.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include "app/cli/commands.hpp"
#include "app/cosim/external_swarm.hpp"
#include "app/cosim/peer_link.hpp"
#include "app/errors/input_error.hpp"
#include "app/run/simulation.hpp"
#include "app/scenario/peer_token.hpp"
#include "app/scenario/scenario.hpp"
#include "app/trace/line_writer.hpp"
#include "players/strategies/external_strategy.hpp"

extern char** environ;

namespace jamsim {
namespace {

namespace fs = std::filesystem;
using Json = nlohmann::json;
using ::testing::HasSubstr;

const fs::path kRoot = JAMSIM_SOURCE_DIR;
const char* const kPython = "/usr/bin/python3";

// A peer process, killed if it is still running when the test ends.
class PeerProcess {
 public:
  explicit PeerProcess(const std::vector<std::string>& args) {
    std::vector<std::string> all{kPython};
    all.insert(all.end(), args.begin(), args.end());
    std::vector<char*> argv;
    for (std::string& a : all) argv.push_back(a.data());
    argv.push_back(nullptr);
    if (posix_spawn(&pid_, kPython, nullptr, nullptr, argv.data(), environ) != 0) pid_ = -1;
  }
  PeerProcess(const PeerProcess&) = delete;
  PeerProcess& operator=(const PeerProcess&) = delete;
  ~PeerProcess() {
    if (pid_ > 0 && !reaped_) {
      kill(pid_, SIGKILL);
      waitpid(pid_, nullptr, 0);
    }
  }
  bool started() const { return pid_ > 0; }
  // Its exit status, or -1 when it is still running after `seconds` (then it is killed).
  int wait(double seconds) {
    const auto until = std::chrono::steady_clock::now() + std::chrono::duration<double>(seconds);
    while (std::chrono::steady_clock::now() < until) {
      int status = 0;
      if (waitpid(pid_, &status, WNOHANG) == pid_) {
        reaped_ = true;
        return WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
      }
      std::this_thread::sleep_for(std::chrono::milliseconds(10));
    }
    return -1;
  }

 private:
  pid_t pid_ = -1;
  bool reaped_ = false;
};

PeerProcess test_peer(const std::string& endpoint, const std::string& role,
                      const std::string& behaviour, std::vector<std::string> extra = {}) {
  std::vector<std::string> args{(kRoot / "tests" / "peers" / "peer.py").string(), endpoint, role,
                                behaviour};
  args.insert(args.end(), extra.begin(), extra.end());
  return PeerProcess(args);
}

class TempDir {
 public:
  TempDir() {
    std::string tmpl = "/tmp/jamsim-cosim-XXXXXX";
    if (mkdtemp(tmpl.data()) != nullptr) path_ = tmpl;
  }
  ~TempDir() {
    std::error_code ec;
    fs::remove_all(path_, ec);
  }
  std::string unix_endpoint(const std::string& name) const {
    return "unix:" + (path_ / name).string();
  }
  const fs::path& path() const { return path_; }

 private:
  fs::path path_;
};

// A port nobody listens on right now: the OS picks it, the test frees it for jamsim.
int free_tcp_port() {
  const int fd = socket(AF_INET, SOCK_STREAM, 0);
  sockaddr_in addr{};
  addr.sin_family = AF_INET;
  addr.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
  addr.sin_port = 0;
  socklen_t len = sizeof addr;
  if (bind(fd, reinterpret_cast<sockaddr*>(&addr), sizeof addr) != 0 ||
      getsockname(fd, reinterpret_cast<sockaddr*>(&addr), &len) != 0) {
    close(fd);
    return 0;
  }
  close(fd);
  return ntohs(addr.sin_port);
}

struct Outcome {
  std::vector<std::string> lines;
  std::vector<Json> events;
  std::string error;  // what run_simulation threw
  double seconds = 0;

  std::vector<Json> of(const std::string& type) const {
    std::vector<Json> out;
    for (const Json& e : events)
      if (e["type"] == type) out.push_back(e);
    return out;
  }
  std::vector<Json> decisions(const std::string& player) const {
    std::vector<Json> out;
    for (const Json& e : of("decision"))
      if (e["player"] == player) out.push_back(e);
    return out;
  }
  Json summary() const {
    const auto s = of("summary");
    return s.empty() ? Json{} : s.back();
  }
};

Outcome run_text(const std::string& yaml) {
  const Scenario s = parse_scenario(yaml, "cosim.yaml");
  MemoryLineWriter trace;
  RunOptions options;
  options.command = "jamsim run cosim.yaml";
  Outcome out;
  const auto start = std::chrono::steady_clock::now();
  try {
    (void)run_simulation(s, options, &trace, nullptr);
  } catch (const std::exception& e) {
    out.error = e.what();
  }
  out.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  out.lines = trace.lines;
  for (const std::string& line : trace.lines) out.events.push_back(Json::parse(line));
  return out;
}

// The trace without what must differ between a co-simulated and an in-process run: the header
// (scenario text, strategy names), the peer events and the decisions' strategy names.
std::vector<Json> comparable(const Outcome& run) {
  std::vector<Json> out;
  for (Json e : run.events) {
    if (e["type"] == "header" || e["type"] == "peer") continue;
    if (e["type"] == "decision") e["strategy"] = "-";
    out.push_back(e);
  }
  return out;
}

std::vector<Json> steps_before(const Outcome& run, Step k) {
  std::vector<Json> out;
  for (const Json& e : run.of("step"))
    if (e["k"].get<Step>() < k) out.push_back(e);
  return out;
}

// ----- the scenario: scripted-waste's players on a path of three agents

const std::string kTop = R"(name: cosim
steps: 12
)";

std::string network(const std::string& extra = "") {
  return "network:\n  agents: 3\n  edges: [[0, 1], [1, 2]]\n  weights: 0.25\n  x0: [1, 2, 4]\n" +
         extra;
}

const std::string kAttackerGame = R"(  energy: {kappa: 2, rho: 1}
  cost: {normal: 1, strong: 2}
  horizon: 3
  period: 2
)";
const std::string kDefenderGame = R"(  energy: {kappa: 1, rho: 0.5}
  cost: {recover: 1}
  horizon: 2
  period: 2
)";
const std::string kScriptedAttacker =
    "attacker:\n  strategy: scripted\n" + kAttackerGame + R"(  script:
    - {k: 0, normal: [1]}
    - {k: 2, normal: [1]}
    - {k: 3, strong: [1]}
    - {k: 6, normal: [1]}
)";
const std::string kScriptedDefender =
    "defender:\n  strategy: scripted\n" + kDefenderGame + R"(  script:
    - {k: 2, recover: [1]}
    - {k: 3, recover: [1]}
    - {k: 6, recover: [0]}
)";
const std::string kAttackerScript =
    R"({"0": {"normal": [1]}, "2": {"normal": [1]}, "3": {"strong": [1]}, "6": {"normal": [1]}})";
const std::string kDefenderScript =
    R"({"2": {"recover": [1]}, "3": {"recover": [1]}, "6": {"recover": [0]}})";

std::string external(const std::string& role, const std::string& endpoint,
                     const std::string& policy = "", double reply_timeout = 2,
                     double join_timeout = 5) {
  return role + ":\n  strategy: external\n  endpoint: \"" + endpoint +
         "\"\n  join_timeout: " + std::to_string(join_timeout) +
         "\n  reply_timeout: " + std::to_string(reply_timeout) + "\n" + policy +
         (role == "attacker" ? kAttackerGame : kDefenderGame);
}

std::string external_swarm(const std::string& endpoint, double reply_timeout = 2) {
  return "  dynamics: external\n  endpoint: \"" + endpoint +
         "\"\n  join_timeout: 5\n  reply_timeout: " + std::to_string(reply_timeout) + "\n";
}

const Outcome& reference() {
  static const Outcome run = run_text(kTop + network() + kScriptedAttacker + kScriptedDefender);
  return run;
}

// Runs with real peer processes need the Python the peers are written for.
class Cosim : public ::testing::Test {
 protected:
  void SetUp() override {
    if (!fs::exists(kPython)) GTEST_SKIP() << kPython << " is missing: the peers cannot run";
  }
};

// ----- full runs that must match the in-process run

TEST_F(Cosim, ExternalAttackerOverUnixSocketGivesTheScriptedTrace) {
  TempDir dir;
  const std::string ep = dir.unix_endpoint("attacker.sock");
  PeerProcess peer = test_peer(ep, "attacker", "script", {"--script", kAttackerScript});
  ASSERT_TRUE(peer.started());
  const Outcome run = run_text(kTop + network() + external("attacker", ep) + kScriptedDefender);
  ASSERT_EQ(run.error, "");
  EXPECT_EQ(comparable(run), comparable(reference()));
  EXPECT_EQ(peer.wait(5), 0) << "the peer exits 0 after jamsim's bye";
  const auto peers = run.of("peer");
  ASSERT_EQ(peers.size(), 1u);
  EXPECT_EQ(peers[0]["event"], "joined");
  EXPECT_EQ(peers[0]["peer"], "attacker");
  EXPECT_EQ(peers[0]["name"], "test-script");
  for (const Json& d : run.decisions("attacker")) EXPECT_EQ(d["strategy"], "external");
  EXPECT_FALSE(fs::exists(dir.path() / "attacker.sock")) << "the socket file is removed";
}

TEST_F(Cosim, AttackerDefenderAndSwarmOnOneTcpEndpointGiveTheInProcessTrace) {
  const int port = free_tcp_port();
  ASSERT_GT(port, 0);
  const std::string ep = "tcp://127.0.0.1:" + std::to_string(port);
  PeerProcess attacker = test_peer(ep, "attacker", "script", {"--script", kAttackerScript});
  PeerProcess defender = test_peer(ep, "defender", "script", {"--script", kDefenderScript});
  PeerProcess swarm = test_peer(ep, "swarm", "script");
  const Outcome run = run_text(kTop + network(external_swarm(ep)) + external("attacker", ep) +
                               external("defender", ep));
  ASSERT_EQ(run.error, "");
  EXPECT_EQ(comparable(run), comparable(reference()));
  EXPECT_EQ(run.of("peer").size(), 3u);
  EXPECT_EQ(attacker.wait(5), 0);
  EXPECT_EQ(defender.wait(5), 0);
  EXPECT_EQ(swarm.wait(5), 0);
}

TEST_F(Cosim, AMuteConnectionDoesNotHoldUpTheJoin) {
  TempDir dir;
  const std::string ep = dir.unix_endpoint("a.sock");
  // The real peer connects only once the mute one has: a fixed pause lost that race on a loaded
  // machine, and the mute peer then found no listener and outlived the test's wait.
  const std::string ready = (dir.path() / "mute.ready").string();
  PeerProcess mute = test_peer(ep, "attacker", "no-hello", {"--ready", ready});
  PeerProcess peer =
      test_peer(ep, "attacker", "script", {"--script", kAttackerScript, "--after", ready});
  const Outcome run =
      run_text(kTop + network() + external("attacker", ep, "", 2, 3) + kScriptedDefender);
  ASSERT_EQ(run.error, "");
  EXPECT_EQ(comparable(run), comparable(reference()));
  EXPECT_LT(run.seconds, 10.0) << "the join ends when the real peer joins, not at the join timeout";
  EXPECT_EQ(mute.wait(5), 4) << "the mute connection is closed";
}

TEST_F(Cosim, NodeModeExternalAttackerGivesTheScriptedTrace) {
  const std::string net = R"(name: nodes
steps: 8
network:
  agents: [a, b, c, d]
  edges: [[a, b], [b, c], [c, d], [b, d]]
  weights: 0.2
  x0: [0, 2, 5, 9]
defender:
  strategy: scripted
  energy: {kappa: 1, rho: 1}
  cost: {recover: 1}
  script:
    - {k: 1, recover: [2]}
    - {k: 4, recover: [1, 2]}
)";
  const std::string game =
      "  mode: node\n  energy: {kappa: 4, rho: 1}\n  cost: {normal: 1, strong: 2}\n";
  const Outcome scripted = run_text(net + "attacker:\n  strategy: scripted\n" + game + R"(  script:
    - {k: 0, strong: [b]}
    - {k: 1, normal: [d]}
    - {k: 2, normal: [b], strong: [d]}
    - {k: 4, normal: [c]}
)");
  ASSERT_EQ(scripted.error, "");
  TempDir dir;
  const std::string ep = dir.unix_endpoint("a.sock");
  PeerProcess peer = test_peer(
      ep, "attacker", "script",
      {"--script",
       R"({"0": {"strong_nodes": [1]}, "1": {"normal_nodes": [3]}, "2": {"normal_nodes": [1], "strong_nodes": [3]}, "4": {"normal_nodes": [2]}})"});
  const Outcome run = run_text(net + "attacker:\n  strategy: external\n  endpoint: \"" + ep +
                               "\"\n  reply_timeout: 2\n" + game);
  ASSERT_EQ(run.error, "");
  EXPECT_EQ(comparable(run), comparable(scripted));
}

// ----- misbehaving peers, policy abort: the run ends with an error event and the summary

void expect_aborted(const Outcome& run, const std::string& message_part) {
  EXPECT_THAT(run.error, HasSubstr(message_part));
  const auto errors = run.of("error");
  ASSERT_EQ(errors.size(), 1u);
  EXPECT_EQ(errors[0]["message"], run.error);
  ASSERT_FALSE(run.events.empty());
  EXPECT_EQ(run.events.front()["type"], "header");
  EXPECT_EQ(run.events.back()["type"], "summary");
  EXPECT_EQ(run.summary()["complete"], false);
  EXPECT_EQ(run.events[run.events.size() - 2]["type"], "error")
      << "the error comes just before the summary";
}

TEST_F(Cosim, WrongProtocolVersionAbortsAtTheJoin) {
  TempDir dir;
  const std::string ep = dir.unix_endpoint("a.sock");
  PeerProcess peer = test_peer(ep, "attacker", "script", {"--protocol", "3"});
  const Outcome run = run_text(kTop + network() + external("attacker", ep) + kScriptedDefender);
  expect_aborted(
      run, "attacker peer: hello.protocol: jamsim speaks protocols 1 to 2, the peer asked for 3");
  EXPECT_EQ(run.events.size(), 3u) << "header, error, summary";
  EXPECT_EQ(run.summary()["steps"], 0);
  EXPECT_EQ(peer.wait(5), 3) << "the peer got an error line";
}

TEST_F(Cosim, PeerThatNeverJoinsAbortsAfterTheJoinTimeout) {
  TempDir dir;
  const std::string ep = dir.unix_endpoint("nobody.sock");
  const Outcome run =
      run_text(kTop + network() + external("attacker", ep, "", 2, 0.5) + kScriptedDefender);
  expect_aborted(run, "attacker peer: did not join within 0.5 s (join_timeout)");
  EXPECT_LT(run.seconds, 5.0);
  EXPECT_GE(run.seconds, 0.45);
}

// Through the command: the run started (its trace is kept, closed by the error and the summary)
// and failed, which is neither bad input (2, nothing written) nor an internal error (1).
TEST(CosimExitStatus, AbortedRunHasItsOwnExitStatus) {
  TempDir dir;
  const std::string ep = dir.unix_endpoint("nobody.sock");
  RunCommand cmd;
  cmd.scenario = (dir.path() / "cosim.yaml").string();
  cmd.trace = (dir.path() / "cosim.jsonl").string();
  std::ofstream(cmd.scenario) << kTop + network() + external("attacker", ep, "", 2, 0.2) +
                                     kScriptedDefender;
  std::ostringstream out, err;
  EXPECT_EQ(run_command(cmd, out, err), kExitRunFailed);
  EXPECT_EQ(kExitRunFailed, 3);
  EXPECT_THAT(err.str(), HasSubstr("attacker peer: did not join within 0.2 s"));
  std::ifstream in(cmd.trace);
  std::vector<Json> events;
  for (std::string line; std::getline(in, line);) events.push_back(Json::parse(line));
  ASSERT_EQ(events.size(), 3u) << "header, error, summary";
  EXPECT_EQ(events[1]["type"], "error");
  EXPECT_EQ(events[2]["type"], "summary");
  EXPECT_EQ(events[2]["complete"], false);
}

TEST_F(Cosim, MalformedReplyAbortsWithTheTraceIntactUpToIt) {
  TempDir dir;
  const std::string ep = dir.unix_endpoint("a.sock");
  // Two good plans (steps 0-1 and 2-3), then junk at the decision of step 4.
  PeerProcess peer =
      test_peer(ep, "attacker", "malformed", {"--script", kAttackerScript, "--count", "2"});
  const Outcome run = run_text(kTop + network() + external("attacker", ep) + kScriptedDefender);
  expect_aborted(run, "attacker peer: plan: malformed JSON");
  EXPECT_EQ(run.of("error")[0]["k"], 4);
  EXPECT_EQ(steps_before(run, 4), steps_before(reference(), 4));
  EXPECT_EQ(run.of("step").size(), 4u);
  EXPECT_EQ(peer.wait(5), 3);
}

TEST_F(Cosim, UnaffordablePlanAbortsNamingTheField) {
  TempDir dir;
  const std::string ep = dir.unix_endpoint("d.sock");
  PeerProcess peer = test_peer(ep, "defender", "unaffordable");
  const Outcome run = run_text(kTop + network() + kScriptedAttacker + external("defender", ep));
  expect_aborted(
      run,
      "defender peer: plan.actions[0]: unaffordable at step 0: it costs 2, the defender has "
      "spent 0 before it, and the supply is kappa + rho*k = 1");
}

TEST_F(Cosim, PeerReportingAnErrorAborts) {
  TempDir dir;
  const std::string ep = dir.unix_endpoint("a.sock");
  PeerProcess peer = test_peer(ep, "attacker", "error");
  const Outcome run = run_text(kTop + network() + external("attacker", ep) + kScriptedDefender);
  expect_aborted(run, "attacker peer: reported an error instead of a plan: the policy crashed");
}

TEST_F(Cosim, SilentPeerAbortsAfterTheReplyTimeout) {
  TempDir dir;
  const std::string ep = dir.unix_endpoint("a.sock");
  PeerProcess peer =
      test_peer(ep, "attacker", "silent", {"--script", kAttackerScript, "--count", "1"});
  const Outcome run =
      run_text(kTop + network() + external("attacker", ep, "", 0.5) + kScriptedDefender);
  expect_aborted(run,
                 "attacker peer: timed out: no reply within the reply_timeout (waiting for the "
                 "plan of step 2)");
  EXPECT_LT(run.seconds, 5.0);
  EXPECT_EQ(steps_before(run, 2), steps_before(reference(), 2));
  EXPECT_EQ(peer.wait(5), 3);
}

TEST_F(Cosim, PeerDyingMidRunAborts) {
  TempDir dir;
  const std::string ep = dir.unix_endpoint("a.sock");
  PeerProcess peer =
      test_peer(ep, "attacker", "die", {"--script", kAttackerScript, "--count", "2"});
  const Outcome run = run_text(kTop + network() + external("attacker", ep) + kScriptedDefender);
  expect_aborted(run, "attacker peer: ");
  EXPECT_THAT(run.error, ::testing::Not(HasSubstr("timed out")));
  EXPECT_EQ(run.of("error")[0]["k"], 4);
  EXPECT_EQ(steps_before(run, 4), steps_before(reference(), 4));
  EXPECT_LT(run.seconds, 5.0);
}

TEST_F(Cosim, FloodingPeerAbortsAtTheLineCap) {
  TempDir dir;
  const std::string ep = dir.unix_endpoint("a.sock");
  PeerProcess peer =
      test_peer(ep, "attacker", "flood", {"--script", kAttackerScript, "--count", "1"});
  const Outcome run = run_text(kTop + network() + external("attacker", ep) + kScriptedDefender);
  expect_aborted(run, "attacker peer: sent a line longer than 1 MiB");
  EXPECT_EQ(steps_before(run, 2), steps_before(reference(), 2));
  EXPECT_LT(run.seconds, 5.0);
}

TEST_F(Cosim, SwarmWithTheWrongShapeAborts) {
  TempDir dir;
  const std::string ep = dir.unix_endpoint("s.sock");
  PeerProcess peer = test_peer(ep, "swarm", "bad-shape", {"--count", "3"});
  const Outcome run =
      run_text(kTop + network(external_swarm(ep)) + kScriptedAttacker + kScriptedDefender);
  expect_aborted(run, "swarm peer: state.x: expected 3 rows (one per agent), got 2");
  EXPECT_EQ(steps_before(run, 3), steps_before(reference(), 3));
  EXPECT_EQ(run.of("step").size(), 3u);
}

TEST_F(Cosim, SwarmWithANonFiniteStateAborts) {
  TempDir dir;
  const std::string ep = dir.unix_endpoint("s.sock");
  PeerProcess peer = test_peer(ep, "swarm", "overflow");
  const Outcome run =
      run_text(kTop + network(external_swarm(ep)) + kScriptedAttacker + kScriptedDefender);
  expect_aborted(run, "swarm peer: state");
  EXPECT_EQ(run.of("step").size(), 0u);
}

TEST_F(Cosim, SilentSwarmAbortsAfterTheReplyTimeout) {
  TempDir dir;
  const std::string ep = dir.unix_endpoint("s.sock");
  PeerProcess peer = test_peer(ep, "swarm", "silent", {"--count", "5"});
  const Outcome run =
      run_text(kTop + network(external_swarm(ep, 0.3)) + kScriptedAttacker + kScriptedDefender);
  expect_aborted(run,
                 "swarm peer: timed out: no reply within the reply_timeout (waiting for X[6])");
  EXPECT_EQ(steps_before(run, 5), steps_before(reference(), 5));
  EXPECT_LT(run.seconds, 5.0);
}

// ----- policy fallback: the run goes on and the trace says so

TEST_F(Cosim, UnaffordablePlansFallBackToNothing) {
  TempDir dir;
  const std::string ep = dir.unix_endpoint("a.sock");
  PeerProcess peer = test_peer(ep, "attacker", "unaffordable");
  // So poor that jamming everything stays unaffordable to the end (cost 4 > 1 + 0.1 k).
  std::string attacker = external("attacker", ep, "  fallback: none\n");
  const std::string rich = "energy: {kappa: 2, rho: 1}";
  attacker.replace(attacker.find(rich), rich.size(), "energy: {kappa: 1, rho: 0.1}");
  const Outcome run = run_text(kTop + network() + attacker + kScriptedDefender);
  ASSERT_EQ(run.error, "");
  EXPECT_EQ(run.summary()["complete"], true);
  const auto decisions = run.decisions("attacker");
  ASSERT_EQ(decisions.size(), 6u);
  std::vector<Json> fallbacks;
  for (const Json& p : run.of("peer"))
    if (p["event"] == "fallback") fallbacks.push_back(p);
  ASSERT_EQ(fallbacks.size(), 6u) << "one per decision";
  for (std::size_t i = 0; i < decisions.size(); ++i) {
    EXPECT_EQ(decisions[i]["strategy"], "fallback:none");
    EXPECT_EQ(fallbacks[i]["k"], decisions[i]["k"]);
    EXPECT_EQ(fallbacks[i]["fallback"], "none");
    EXPECT_THAT(fallbacks[i]["reason"].get<std::string>(),
                HasSubstr("plan.actions[0]: unaffordable"));
  }
  EXPECT_EQ(run.summary()["spent_A"], 0.0);
  EXPECT_EQ(peer.wait(5), 0) << "the peer stays in step and gets its bye";
}

TEST_F(Cosim, DeadPeerFallsBackToTheRollingHorizonPlanner) {
  TempDir dir;
  const std::string ep = dir.unix_endpoint("a.sock");
  PeerProcess peer =
      test_peer(ep, "attacker", "die", {"--script", kAttackerScript, "--count", "2"});
  const Outcome run =
      run_text(kTop + network() + external("attacker", ep, "  fallback: rolling-horizon\n") +
               kScriptedDefender);
  ASSERT_EQ(run.error, "");
  const auto decisions = run.decisions("attacker");
  ASSERT_EQ(decisions.size(), 6u);
  EXPECT_EQ(decisions[0]["strategy"], "external");
  EXPECT_EQ(decisions[1]["strategy"], "external");
  for (std::size_t i = 2; i < decisions.size(); ++i) {
    EXPECT_EQ(decisions[i]["strategy"], "fallback:rolling-horizon");
    EXPECT_TRUE(decisions[i].contains("value")) << "the planner's decision record";
  }
  const auto peers = run.of("peer");
  ASSERT_EQ(peers.size(), 5u) << "joined, then a fallback at each of the last four decisions";
  EXPECT_EQ(peers[1]["k"], 4);
  EXPECT_THAT(peers[2]["reason"].get<std::string>(),
              HasSubstr("the peer is gone: attacker peer: "));
  EXPECT_EQ(steps_before(run, 4), steps_before(reference(), 4));
}

TEST_F(Cosim, FloodingPeerOverTcpFallsBackAndIsDropped) {
  const int port = free_tcp_port();
  ASSERT_GT(port, 0);
  const std::string ep = "tcp://127.0.0.1:" + std::to_string(port);
  PeerProcess peer =
      test_peer(ep, "attacker", "flood", {"--script", kAttackerScript, "--count", "1"});
  const Outcome run = run_text(kTop + network() + external("attacker", ep, "  fallback: none\n") +
                               kScriptedDefender);
  ASSERT_EQ(run.error, "");
  const auto decisions = run.decisions("attacker");
  ASSERT_EQ(decisions.size(), 6u);
  EXPECT_EQ(decisions[0]["strategy"], "external");
  for (std::size_t i = 1; i < decisions.size(); ++i)
    EXPECT_EQ(decisions[i]["strategy"], "fallback:none");
  const auto peers = run.of("peer");
  ASSERT_EQ(peers.size(), 6u);
  EXPECT_THAT(peers[1]["reason"].get<std::string>(), HasSubstr("sent a line longer than 1 MiB"));
  EXPECT_THAT(peers[2]["reason"].get<std::string>(), HasSubstr("the peer is gone"));
  EXPECT_LT(run.seconds, 5.0);
}

TEST_F(Cosim, SilentPeerFallsBackAtEachDecisionWithinTheReplyTimeout) {
  TempDir dir;
  const std::string ep = dir.unix_endpoint("a.sock");
  PeerProcess peer = test_peer(ep, "attacker", "silent");
  const Outcome run = run_text("name: cosim\nsteps: 6\n" + network() +
                               external("attacker", ep, "  fallback: none\n", 0.25) +
                               "defender: {strategy: none}\n");
  ASSERT_EQ(run.error, "");
  ASSERT_EQ(run.decisions("attacker").size(), 3u);
  for (const Json& d : run.decisions("attacker")) EXPECT_EQ(d["strategy"], "fallback:none");
  EXPECT_LT(run.seconds, 5.0);
  EXPECT_GE(run.seconds, 0.7);
}

TEST_F(Cosim, LateReplyIsSkippedAndThePeerPlaysOn) {
  TempDir dir;
  const std::string ep = dir.unix_endpoint("a.sock");
  PeerProcess peer =
      test_peer(ep, "attacker", "late", {"--script", kAttackerScript, "--delay", "0.6"});
  const Outcome run = run_text(
      kTop + network() + external("attacker", ep, "  fallback: none\n", 0.4) + kScriptedDefender);
  ASSERT_EQ(run.error, "");
  const auto decisions = run.decisions("attacker");
  ASSERT_EQ(decisions.size(), 6u);
  EXPECT_EQ(decisions[0]["strategy"], "fallback:none");
  const auto expected = reference().decisions("attacker");
  for (std::size_t i = 1; i < decisions.size(); ++i) {
    EXPECT_EQ(decisions[i]["strategy"], "external");
    EXPECT_EQ(decisions[i]["plan"], expected[i]["plan"]);
  }
  EXPECT_EQ(peer.wait(5), 0);
}

TEST_F(Cosim, PeerThatNeverJoinsFallsBackFromTheStart) {
  TempDir dir;
  const std::string ep = dir.unix_endpoint("nobody.sock");
  const Outcome run = run_text("name: cosim\nsteps: 4\n" + network() +
                               external("attacker", ep, "  fallback: none\n", 1, 0.3) +
                               "defender: {strategy: none}\n");
  ASSERT_EQ(run.error, "");
  const auto peers = run.of("peer");
  ASSERT_EQ(peers.size(), 3u) << "at the join, then at both decisions";
  EXPECT_THAT(peers[0]["reason"].get<std::string>(), HasSubstr("did not join within 0.3 s"));
}

// ----- what the welcome tells, who may join (issue 16: findings 15 and 17, tokens)

Json read_json_file(const fs::path& path) {
  std::ifstream in(path);
  if (!in) return Json{};
  return Json::parse(in, nullptr, false);
}

// Edge 0: normal jamming takes it down and a boost restores it, strong jamming is beyond any boost.
// Edge 1: normal jamming leaves it up, strong takes it down and a boost restores it.
const std::string kSinrLink = R"(  link:
    model: sinr
    boost_power: 4
    jam_normal: 2
    jam_strong: 10
    threshold: 0.5
    gains: [1, 2]
    jam_gains: [1, 0.5]
)";

TEST_F(Cosim, WelcomeCarriesTheLinkModelOfEveryEdge) {
  TempDir dir;
  const std::string ep = dir.unix_endpoint("a.sock");
  const fs::path welcome = dir.path() / "welcome.json";
  PeerProcess peer = test_peer(ep, "attacker", "script", {"--welcome", welcome.string()});
  const std::string yaml =
      kTop + network(kSinrLink) + external("attacker", ep) + "defender: {strategy: none}\n";
  const Outcome run = run_text(yaml);
  ASSERT_EQ(run.error, "");
  EXPECT_EQ(peer.wait(5), 0);
  const Json got = read_json_file(welcome);
  ASSERT_TRUE(got.is_object()) << "the peer wrote the welcome it got";
  const Json& w = got["welcome"];
  EXPECT_EQ(w["link"], "sinr");
  const Scenario scenario = parse_scenario(yaml, "cosim.yaml");
  const LinkModel& link = scenario.game->link;
  ASSERT_EQ(w["link_table"].size(), 2u);
  for (int e = 0; e < 2; ++e)
    for (const JamLevel level : {JamLevel::none, JamLevel::normal, JamLevel::strong})
      for (const bool boosted : {false, true})
        EXPECT_EQ(w["link_table"][static_cast<std::size_t>(e)][to_string(level)][boosted ? 1 : 0]
                      .get<bool>(),
                  link.is_up(e, level, boosted))
            << "edge " << e << ", " << to_string(level) << (boosted ? ", boosted" : "");
  EXPECT_EQ(w["link_table"][0]["normal"], Json::parse("[false, true]"));
  EXPECT_EQ(w["link_table"][1]["normal"], Json::parse("[true, true]"));
  EXPECT_EQ(w["link_table"][1]["strong"], Json::parse("[false, true]"));
  EXPECT_EQ(w["sinr"]["gains"], Json::parse("[1, 2]"));
  EXPECT_EQ(w["sinr"]["threshold"], 0.5);
  // The peer derived the same table from the parameters alone: they are all it needs.
  EXPECT_EQ(got["derived"], w["link_table"]);
}

TEST_F(Cosim, WrongRoleAtAOnePeerEndpointFailsAtOnce) {
  TempDir dir;
  const std::string ep = dir.unix_endpoint("a.sock");
  PeerProcess peer = test_peer(ep, "defender", "script");
  // A join_timeout far beyond the bound below: waiting it out would fail the test.
  const Outcome run =
      run_text(kTop + network() + external("attacker", ep, "", 2, 60) + kScriptedDefender);
  expect_aborted(run,
                 "attacker peer: hello.role: expected attacker at " + ep + ", got \"defender\"");
  EXPECT_LT(run.seconds, 30.0);
  EXPECT_EQ(peer.wait(5), 3) << "the peer got an error line";
}

std::string with_token(const std::string& role_yaml, const std::string& token_yaml) {
  std::string out = role_yaml;
  const std::string at = "  join_timeout:";
  out.insert(out.find(at), "  token: " + token_yaml + "\n");
  return out;
}

const std::string kToken = "s3cret-0123456789abcdef";

TEST_F(Cosim, WrongTokenIsAFailedJoin) {
  TempDir dir;
  const std::string ep = dir.unix_endpoint("a.sock");
  {
    PeerProcess peer = test_peer(ep, "attacker", "script", {"--token", kToken, "--bad-token"});
    const Outcome run =
        run_text(kTop + network() + with_token(external("attacker", ep, "", 2, 60), kToken) +
                 kScriptedDefender);
    expect_aborted(run, "attacker peer: hello.token: wrong token");
    EXPECT_LT(run.seconds, 30.0) << "a wrong token fails the join at once";
    EXPECT_EQ(peer.wait(5), 3);
  }
  {
    // Under a fallback policy the run goes on without the peer.
    PeerProcess peer = test_peer(ep, "attacker", "script");
    const Outcome run =
        run_text("name: cosim\nsteps: 4\n" + network() +
                 with_token(external("attacker", ep, "  fallback: none\n", 1, 60), kToken) +
                 "defender: {strategy: none}\n");
    ASSERT_EQ(run.error, "");
    const auto peers = run.of("peer");
    ASSERT_FALSE(peers.empty());
    EXPECT_EQ(peers[0]["event"], "fallback");
    EXPECT_THAT(peers[0]["reason"].get<std::string>(),
                HasSubstr("hello.token: required: this endpoint admits the attacker peer with a "
                          "token only"));
    for (const Json& d : run.decisions("attacker")) EXPECT_EQ(d["strategy"], "fallback:none");
  }
}

TEST_F(Cosim, TraceNeverHoldsTheToken) {
  TempDir dir;
  const std::string ep = dir.unix_endpoint("a.sock");
  ASSERT_EQ(setenv("JAMSIM_TEST_TOKEN", kToken.c_str(), 1), 0);
  const std::string attacker = with_token(external("attacker", ep), "{env: JAMSIM_TEST_TOKEN}");
  std::vector<std::string> lines;
  {
    PeerProcess peer =
        test_peer(ep, "attacker", "script", {"--script", kAttackerScript, "--token", kToken});
    const Outcome run = run_text(kTop + network() + attacker + kScriptedDefender);
    ASSERT_EQ(run.error, "");
    EXPECT_EQ(comparable(run), comparable(reference()));
    const auto peers = run.of("peer");
    ASSERT_EQ(peers.size(), 1u);
    EXPECT_EQ(peers[0]["token"], true) << "the trace says a token was used";
    lines = run.lines;
  }
  {
    PeerProcess peer = test_peer(ep, "attacker", "script", {"--token", kToken, "--bad-token"});
    const Outcome run = run_text(kTop + network() + attacker + kScriptedDefender);
    EXPECT_THAT(run.error, HasSubstr("wrong token"));
    EXPECT_THAT(run.error, ::testing::Not(HasSubstr(kToken)));
    lines.insert(lines.end(), run.lines.begin(), run.lines.end());
  }
  {
    // A hello that is not JSON is not quoted back: it may hold the token.
    PeerProcess peer = test_peer(ep, "attacker", "bad-hello", {"--token", kToken});
    const Outcome run = run_text(kTop + network() + attacker + kScriptedDefender);
    EXPECT_THAT(run.error, HasSubstr("attacker peer: hello: malformed JSON at byte"));
    lines.insert(lines.end(), run.lines.begin(), run.lines.end());
  }
  unsetenv("JAMSIM_TEST_TOKEN");
  const std::string reversed(kToken.rbegin(), kToken.rend());
  for (const std::string& line : lines) {
    EXPECT_THAT(line, ::testing::Not(HasSubstr(kToken)));
    EXPECT_THAT(line, ::testing::Not(HasSubstr(reversed))) << "nor the wrong guess";
  }
}

TEST_F(Cosim, VersionOnePeerOnLoopbackStillJoins) {
  const int port = free_tcp_port();
  ASSERT_GT(port, 0);
  const std::string ep = "tcp://127.0.0.1:" + std::to_string(port);
  TempDir dir;
  const fs::path welcome = dir.path() / "welcome.json";
  PeerProcess peer =
      test_peer(ep, "attacker", "script",
                {"--script", kAttackerScript, "--protocol", "1", "--welcome", welcome.string()});
  const Outcome run = run_text(kTop + network() + external("attacker", ep) + kScriptedDefender);
  ASSERT_EQ(run.error, "");
  EXPECT_EQ(comparable(run), comparable(reference()));
  EXPECT_EQ(peer.wait(5), 0);
  EXPECT_EQ(read_json_file(welcome)["welcome"]["protocol"], 1) << "answered in its own version";
  EXPECT_FALSE(run.of("peer")[0].contains("token"));
}

TEST_F(Cosim, VersionOnePeerCannotJoinWhereATokenIsNeeded) {
  TempDir dir;
  const std::string ep = dir.unix_endpoint("a.sock");
  PeerProcess peer = test_peer(ep, "attacker", "script", {"--protocol", "1"});
  const Outcome run =
      run_text(kTop + network() + with_token(external("attacker", ep, "", 2, 60), kToken) +
               kScriptedDefender);
  expect_aborted(run,
                 "hello.token: required: this endpoint admits the attacker peer with a token "
                 "only (the peer speaks protocol 1, which has none)");
}

TEST_F(Cosim, UnixSocketIsPrivate) {
  TempDir dir;
  const std::string ep = dir.unix_endpoint("a.sock");
  const fs::path mode = dir.path() / "mode.json";
  PeerProcess peer = test_peer(ep, "attacker", "script", {"--welcome", mode.string()});
  const Outcome run =
      run_text(kTop + network() + external("attacker", ep) + "defender: {strategy: none}\n");
  ASSERT_EQ(run.error, "");
  EXPECT_EQ(peer.wait(5), 0);
  EXPECT_EQ(read_json_file(mode)["socket_mode"], 0600) << "only jamsim's user may connect";

  // A directory anyone may write to, without the sticky bit: another user could swap the socket.
  const fs::path open_dir = dir.path() / "open";
  fs::create_directory(open_dir);
  ASSERT_EQ(chmod(open_dir.c_str(), 0777), 0);
  const Outcome refused = run_text(
      kTop + network() + external("attacker", "unix:" + (open_dir / "a.sock").string(), "", 2, 60) +
      "defender: {strategy: none}\n");
  expect_aborted(refused, "is writable by anyone without the sticky bit");
  EXPECT_LT(refused.seconds, 30.0);
  EXPECT_FALSE(fs::exists(open_dir / "a.sock"));
  // With the sticky bit (as /tmp has) no one else can remove or rename the socket: accepted.
  ASSERT_EQ(chmod(open_dir.c_str(), 01777), 0);
  const std::string sticky_ep = "unix:" + (open_dir / "a.sock").string();
  PeerProcess sticky_peer = test_peer(sticky_ep, "attacker", "script");
  const Outcome sticky =
      run_text(kTop + network() + external("attacker", sticky_ep) + "defender: {strategy: none}\n");
  EXPECT_EQ(sticky.error, "");
}

// ----- the examples, as README runs them

TEST_F(Cosim, ExampleAttackerAndSwarmRunTheExampleScenarios) {
  for (const std::string name : {"external-attacker", "external-swarm"}) {
    TempDir dir;
    const std::string ep = dir.unix_endpoint("peer.sock");
    std::ifstream in(kRoot / "examples" / (name + ".yaml"));
    std::string text{std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
    const std::string shipped = name == "external-attacker" ? "unix:/tmp/jamsim-attacker.sock"
                                                            : "unix:/tmp/jamsim-swarm.sock";
    ASSERT_NE(text.find(shipped), std::string::npos) << name;
    for (auto at = text.find(shipped); at != std::string::npos; at = text.find(shipped, at))
      text.replace(at, shipped.size(), ep);
    const std::string patient = "join_timeout: 30";
    text.replace(text.find(patient), patient.size(), "join_timeout: 10");
    const std::string script =
        name == "external-attacker" ? "external_attacker.py" : "external_swarm.py";
    PeerProcess peer(std::vector<std::string>{(kRoot / "examples" / script).string(), ep});
    const Outcome run = run_text(text);
    ASSERT_EQ(run.error, "") << name;
    EXPECT_EQ(run.summary()["complete"], true);
    EXPECT_EQ(peer.wait(5), 0) << name;
  }
}

// ----- the protocol's validation, without processes

Snapshot snapshot_of(const std::string& yaml, Role who, Step k) {
  const Scenario scenario = parse_scenario(yaml, "v.yaml");
  Snapshot s;
  s.who = who;
  s.k = k;
  s.x = scenario.x0;
  s.spec = scenario.game;
  if (who == Role::defender) s.attacker_now = Action{};
  return s;
}

std::string plan_error(const Snapshot& s, int steps, const std::string& reply) {
  try {
    (void)parse_plan_reply(reply, s, steps, "attacker peer");
  } catch (const PeerError& e) {
    return e.what();
  }
  return "";
}

TEST(CosimProtocol, PlanRepliesAreValidatedLikeScriptedActions) {
  const Snapshot s =
      snapshot_of(kTop + network() + kScriptedAttacker + kScriptedDefender, Role::attacker, 2);
  const auto ok =
      parse_plan_reply(R"({"type":"plan","k":2,"actions":[{"normal":[1]},{"k":3,"strong":[0]}]})",
                       s, 2, "attacker peer");
  ASSERT_TRUE(ok.has_value());
  EXPECT_EQ(ok->actions[0].normal.to_mask(), Mask{2});
  EXPECT_EQ(ok->actions[1].strong.to_mask(), Mask{1});
  EXPECT_FALSE(parse_plan_reply(R"({"type":"plan","k":0,"actions":[]})", s, 2, "p").has_value())
      << "a late plan of an earlier decision is skipped";

  const std::vector<std::pair<std::string, std::string>> cases{
      {R"({"type":"plan","k":2,"actions":[{"normal":[2]},{}]})",
       "attacker peer: plan.actions[0].normal[0]: edge index 2 is out of range: the network has 2 "
       "edges (0..1)"},
      {R"({"type":"plan","k":2,"actions":[{"normal":[1, 1]},{}]})",
       "attacker peer: plan.actions[0].normal[1]: edge 1 is listed twice"},
      {R"({"type":"plan","k":2,"actions":[{"normal":[1],"strong":[1]},{}]})",
       "attacker peer: plan.actions[0].strong: edge 1 is also in normal (normal and strong must be "
       "disjoint)"},
      {R"({"type":"plan","k":2,"actions":[{"normal":[1.0]},{}]})",
       "attacker peer: plan.actions[0].normal[0]: expected an integer, got the number 1.0"},
      {R"({"type":"plan","k":2,"actions":[{}]})",
       "attacker peer: plan.actions: expected 2 actions (one per committed step 2..3), got 1"},
      {R"({"type":"plan","k":3,"actions":[{},{}]})",
       "attacker peer: plan.k: expected 2 (the decision step), got 3"},
      {R"({"type":"plan","k":2,"actions":[{},{"k":4}]})",
       "attacker peer: plan.actions[1].k: expected 3 (action 1 of a plan made at step 2), got 4"},
      {R"({"type":"plan","k":2,"actions":[{"recover":[0]},{}]})",
       "attacker peer: plan.actions[0].recover: recover is a defender action"},
      {R"({"type":"plan","k":2,"actions":[{"jam":[0]},{}]})",
       "attacker peer: plan.actions[0].jam: unknown key (expected one of: k, normal, strong)"},
      {R"({"type":"plan","k":2,"actions":[{},{}],"extra":1})",
       "attacker peer: plan.extra: unknown key (expected one of: type, k, actions)"},
      {R"({"type":"state","k":2})",
       "attacker peer: plan.type: expected \"plan\" (the reply to decide)"},
      {R"({"k":2})", "attacker peer: plan.type: required key is missing"},
      {R"([1, 2])", "attacker peer: plan: expected a JSON object, got a list"},
      {"{\"type\":\"plan\",\"k\":2,\"actions\":[{\"strong\":[0,1]},{\"strong\":[0]}]}",
       "attacker peer: plan.actions[1]: unaffordable at step 3: it costs 2, the attacker has spent "
       "4 before "
       "it, and the supply is kappa + rho*k = 5"},
      {"not json \xff", "attacker peer: plan: malformed JSON"},
  };
  for (const auto& [reply, message] : cases)
    EXPECT_THAT(plan_error(s, 2, reply), HasSubstr(message)) << reply;
  // Energy spent before the decision counts.
  Snapshot poorer = s;
  poorer.spent = {1.0, 0.0};
  EXPECT_THAT(
      plan_error(poorer, 2, R"({"type":"plan","k":2,"actions":[{"strong":[0,1]},{}]})"),
      HasSubstr("attacker peer: plan.actions[0]: unaffordable at step 2: it costs 4, the attacker "
                "has spent 1 before it, and the supply is kappa + rho*k = 4"));
  // Peer bytes never reach a message raw: it must stay valid UTF-8 for the trace.
  EXPECT_THAT(plan_error(s, 2, "not json \xff"), HasSubstr("\\xff"));
}

TEST(CosimProtocol, NodeModePlansNameNodes) {
  const std::string yaml = R"(name: n
steps: 5
network: {agents: 3, edges: [[0, 1], [1, 2]], weights: 0.25, x0: [0, 1, 2]}
attacker:
  mode: node
  strategy: scripted
  energy: {kappa: 5, rho: 1}
  cost: {normal: 1, strong: 2}
  script: []
defender: {strategy: none}
)";
  const Snapshot s = snapshot_of(yaml, Role::attacker, 0);
  const auto plan =
      parse_plan_reply(R"({"type":"plan","k":0,"actions":[{"strong_nodes":[1]}]})", s, 1, "p");
  ASSERT_TRUE(plan.has_value());
  EXPECT_EQ(plan->actions[0].strong.to_mask(), Mask{3}) << "both edges at node 1";
  EXPECT_EQ(plan->actions[0].strong_nodes.to_mask(), Mask{2});
  EXPECT_THAT(plan_error(s, 1, R"({"type":"plan","k":0,"actions":[{"strong":[1]}]})"),
              HasSubstr("plan.actions[0].strong: in node mode the attacker names nodes"));
  EXPECT_THAT(plan_error(s, 1, R"({"type":"plan","k":0,"actions":[{"normal_nodes":[3]}]})"),
              HasSubstr("plan.actions[0].normal_nodes[0]: node index 3 is out of range: the "
                        "network has 3 nodes"));
}

TEST(CosimProtocol, DecideMessageCarriesTheSnapshot) {
  Snapshot s =
      snapshot_of(kTop + network() + kScriptedAttacker + kScriptedDefender, Role::defender, 2);
  s.spent = {1.0, 0.5};
  s.attacker_now = Action{EdgeSet::from_list({1}, 2), {}, {}, {}, {}};
  s.opponent_commitments = {{3, Action{{}, EdgeSet::from_list({1}, 2), {}, {}, {}}}};
  const Json j = Json::parse(decide_message(s, 2));
  EXPECT_EQ(j["type"], "decide");
  EXPECT_EQ(j["k"], 2);
  EXPECT_EQ(j["role"], "defender");
  EXPECT_EQ(j["steps"], 2);
  EXPECT_EQ(j["window"], Json::parse("[2, 3]"));
  EXPECT_EQ(j["commit"], Json::parse("[2, 3]"));
  EXPECT_EQ(j["x"], Json::parse("[1, 2, 4]"));
  EXPECT_EQ(j["players"]["attacker"]["spent"], 1.0);
  EXPECT_EQ(j["players"]["defender"]["supply"], 2.0);
  EXPECT_EQ(j["players"]["attacker"]["schedule"], Json::parse(R"({"period": 2, "offset": 0})"));
  EXPECT_EQ(j["players"]["attacker"]["cost"], Json::parse(R"({"normal": 1, "strong": 2})"));
  EXPECT_EQ(j["players"]["defender"]["horizon"], 2);
  EXPECT_EQ(j["opponent_commitments"], Json::parse(R"([{"k": 3, "normal": [], "strong": [1]}])"));
  EXPECT_EQ(j["attacker_now"], Json::parse(R"({"k": 2, "normal": [1], "strong": []})"));
}

TEST(CosimProtocol, SwarmStatesAreValidated) {
  auto error = [](const std::string& reply) {
    try {
      (void)parse_state_reply(reply, 4, 3, 2, "swarm peer");
    } catch (const PeerError& e) {
      return std::string(e.what());
    }
    return std::string();
  };
  const State x =
      parse_state_reply(R"({"type":"state","k":4,"x":[[1,2],[3,4],[5,6.5]]})", 4, 3, 2, "s");
  EXPECT_EQ(x(2, 1), 6.5);
  EXPECT_THAT(error(R"({"type":"state","k":4,"x":[[1,2],[3,4]]})"),
              HasSubstr("swarm peer: state.x: expected 3 rows (one per agent), got 2"));
  EXPECT_THAT(
      error(R"({"type":"state","k":4,"x":[[1,2],[3],[5,6]]})"),
      HasSubstr("swarm peer: state.x[1]: expected a list of 2 numbers (the state dimension), got a "
                "list of 1"));
  EXPECT_THAT(error(R"({"type":"state","k":4,"x":[[1,2],[3,"4"],[5,6]]})"),
              HasSubstr("swarm peer: state.x[1][1]: expected a number, got a string"));
  EXPECT_THAT(error(R"({"type":"state","k":4,"x":[[1,2],[3,1e400],[5,6]]})"),
              HasSubstr("swarm peer: state"));
  EXPECT_THAT(error(R"({"type":"state","k":5,"x":[[1,2],[3,4],[5,6]]})"),
              HasSubstr("swarm peer: state.k: expected 4 (the step)"));
  EXPECT_THAT(error(R"({"type":"state","k":4,"x":[[1,2],[3,4],[5,6]],"v":[]})"),
              HasSubstr("swarm peer: state.v: unknown key"));
}

TEST(CosimProtocol, EndpointsParse) {
  const PeerEndpoint tcp = PeerEndpoint::parse("tcp://127.0.0.1:5555");
  EXPECT_EQ(tcp.kind, PeerEndpoint::Kind::tcp);
  EXPECT_EQ(tcp.host, "127.0.0.1");
  EXPECT_EQ(tcp.port, 5555);
  EXPECT_EQ(PeerEndpoint::parse("tcp://[::1]:80").host, "::1");
  const PeerEndpoint local = PeerEndpoint::parse("unix:/tmp/x.sock");
  EXPECT_EQ(local.kind, PeerEndpoint::Kind::unix_socket);
  EXPECT_EQ(local.path, "/tmp/x.sock");
  EXPECT_THROW(PeerEndpoint::parse("tcp://host"), std::invalid_argument);
  EXPECT_THROW(PeerEndpoint::parse("tcp://h:0"), std::invalid_argument);
  EXPECT_THROW(PeerEndpoint::parse("udp://h:1"), std::invalid_argument);
}

// The inverse of printable() (without clipping): what a reader of a message can do.
std::string unquote(const std::string& q) {
  std::string out;
  for (std::size_t i = 0; i < q.size(); ++i) {
    if (q[i] != '\\') {
      out += q[i];
    } else if (q[i + 1] == '\\') {
      out += '\\';
      ++i;
    } else {
      out += static_cast<char>(std::stoi(q.substr(i + 2, 2), nullptr, 16));
      i += 3;
    }
  }
  return out;
}

TEST(CosimProtocol, PeerTextQuotingIsReversible) {
  EXPECT_NE(printable("\\xff"), printable("\xff"));
  EXPECT_EQ(printable("\\xff"), "\\\\xff");
  EXPECT_EQ(printable("\xff"), "\\xff");
  std::string every_byte;
  for (int c = 0; c < 256; ++c) every_byte += static_cast<char>(c);
  for (const std::string& text :
       {every_byte, std::string("a\\b"), std::string("\\\\x41"), std::string("\\")}) {
    const std::string quoted = printable(text, 10000);
    EXPECT_EQ(unquote(quoted), text);
    for (const char ch : quoted) EXPECT_TRUE(ch >= 0x20 && ch < 0x7f) << "printable ASCII only";
  }
  // In a message, the peer's text is quoted once: a fallback reason keeps its escapes single.
  EXPECT_EQ(clip_message("hello.name: " + printable("\\x01"), 500), "hello.name: \\\\x01");
}

// The bound is on what is written, escapes included: an escape that would cross it is left out
// whole (a fuzzed hello whose name ended in non-ASCII bytes near the bound came back 106 bytes
// long from printable(name, 100)).
TEST(CosimProtocol, PeerTextQuotingNeverPassesItsBound) {
  EXPECT_EQ(printable(std::string(99, 'a') + "\xde\xb9", 100), std::string(99, 'a') + "...");
  EXPECT_EQ(printable(std::string(98, 'a') + "\\\\", 100), std::string(98, 'a') + "\\\\...");
  EXPECT_EQ(printable(std::string(100, 'a'), 100), std::string(100, 'a'));
  EXPECT_EQ(printable(std::string(101, 'a'), 100), std::string(100, 'a') + "...");
  for (std::size_t max = 0; max < 12; ++max) {
    for (const std::string& text : {std::string("\x01\x02\x03\x04"), std::string("a\\b\xff\\")}) {
      const std::string q = printable(text, max);
      const bool clipped =
          q.size() >= 3 && q.compare(q.size() - 3, 3, "...") == 0 && unquote(q) != text;
      EXPECT_LE(q.size() - (clipped ? 3 : 0), max) << "max " << max << ": " << q;
      if (!clipped) {
        EXPECT_EQ(unquote(q), text);
      }
    }
  }
}

Scenario load(const std::string& yaml, const std::string& path = "cosim.yaml") {
  return parse_scenario(yaml, path);
}

std::string load_error(const std::string& yaml, const std::string& path = "cosim.yaml") {
  try {
    (void)parse_scenario(yaml, path);
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

TEST(CosimProtocol, NonLoopbackTcpEndpointNeedsAToken) {
  auto scenario = [](const std::string& endpoint, const std::string& token = "") {
    std::string attacker = external("attacker", endpoint);
    if (!token.empty()) attacker = with_token(attacker, token);
    return kTop + network() + attacker + kScriptedDefender;
  };
  for (const std::string host : {"0.0.0.0", "[::]", "192.168.1.7", "[2001:db8::1]", "example.org"})
    EXPECT_THAT(load_error(scenario("tcp://" + host + ":5555")),
                HasSubstr("attacker.endpoint: a TCP endpoint on an address that is not loopback"))
        << host;
  for (const std::string host :
       {"127.0.0.1", "127.3.2.1", "localhost", "[::1]", "[::ffff:127.0.0.1]"})
    EXPECT_EQ(load_error(scenario("tcp://" + host + ":5555")), "") << host;
  EXPECT_EQ(load(scenario("tcp://0.0.0.0:5555", kToken)).attacker.external.token, kToken);
  // The swarm's endpoint too.
  EXPECT_THAT(load_error(kTop + network(external_swarm("tcp://0.0.0.0:5555")) + kScriptedAttacker +
                         kScriptedDefender),
              HasSubstr("network.endpoint: a TCP endpoint on an address that is not loopback"));
}

TEST(CosimProtocol, TokenIsReadFromTheScenarioAFileOrTheEnvironment) {
  TempDir dir;
  const auto scenario = [](const std::string& token) {
    return kTop + network() + with_token(external("attacker", "unix:/tmp/x.sock"), token) +
           kScriptedDefender;
  };
  const std::string path = (dir.path() / "cosim.yaml").string();
  { std::ofstream(dir.path() / "a.token") << kToken << "\r\n"; }
  EXPECT_EQ(load(scenario("{file: a.token}"), path).attacker.external.token, kToken)
      << "relative to the scenario, one line end dropped";
  ASSERT_EQ(setenv("JAMSIM_TEST_TOKEN_2", kToken.c_str(), 1), 0);
  EXPECT_EQ(load(scenario("{env: JAMSIM_TEST_TOKEN_2}")).attacker.external.token, kToken);
  ASSERT_EQ(setenv("JAMSIM_TEST_TOKEN_2", "has a space", 1), 0);
  EXPECT_THAT(load_error(scenario("{env: JAMSIM_TEST_TOKEN_2}")),
              HasSubstr("attacker.token: a token is printable ASCII without spaces"));
  unsetenv("JAMSIM_TEST_TOKEN_2");
  EXPECT_THAT(load_error(scenario("{env: JAMSIM_TEST_TOKEN_2}")),
              HasSubstr("attacker.token.env: the environment variable JAMSIM_TEST_TOKEN_2 is not "
                        "set"));
  EXPECT_THAT(load_error(scenario("{file: missing.token}"), path),
              HasSubstr("attacker.token.file: cannot read the token file"));
  EXPECT_THAT(load_error(scenario("{env: A, file: b}")),
              HasSubstr("attacker.token: expected exactly one of env"));
  EXPECT_THAT(load_error(scenario("\"\"")), HasSubstr("attacker.token: a token must not be empty"));
  { std::ofstream(dir.path() / "big.token") << std::string(5000, 'x'); }
  EXPECT_THAT(load_error(scenario("{file: big.token}"), path),
              HasSubstr("holds more than 1024 bytes"));
  EXPECT_THAT(load_error(kTop + network() + "attacker:\n  strategy: scripted\n  token: abc\n" +
                         kAttackerGame + "  script: []\n" + kScriptedDefender),
              HasSubstr("attacker.token: only strategy external takes this key"));
  // No message quotes the token, even one that is refused.
  ASSERT_EQ(setenv("JAMSIM_TEST_TOKEN_2", "secret with space", 1), 0);
  EXPECT_THAT(load_error(scenario("{env: JAMSIM_TEST_TOKEN_2}")),
              ::testing::Not(HasSubstr("secret")));
  unsetenv("JAMSIM_TEST_TOKEN_2");
}

TEST(CosimProtocol, TokensCompareWhole) {
  EXPECT_TRUE(same_token("abc", "abc"));
  EXPECT_FALSE(same_token("abc", "abd"));
  EXPECT_FALSE(same_token("abc", "ab"));
  EXPECT_FALSE(same_token("abc", "abcd"));
  EXPECT_FALSE(same_token("abc", ""));
  EXPECT_FALSE(same_token("abc", std::string("abc\0", 4)));
}

}  // namespace
}  // namespace jamsim

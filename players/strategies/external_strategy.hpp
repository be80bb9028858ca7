// A strategy played by another process over the co-simulation protocol (docs/protocol.md): at
// each decision the snapshot goes out as a `decide` message and the reply comes back as a `plan`,
// validated here as strictly as a scripted action before the player commits to it. What happens
// when the peer fails is the peer's policy: abort (the PeerError ends the run) or a fallback
// strategy for that decision, announced as a `peer` event.
#pragma once

#include <functional>
#include <memory>
#include <string>

#include "players/search/planner_options.hpp"
#include "players/snapshot.hpp"
#include "players/strategies/peer_channel.hpp"

namespace jamsim {

// A decision the fallback made because the peer failed; the run's session records it as a
// `peer` event.
struct FallbackNotice {
  std::string peer;              // the channel's role: attacker or defender
  bool rolling_horizon = false;  // else the fallback plan is empty (`none`)
  std::string reason;
};

struct ExternalStrategyOptions {
  double reply_timeout = 5.0;  // seconds for the decide write and the plan read together
  bool abort_on_error = true;
  bool fallback_rolling_horizon = false;  // else the fallback plan is empty
  PlannerOptions planner;                 // for the rolling-horizon fallback
};

class ExternalStrategy final : public Strategy {
 public:
  // `notice` is told of every fallback decision (the run's session turns it into a trace line).
  ExternalStrategy(PeerChannel& channel, ExternalStrategyOptions options,
                   std::function<void(FallbackNotice)> notice);
  ~ExternalStrategy() override;

  // "external" while the peer decides; "fallback:none" / "fallback:rolling-horizon" for a
  // decision the fallback made (the decision event records it).
  const char* name() const override { return name_; }
  Plan decide(const Snapshot& snapshot, int steps) override;

 private:
  Plan ask_peer(const Snapshot& snapshot, int steps);
  Plan fall_back(const Snapshot& snapshot, int steps, const std::string& reason);

  PeerChannel& channel_;
  ExternalStrategyOptions options_;
  std::function<void(FallbackNotice)> notice_;
  const char* name_ = "external";
};

// The protocol's player messages, exposed for tests and for the peers' documentation.
// The `decide` message of a snapshot (one line of JSON).
std::string decide_message(const Snapshot& snapshot, int steps);
// Parses and validates a `plan` reply for that snapshot: throws PeerError naming `peer` and the
// field. Returns nullopt for a stale plan (one whose k is an earlier decision's, late after its
// timeout), which the caller skips.
std::optional<Plan> parse_plan_reply(const std::string& line, const Snapshot& snapshot, int steps,
                                     const std::string& peer);

// A peer's text made safe for a message and a trace line: printable ASCII, a backslash as \\ and
// any other byte as \xNN (a peer may send any bytes; the trace must stay valid UTF-8), at most
// `max` bytes and then "..." if some was left out, an escape never cut. Reversible: each unclipped
// output is the quoting of one input only.
std::string printable(const std::string& text, std::size_t max = 200);
// A message that already quotes peer text (through printable) clipped to `max` bytes (then "...",
// as printable): printable ASCII and backslashes kept as they are, so quoted text is not quoted
// twice.
std::string clip_message(const std::string& text, std::size_t max);

}  // namespace jamsim

// The recorder: turns the events of a run into the JSON Lines trace (docs/trace.md) and the CSV
// series, and computes the end-of-run summary. It only listens; it never changes the run.
#pragma once

#include <algorithm>
#include <array>
#include <cstdint>
#include <deque>
#include <optional>
#include <string>
#include <vector>

#include "agents/process/events.hpp"
#include "agents/process/phase.hpp"
#include "app/cosim/peer_events.hpp"
#include "app/scenario/scenario.hpp"
#include "app/trace/line_writer.hpp"
#include "players/process/events.hpp"
#include "sim/kernel.hpp"

namespace jamsim {

// The recorder's own timer: write the step record once the step has settled.
struct MeasureDue {};

// A step of the summary window at which the attacker strongly jammed less than every edge.
struct StrongGap {
  Step k = 0;
  EdgeSet strong;  // what it strongly jammed then
};

// Everything here is computed as the run goes, with or without a trace, and equals what the
// trace gives (docs/studies.md, "Metrics"); the trace itself records only part of it.
struct RunSummary {
  Step steps = 0;
  std::vector<std::vector<int>> clusters;      // components of the recent union graph
  std::vector<std::vector<int>> state_groups;  // agents with equal final states
  double cluster_tol = 0.0;                    // the tolerance of the state groups
  State x_final;
  std::array<double, 2> spent{};
  double wasted_defender = 0.0;
  std::array<int, 2> decisions{};
  std::array<std::uint64_t, 2> nodes{};  // planner nodes summed over each player's decisions
  // The first step k from which X[k+1] is one state group at every step to the end; empty when
  // the last step's states are not one group (or no step ran).
  std::optional<Step> consensus_step;
  std::optional<double> z_final;  // z of the last step; empty when no step ran
  double utility_attacker = 0.0;  // the attacker's stage payoffs a z_k - b c_k, summed in order
  // The summary window as the run covered it (the last min(window, steps) steps), what
  // `jamsim analyze` judges the theory's results by (app/analyze/judge.hpp).
  Step window_length = 0;
  double window_spent_attacker = 0.0;   // the attacker's spending over it
  std::optional<StrongGap> strong_gap;  // its first step without every edge strongly jammed
  std::string error;                    // empty when the run completed
};

struct TraceHeader {
  std::string command;  // the command line, as typed
};

class Recorder final : public Process {
 public:
  // Writers may be null (no trace / no series). The scenario outlives the recorder.
  Recorder(const Scenario& scenario, Step steps, TraceHeader header, LineWriter* trace,
           LineWriter* series);

  std::string name() const override { return "recorder"; }
  void attach(Kernel& kernel);
  void start(Kernel& kernel) override;
  void handle(const Event& event, Kernel& kernel) override;
  void finish(Kernel& kernel) override;

  const RunSummary& summary() const { return summary_; }
  // How many steps' sets the recorder holds for the summary: at most window + 1 however long the
  // run (its memory is O(window (n + m)), not O(steps m)).
  std::size_t retained_steps() const { return std::max(active_history_.size(), recent_.size()); }

 private:
  struct StepRecord {
    Action attack;
    Action defence;
    std::array<double, 2> spent{};
    std::array<double, 2> supply{};
    double wasted = 0.0;
    EdgeSet active;
    double z = 0.0;
    double c = 0.0;
    int components = 0;
  };
  // What the summary keeps of a recent step: the window's spending and strong jams.
  struct RecentStep {
    Step k = 0;
    double spent_attacker = 0.0;
    EdgeSet strong;
  };
  void write(const std::string& line);
  void write_step(Step k);
  void write_decision(const DecisionMade& decision);
  void write_peer(Step k, const PeerEvent& peer);
  void write_header();
  void track_step(Step k);
  void summarise_window();

  const Scenario& scenario_;
  Step steps_;
  TraceHeader header_;
  LineWriter* trace_;
  LineWriter* series_;
  ProcessId id_ = kBroadcast;
  StepRecord current_;
  std::array<double, 2> spent_{};
  std::array<double, 2> supply_{};
  double wasted_ = 0.0;
  State x_;
  std::deque<EdgeSet> active_history_;  // the last window steps' active sets
  std::deque<RecentStep> recent_;       // the last window + 1 steps
  Step window_;
  double cluster_tol_;
  Step completed_ = 0;
  RunSummary summary_;
};

// Hex SHA-1 of a text, as the trace header records the scenario.
std::string sha1_hex(const std::string& text);
// Summary window: the scenario's, or max(lcm(T^A, T^D), 10) (period 1 for non-periodic players).
Step summary_window(const Scenario& scenario);

}  // namespace jamsim

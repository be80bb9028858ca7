// The recorder: turns the events of a run into the JSON Lines trace (docs/trace.md) and the CSV
// series, and computes the end-of-run summary. It only listens; it never changes the run.
#pragma once

#include <array>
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

struct RunSummary {
  Step steps = 0;
  std::vector<std::vector<int>> clusters;      // components of the recent union graph
  std::vector<std::vector<int>> state_groups;  // agents with equal final states
  State x_final;
  std::array<double, 2> spent{};
  double wasted_defender = 0.0;
  std::array<int, 2> decisions{};
  std::string error;  // empty when the run completed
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

 private:
  struct StepRecord {
    Action attack;
    Action defence;
    std::array<double, 2> spent{};
    std::array<double, 2> supply{};
    double wasted = 0.0;
    Mask active = 0;
    double z = 0.0;
    double c = 0.0;
    int components = 0;
  };
  void write(const std::string& line);
  void write_step(Step k);
  void write_header();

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
  std::vector<Mask> active_history_;
  Step completed_ = 0;
  RunSummary summary_;
};

// Hex SHA-1 of a text, as the trace header records the scenario.
std::string sha1_hex(const std::string& text);
// Summary window: the scenario's, or max(lcm(T^A, T^D), 10) (period 1 for non-periodic players).
Step summary_window(const Scenario& scenario);

}  // namespace jamsim

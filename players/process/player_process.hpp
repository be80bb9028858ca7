// The attacker and defender processes. Each keeps its own view of the world, built only from the
// events it receives (the swarm's state, the opponent's actions and announced decisions), its
// energy account, its schedule and its commitments; at a decision it hands a Snapshot of that
// view to its strategy and commits to the returned plan, open loop, until its next decision.
#pragma once

#include <map>
#include <memory>
#include <optional>

#include <spdlog/spdlog.h>

#include "agents/process/events.hpp"
#include "agents/process/phase.hpp"
#include "players/energy.hpp"
#include "players/process/events.hpp"
#include "players/snapshot.hpp"
#include "sim/kernel.hpp"

namespace jamsim {

class PlayerProcess : public Process {
 public:
  PlayerProcess(Role role, std::shared_ptr<const GameSpec> spec, State x0,
                std::unique_ptr<Strategy> strategy, bool timings);

  std::string name() const override { return to_string(role_); }
  void attach(Kernel& kernel);
  void start(Kernel& kernel) override;
  void handle(const Event& event, Kernel& kernel) override;

  // Decisions are logged at debug level; without a logger nothing is logged.
  void set_logger(std::shared_ptr<spdlog::logger> log) { log_ = std::move(log); }
  Role role() const { return role_; }
  const EnergyAccount& account() const { return account_; }

 protected:
  // Role-specific part of applying the action of step k: link-layer events and waste.
  virtual void apply(const Action& action, Step k, Kernel& kernel) = 0;

  const GameSpec& game() const { return *spec_; }
  ProcessId id() const { return id_; }
  Phase act_phase() const {
    return role_ == Role::attacker ? Phase::attacker_act : Phase::defender_act;
  }
  EnergyAccount& account() { return account_; }
  // The attacker's action of the current step, as this process last saw it.
  const std::optional<Action>& attacker_now() const { return attacker_now_; }

 private:
  Phase decide_phase() const {
    return role_ == Role::attacker ? Phase::attacker_decide : Phase::defender_decide;
  }
  void decide(Step k, Kernel& kernel);
  void act(Step k, Kernel& kernel);
  Snapshot snapshot(Step k) const;
  void check_plan(const Plan& plan, Step k, std::size_t steps) const;

  Role role_;
  std::shared_ptr<const GameSpec> spec_;
  std::unique_ptr<Strategy> strategy_;
  bool timings_;
  std::shared_ptr<spdlog::logger> log_;
  EnergyAccount account_;
  ProcessId id_ = kBroadcast;

  State x_;                          // X[k] at the start of the current step
  double opponent_spent_ = 0.0;      // before the opponent's last action
  double opponent_last_cost_ = 0.0;  // the cost of that action
  Step opponent_last_step_ = -1;     // its step
  std::optional<Action> attacker_now_;
  std::map<Step, Action> commitments_;  // own plan, by step
  // The opponent's announced plans: step -> (decision step, action).
  std::map<Step, std::pair<Step, Action>> opponent_plan_;
};

class AttackerProcess final : public PlayerProcess {
 public:
  AttackerProcess(std::shared_ptr<const GameSpec> spec, State x0,
                  std::unique_ptr<Strategy> strategy, bool timings);

 private:
  void apply(const Action& action, Step k, Kernel& kernel) override;
  std::vector<JamLevel> level_;
};

class DefenderProcess final : public PlayerProcess {
 public:
  DefenderProcess(std::shared_ptr<const GameSpec> spec, State x0,
                  std::unique_ptr<Strategy> strategy, bool timings);

 private:
  void apply(const Action& action, Step k, Kernel& kernel) override;
  EdgeSet boosted_;
};

}  // namespace jamsim

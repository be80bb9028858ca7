// The event kernel: an object (never a global), so a test can run many simulations side by side.
// Time is an integer step; an event is ordered by its key (step, phase, sequence) only, never by
// addresses or hashes, so the same scenario always delivers the same events in the same order.
// The kernel knows no model type: payloads are type-erased and subscriptions are by type.
#pragma once

#include <cstdint>
#include <map>
#include <string>
#include <typeindex>
#include <utility>
#include <vector>

#include "sim/event.hpp"
#include "sim/process.hpp"

namespace jamsim {

class Kernel {
 public:
  // Events at steps >= end_step are never delivered: processes schedule their next step freely
  // and the run ends when the clock would pass the last step.
  explicit Kernel(Step end_step) : end_step_(end_step) {}
  Kernel(const Kernel&) = delete;
  Kernel& operator=(const Kernel&) = delete;

  // The kernel does not own processes; their owner outlives the run. Processes start, and
  // subscribers of one payload type receive it, in the order they were added.
  ProcessId add(Process& process);
  template <class T>
  void subscribe(ProcessId who) {
    subscriptions_[std::type_index(typeid(T))].push_back(who);
  }

  template <class T>
  void send(ProcessId from, ProcessId to, Step step, PhaseRank phase, T payload) {
    schedule(from, to, step, phase, std::any(std::move(payload)));
  }
  template <PhaseEnum P, class T>
  void send(ProcessId from, ProcessId to, Step step, P phase, T payload) {
    send(from, to, step, static_cast<PhaseRank>(phase), std::move(payload));
  }
  template <class P, class T>
  void publish(ProcessId from, Step step, P phase, T payload) {
    send(from, kBroadcast, step, phase, std::move(payload));
  }

  // Starts every process, delivers events in key order, then finishes every process. If a
  // start() or a handler throws, every process still finishes before the error goes on.
  void run();

  Step end_step() const { return end_step_; }
  Step now() const { return current_.step; }
  PhaseRank phase() const { return current_.phase; }
  std::uint64_t delivered() const { return delivered_; }
  // Set when a start() or a handler threw: what it said. Processes read it in finish().
  const std::string& failure() const { return failure_; }

 private:
  void schedule(ProcessId from, ProcessId to, Step step, PhaseRank phase, std::any payload);
  void deliver(const Event& event);
  void loop();
  void finish_all();
  // Records the failure and lets every process finish before the exception goes on.
  void fail(std::string what);

  Step end_step_;
  std::vector<Process*> processes_;
  std::map<std::type_index, std::vector<ProcessId>> subscriptions_;
  std::vector<Event> queue_;  // a binary heap on Later
  std::uint64_t next_seq_ = 0;
  std::uint64_t delivered_ = 0;
  EventKey current_{};
  bool running_ = false;
  std::string failure_;
};

}  // namespace jamsim

// The event kernel: an object (never a global), so a test can run many simulations side by side.
// Time is an integer step; an event is ordered by its key (step, phase, sequence) only, never by
// addresses or hashes, so the same scenario always delivers the same events in the same order.
#pragma once

#include <cstdint>
#include <queue>
#include <stdexcept>
#include <string>
#include <vector>

#include "sim/events.hpp"

namespace jamsim {

// The phases of one step, MODEL.md section 5; their numeric order is their delivery order.
enum class Phase : unsigned char {
  attacker_decide = 1,
  attacker_act = 2,
  defender_decide = 3,
  defender_act = 4,
  settle = 5,
  measure = 6,
};

using ProcessId = int;
inline constexpr ProcessId kBroadcast = -1;

// Ordering invariants:
//  - keys compare lexicographically on (step, phase, seq);
//  - seq is the kernel's counter at scheduling time, unique per kernel, so no two events tie;
//  - an event scheduled while another is delivered gets a larger seq, so within one
//    (step, phase) events run in the order they were scheduled (a causal, FIFO order);
//  - an event may not be scheduled before the key being delivered (no time travel).
struct EventKey {
  Step step = 0;
  Phase phase = Phase::attacker_decide;
  std::uint64_t seq = 0;
  friend bool operator<(const EventKey& a, const EventKey& b) {
    if (a.step != b.step) return a.step < b.step;
    if (a.phase != b.phase) return a.phase < b.phase;
    return a.seq < b.seq;
  }
};

struct Event {
  EventKey key;
  ProcessId source = kBroadcast;
  ProcessId target = kBroadcast;  // kBroadcast: every subscriber of the payload's type
  Payload payload;
};

class Kernel;

// A process owns plain state and reacts to events; it reaches other processes only by events.
class Process {
 public:
  virtual ~Process() = default;
  virtual std::string name() const = 0;
  // Called once before the first event: schedule the first timers here.
  virtual void start(Kernel&) {}
  virtual void handle(const Event& event, Kernel& kernel) = 0;
  // Called once after the last event (normal end or after an error).
  virtual void finish(Kernel&) {}
};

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
    subscriptions_[Payload(T{}).index()].push_back(who);
  }

  void send(ProcessId from, ProcessId to, Step step, Phase phase, Payload payload);
  void publish(ProcessId from, Step step, Phase phase, Payload payload) {
    send(from, kBroadcast, step, phase, std::move(payload));
  }

  // Starts every process, delivers events in key order, then finishes every process.
  void run();

  Step end_step() const { return end_step_; }
  Step now() const { return current_.step; }
  Phase phase() const { return current_.phase; }
  std::uint64_t delivered() const { return delivered_; }
  // Set when a handler threw: what it said. Processes read it in finish().
  const std::string& failure() const { return failure_; }

 private:
  // Records the failure and lets every process finish before the exception goes on.
  void fail(std::string what);
  struct Later {
    bool operator()(const Event& a, const Event& b) const { return b.key < a.key; }
  };
  void deliver(const Event& event);

  Step end_step_;
  std::vector<Process*> processes_;
  std::vector<std::vector<ProcessId>> subscriptions_ =
      std::vector<std::vector<ProcessId>>(std::variant_size_v<Payload>);
  std::priority_queue<Event, std::vector<Event>, Later> queue_;
  std::uint64_t next_seq_ = 0;
  std::uint64_t delivered_ = 0;
  EventKey current_{};
  bool running_ = false;
  std::string failure_;
};

}  // namespace jamsim

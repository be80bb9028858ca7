// An event: a key that orders it, who sent it, who receives it, and a payload of any type the
// model defines. The kernel never names a payload type: processes subscribe to the types they
// want and read a payload back with as<T>().
#pragma once

#include <any>
#include <cstdint>
#include <type_traits>
#include <typeindex>
#include <utility>

#include "sim/step.hpp"

namespace jamsim {

// A phase is a rank within a step; the model defines what each rank means (its own enum with
// std::uint8_t underlying values) and the kernel only compares them.
using PhaseRank = std::uint8_t;
template <class P>
concept PhaseEnum = std::is_enum_v<P> && std::is_same_v<std::underlying_type_t<P>, PhaseRank>;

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
  PhaseRank phase = 0;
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
  std::any payload;

  // The payload if it is a T, else null.
  template <class T>
  const T* as() const {
    return std::any_cast<T>(&payload);
  }
  std::type_index type() const { return std::type_index(payload.type()); }
};

// Calls f with the payload if it is one of Ts (the first that matches); says whether one did.
template <class... Ts, class F>
bool dispatch(const Event& event, F&& f) {
  return ([&] {
    if (const Ts* p = event.as<Ts>()) {
      f(*p);
      return true;
    }
    return false;
  }() || ...);
}

}  // namespace jamsim

// A process owns plain state and reacts to events; it reaches other processes only by events.
#pragma once

#include <string>

#include "sim/event.hpp"

namespace jamsim {

class Kernel;

class Process {
 public:
  virtual ~Process() = default;
  virtual std::string name() const = 0;
  // Called once before the first event: schedule the first timers here.
  virtual void start(Kernel&) {}
  virtual void handle(const Event& event, Kernel& kernel) = 0;
  // Called once after the last event (normal end, or after an error, also one thrown by a
  // start()): every process that was added finishes.
  virtual void finish(Kernel&) {}
};

}  // namespace jamsim

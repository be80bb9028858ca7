#include "sim/kernel.hpp"

#include <algorithm>
#include <stdexcept>

namespace jamsim {
namespace {

struct Later {
  bool operator()(const Event& a, const Event& b) const { return b.key < a.key; }
};

}  // namespace

ProcessId Kernel::add(Process& process) {
  processes_.push_back(&process);
  return static_cast<ProcessId>(processes_.size() - 1);
}

void Kernel::schedule(ProcessId from, ProcessId to, Step step, PhaseRank phase, std::any payload) {
  const EventKey key{step, phase, next_seq_++};
  if (running_ && key < current_)
    throw std::logic_error("event scheduled before the event being delivered (step " +
                           std::to_string(step) + ")");
  if (to != kBroadcast && (to < 0 || static_cast<std::size_t>(to) >= processes_.size()))
    throw std::logic_error("event sent to an unknown process");
  if (step >= end_step_) return;  // past the end of the run: never delivered
  queue_.push_back(Event{key, from, to, std::move(payload)});
  std::push_heap(queue_.begin(), queue_.end(), Later{});
}

void Kernel::deliver(const Event& event) {
  ++delivered_;
  if (event.target != kBroadcast) {
    processes_[static_cast<std::size_t>(event.target)]->handle(event, *this);
    return;
  }
  const auto subscribers = subscriptions_.find(event.type());
  if (subscribers == subscriptions_.end()) return;
  for (const ProcessId who : subscribers->second)
    processes_[static_cast<std::size_t>(who)]->handle(event, *this);
}

void Kernel::loop() {
  for (Process* p : processes_) p->start(*this);
  running_ = true;
  while (!queue_.empty()) {
    std::pop_heap(queue_.begin(), queue_.end(), Later{});
    const Event event = std::move(queue_.back());
    queue_.pop_back();
    current_ = event.key;
    deliver(event);
  }
}

void Kernel::finish_all() {
  running_ = false;
  for (Process* p : processes_) p->finish(*this);
}

void Kernel::fail(std::string what) {
  failure_ = std::move(what);
  finish_all();
}

void Kernel::run() {
  try {
    loop();
  } catch (const std::exception& error) {
    // The processes still finish (the recorder closes the trace with the failure and the
    // summary so far) before the error goes on to the caller.
    fail(error.what());
    throw;
  } catch (...) {
    // Not a std::exception (a library's own type, say): the trace is closed all the same.
    fail("unknown error (not a std::exception)");
    throw;
  }
  finish_all();
}

}  // namespace jamsim

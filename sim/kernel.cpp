#include "sim/kernel.hpp"

namespace jamsim {

ProcessId Kernel::add(Process& process) {
  processes_.push_back(&process);
  return static_cast<ProcessId>(processes_.size() - 1);
}

void Kernel::send(ProcessId from, ProcessId to, Step step, Phase phase, Payload payload) {
  const EventKey key{step, phase, next_seq_++};
  if (running_ && key < current_)
    throw std::logic_error("event scheduled before the event being delivered (step " +
                           std::to_string(step) + ")");
  if (to != kBroadcast && (to < 0 || static_cast<std::size_t>(to) >= processes_.size()))
    throw std::logic_error("event sent to an unknown process");
  if (step >= end_step_) return;  // past the end of the run: never delivered
  queue_.push(Event{key, from, to, std::move(payload)});
}

void Kernel::deliver(const Event& event) {
  ++delivered_;
  if (event.target != kBroadcast) {
    processes_[static_cast<std::size_t>(event.target)]->handle(event, *this);
    return;
  }
  for (const ProcessId who : subscriptions_[event.payload.index()])
    processes_[static_cast<std::size_t>(who)]->handle(event, *this);
}

void Kernel::fail(std::string what) {
  failure_ = std::move(what);
  running_ = false;
  for (Process* p : processes_) p->finish(*this);
}

void Kernel::run() {
  for (Process* p : processes_) p->start(*this);
  running_ = true;
  try {
    while (!queue_.empty()) {
      Event event = queue_.top();
      queue_.pop();
      current_ = event.key;
      deliver(event);
    }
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
  running_ = false;
  for (Process* p : processes_) p->finish(*this);
}

}  // namespace jamsim

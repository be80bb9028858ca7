// The base of every error jamsim reports to its user. It carries what kind of failure it is, and
// the application maps that kind to an exit status in one place (app/errors/exit_status.hpp), so
// a new error type chooses a kind and never an exit code. It sits in the players' core because
// the planner and the peer protocol, the lowest code that throws one, live here.
#pragma once

#include <stdexcept>
#include <string>

namespace jamsim {

enum class ErrorKind {
  bad_input,   // the input was refused before anything was written
  run_failed,  // the run started and stopped on an error; its trace is kept
};

class Error : public std::runtime_error {
 public:
  Error(const std::string& what, ErrorKind kind) : std::runtime_error(what), kind_(kind) {}
  ErrorKind kind() const { return kind_; }

 private:
  ErrorKind kind_;
};

}  // namespace jamsim

// Bad input is reported as an InputError naming the file, the line, the column and the key path;
// the command line prints what() and exits with status 2 before anything is written.
#pragma once

#include <string>

#include "players/error.hpp"

namespace jamsim {

// What kind of mistake an InputError reports, for callers that treat some differently (a study
// refuses a key path the scenario does not have or a value of the wrong type for its key, and
// leaves a value out of range to the run): the YAML itself, a key the schema does not have, a
// value of the wrong type for its key, or a value of the right type that is not allowed.
enum class InputProblem { syntax, unknown_key, wrong_type, bad_value };

class InputError : public Error {
 public:
  // line and column are 1-based; 0 means unknown (the file as a whole).
  InputError(std::string file, int line, int column, std::string key, std::string message,
             InputProblem problem = InputProblem::bad_value)
      : Error(format(file, line, column, key, message), ErrorKind::bad_input),
        file_(std::move(file)),
        line_(line),
        column_(column),
        key_(std::move(key)),
        message_(std::move(message)),
        problem_(problem) {}

  const std::string& file() const { return file_; }
  int line() const { return line_; }
  int column() const { return column_; }
  const std::string& key() const { return key_; }
  const std::string& message() const { return message_; }
  InputProblem problem() const { return problem_; }

 private:
  static std::string format(const std::string& file, int line, int column, const std::string& key,
                            const std::string& message) {
    std::string out = file;
    if (line > 0) out += ":" + std::to_string(line) + ":" + std::to_string(column);
    out += ": ";
    if (!key.empty()) out += key + ": ";
    return out + message;
  }

  std::string file_;
  int line_;
  int column_;
  std::string key_;
  std::string message_;
  InputProblem problem_;
};

}  // namespace jamsim

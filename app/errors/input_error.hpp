// Bad input is reported as an InputError naming the file, the line, the column and the key path;
// the command line prints what() and exits with status 2 before anything is written.
#pragma once

#include <string>

#include "players/error.hpp"

namespace jamsim {

// What kind of mistake the input holds, for callers that treat them differently: a study tells a
// value of the wrong type in its own file (syntax, unknown_key, wrong_type) from a point whose
// resolved scenario breaks a range or cross-key rule (bad_value), an invalid run.
enum class InputProblem {
  syntax,       // not readable YAML (or not UTF-8, or a key given twice)
  unknown_key,  // a key the schema does not have
  wrong_type,   // not a number, not an integer, not a list or map, not a word of the set, ...
  bad_value,    // the right type, but out of range or against another key
};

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
    // Appended piece by piece: GCC 12 warns falsely (-Wrestrict) on ":" + std::to_string(...)
    // once the line is a known constant.
    if (line > 0) {
      out += ':';
      out += std::to_string(line);
      out += ':';
      out += std::to_string(column);
    }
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

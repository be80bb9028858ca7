// Reading a jamsim trace (docs/trace.md) back, one checked record at a time. `jamsim trace` and
// `jamsim analyze --trace` both read through here, so the same bad line gets the same message and
// the same exit status (2) in both, and neither can be crashed or made to use unbounded memory.
#pragma once

#include <cstddef>
#include <cstdint>
#include <memory>
#include <nlohmann/json.hpp>
#include <optional>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

#include "players/error.hpp"

namespace jamsim {

// Bad trace input: what() is "FILE:LINE: FIELD: message" (LINE and FIELD when known).
class TraceInputError : public Error {
 public:
  explicit TraceInputError(const std::string& what) : Error(what, ErrorKind::bad_input) {}
};

// A line longer than this is refused: it bounds the memory a read takes (a line made only of
// empty lists takes about 30 times its length to parse, one of numbers about 5 times). jamsim's own
// lines hold one state, one plan or the header: far less, unless a plan commits to 200,000 steps.
inline constexpr std::size_t kTraceMaxLineBytes = std::size_t{8} << 20;
// Deeper nesting is refused while parsing: jamsim writes at most 5 levels, and copying or
// comparing a value recurses once per level.
inline constexpr int kTraceMaxDepth = 64;
// The format this jamsim writes and reads. A header without `format` is format 1.
inline constexpr std::int64_t kTraceFormat = 1;

// One record: its line, the text as written, and the parsed object. Every documented field that
// is present has been checked for its type (docs/trace.md), so the accessors only look up.
class TraceRecord {
 public:
  using Json = nlohmann::ordered_json;
  TraceRecord(std::string where, int line, std::string text, Json value);

  int line() const { return line_; }
  const std::string& text() const { return text_; }
  const std::string& type() const { return type_; }
  const Json& json() const { return value_; }
  bool has(const std::string& field) const { return value_.contains(field); }

  // Required fields: a missing one is bad input naming the field.
  const Json& at(const std::string& field) const;
  std::int64_t integer(const std::string& field) const;
  double number(const std::string& field) const;
  // Optional fields: the fallback when absent.
  std::int64_t integer_or(const std::string& field, std::int64_t fallback) const;
  std::uint64_t count_or(const std::string& field, std::uint64_t fallback) const;
  double number_or(const std::string& field, double fallback) const;
  std::string string_or(const std::string& field, const std::string& fallback) const;
  bool boolean_or(const std::string& field, bool fallback) const;

  // Bad input at this record: throws TraceInputError "FILE:LINE: FIELD: message".
  [[noreturn]] void fail(const std::string& field, const std::string& message) const;

 private:
  std::string where_;  // "FILE:LINE"
  int line_;
  std::string text_;
  Json value_;
  std::string type_;
};

// Reads a trace's records in order. The first record must be a header of a format this jamsim
// knows; a last line cut off by a kill ends the reading with a warning instead of an error.
class TraceReader {
 public:
  // Throws TraceInputError when the path cannot be read or is a directory.
  explicit TraceReader(const std::string& path);
  ~TraceReader();
  TraceReader(const TraceReader&) = delete;
  TraceReader& operator=(const TraceReader&) = delete;

  // The next record, or nullopt at the end. Throws TraceInputError on a bad line.
  std::optional<TraceRecord> next();
  // At the end: how the trace ends when a run did not finish writing it (a torn last line, no
  // summary line), as "FILE: warning: ..." lines for stderr. Empty for a complete trace.
  const std::vector<std::string>& warnings() const { return warnings_; }
  // The number of the torn last line that warnings() reports, if there was one.
  std::optional<int> cut_off_line() const { return cut_off_line_; }

 private:
  class Lines;
  std::optional<TraceRecord> record(int number, std::string text, bool terminated);
  void at_end(int last_line);

  std::string path_;
  std::unique_ptr<Lines> lines_;
  bool seen_header_ = false;
  bool ended_ = false;
  bool seen_summary_ = false;
  std::optional<std::int64_t> last_step_;
  int last_record_line_ = 0;
  std::vector<std::string> warnings_;
  std::optional<int> cut_off_line_;
};

}  // namespace jamsim

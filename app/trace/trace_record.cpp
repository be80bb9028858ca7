#include "app/trace/trace_record.hpp"

#include <fcntl.h>
#include <fmt/format.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cmath>
#include <cstring>
#include <limits>
#include <utility>

namespace jamsim {
namespace {

using Json = TraceRecord::Json;

// What a documented field holds (docs/trace.md). A field of a record type not listed here, or of
// a type this jamsim does not know, is passed through unchecked: readers only look at these.
enum class Kind { integer, count, number, string, boolean, array, object, integers };

struct Field {
  const char* type;  // nullptr: every record type
  const char* name;
  Kind kind;
};

constexpr Field kFields[] = {
    {nullptr, "k", Kind::integer},
    {"header", "format", Kind::integer},
    {"header", "jamsim", Kind::string},
    {"header", "scenario", Kind::string},
    {"header", "scenario_path", Kind::string},
    {"header", "scenario_sha1", Kind::string},
    {"header", "command", Kind::string},
    {"header", "steps", Kind::integer},
    {"header", "agents", Kind::integer},
    {"header", "edges", Kind::array},
    {"header", "dim", Kind::integer},
    {"header", "x0", Kind::array},
    {"header", "weights", Kind::array},
    {"header", "positions", Kind::array},
    {"header", "generated", Kind::object},
    {"header", "mode", Kind::string},
    {"header", "link", Kind::string},
    {"header", "attacker", Kind::object},
    {"header", "defender", Kind::object},
    {"decision", "player", Kind::string},
    {"decision", "strategy", Kind::string},
    {"decision", "window", Kind::integers},
    {"decision", "commit", Kind::integers},
    {"decision", "plan", Kind::array},
    {"decision", "expected", Kind::array},
    {"decision", "value", Kind::number},
    {"decision", "nodes", Kind::count},
    {"decision", "method", Kind::string},
    {"decision", "moves", Kind::count},
    {"decision", "elapsed_ms", Kind::number},
    {"jam", "edge", Kind::integer},
    {"jam", "level", Kind::string},
    {"jam", "power", Kind::number},
    {"recover", "edge", Kind::integer},
    {"recover", "boost", Kind::boolean},
    {"recover", "power", Kind::number},
    {"step", "normal", Kind::integers},
    {"step", "strong", Kind::integers},
    {"step", "normal_nodes", Kind::integers},
    {"step", "strong_nodes", Kind::integers},
    {"step", "recover", Kind::integers},
    {"step", "active", Kind::integers},
    {"step", "down", Kind::integers},
    {"step", "x", Kind::array},
    {"step", "z", Kind::number},
    {"step", "c", Kind::number},
    {"step", "components", Kind::integer},
    {"step", "spent_A", Kind::number},
    {"step", "spent_D", Kind::number},
    {"step", "supply_A", Kind::number},
    {"step", "supply_D", Kind::number},
    {"step", "wasted_D", Kind::number},
    {"peer", "peer", Kind::string},
    {"peer", "event", Kind::string},
    {"peer", "name", Kind::string},
    {"peer", "endpoint", Kind::string},
    {"peer", "fallback", Kind::string},
    {"peer", "reason", Kind::string},
    {"error", "message", Kind::string},
    {"summary", "steps", Kind::integer},
    {"summary", "complete", Kind::boolean},
    {"summary", "window", Kind::integer},
    {"summary", "clusters", Kind::integer},
    {"summary", "cluster_members", Kind::array},
    {"summary", "state_groups", Kind::integer},
    {"summary", "state_group_members", Kind::array},
    {"summary", "cluster_tol", Kind::number},
    {"summary", "x_final", Kind::array},
    {"summary", "spent_A", Kind::number},
    {"summary", "spent_D", Kind::number},
    {"summary", "wasted_D", Kind::number},
    {"summary", "decisions", Kind::object},
};

// Messages quote what they read, cut short: a bad token may be megabytes long.
std::string shortened(std::string text) {
  constexpr std::size_t kMax = 120;
  if (text.size() > kMax) text = text.substr(0, kMax) + "...";
  return text;
}

std::string described(const Json& v) {
  // An integer beyond 64 bits is read as floating point: say so rather than show 1e+20.
  if (v.is_number_float() && std::abs(v.get<double>()) >= 0x1p63 &&
      v.get<double>() == std::floor(v.get<double>()))
    return "an integer beyond 64 bits";
  if (v.is_number()) return "the number " + shortened(v.dump());
  return std::string("a ") + v.type_name();
}

// A 64-bit signed integer: nlohmann reads non-negative integers as unsigned and integers beyond
// 64 bits as floating point, so both are checked.
bool is_int64(const Json& v) {
  if (v.is_number_unsigned())
    return v.get<std::uint64_t>() <=
           static_cast<std::uint64_t>(std::numeric_limits<std::int64_t>::max());
  return v.is_number_integer();
}

// Empty when the value has the kind, else what was expected.
std::string mismatch(const Json& v, Kind kind) {
  switch (kind) {
    case Kind::integer:
      return is_int64(v) ? "" : "a 64-bit integer";
    case Kind::count:
      return v.is_number_unsigned() ? "" : "a count (an integer from 0 to 2^64 - 1)";
    case Kind::number:
      return v.is_number() ? "" : "a number";
    case Kind::string:
      return v.is_string() ? "" : "a string";
    case Kind::boolean:
      return v.is_boolean() ? "" : "true or false";
    case Kind::array:
      return v.is_array() ? "" : "a list";
    case Kind::object:
      return v.is_object() ? "" : "an object";
    case Kind::integers:
      if (!v.is_array()) return "a list of 64-bit integers";
      for (const Json& item : v)
        if (!is_int64(item)) return "a list of 64-bit integers";
      return "";
  }
  return "";
}

// nlohmann's messages start with "[json.exception.parse_error.101] ": the id helps nobody here.
std::string without_id(const std::string& what) {
  const auto end = what.find("] ");
  return shortened(end == std::string::npos ? what : what.substr(end + 2));
}

struct TooDeep {};

// Parses one line with a callback that bounds the nesting as it goes and remembers the key being
// read, so that an error names the field. Throws TraceInputError on any error.
Json parse_naming_the_field(const std::string& where, const std::string& text, bool first) {
  std::string key;
  auto bound = [&key](int depth, Json::parse_event_t event, Json& parsed) {
    if (event == Json::parse_event_t::key && parsed.is_string()) key = parsed.get<std::string>();
    if (depth >= kTraceMaxDepth) throw TooDeep{};
    return true;
  };
  try {
    return Json::parse(text, bound);
  } catch (const TooDeep&) {
    throw TraceInputError(fmt::format("{}: {}values nest deeper than {} levels", where,
                                      key.empty() ? "" : shortened(key) + ": ", kTraceMaxDepth));
  } catch (const Json::out_of_range& e) {
    // Number overflow: the key just read is the field whose value it is.
    throw TraceInputError(fmt::format("{}: {}{}", where, key.empty() ? "" : shortened(key) + ": ",
                                      without_id(e.what())));
  } catch (const Json::exception& e) {
    throw TraceInputError(fmt::format(
        "{}: {}not valid JSON{}: {}", where, first ? "not a jamsim trace: " : "",
        key.empty() ? "" : " (after field " + shortened(key) + ")", without_id(e.what())));
  }
}

// Whether a line nests at most kTraceMaxDepth deep, by a scan that skips strings: exact for valid
// JSON, which is all that the plain parse after it accepts.
bool nesting_within_bound(const std::string& text) {
  int depth = 0;
  bool in_string = false;
  for (std::size_t i = 0; i < text.size(); ++i) {
    const char c = text[i];
    if (in_string) {
      if (c == '\\') ++i;
      in_string = c != '"';
    } else if (c == '"') {
      in_string = true;
    } else if (c == '[' || c == '{') {
      if (++depth >= kTraceMaxDepth + 1) return false;
    } else if (c == ']' || c == '}') {
      --depth;
    }
  }
  return true;
}

// Parses one line, bounding its nesting before a deep value can be built (copying or comparing
// one recurses once per level). The plain parse is the fast path (a parse with a callback takes
// about twice as long); any failure is parsed again to name the field.
Json parse_line(const std::string& where, const std::string& text, bool first) {
  if (nesting_within_bound(text)) {
    try {
      return Json::parse(text);
    } catch (const Json::exception&) {
      // Reported below, with the field.
    }
  }
  return parse_naming_the_field(where, text, first);
}

}  // namespace

// ---------------------------------------------------------------------------------------------

TraceRecord::TraceRecord(std::string where, int line, std::string text, Json value)
    : where_(std::move(where)), line_(line), text_(std::move(text)), value_(std::move(value)) {
  if (!value_.is_object() || !value_.contains("type") || !value_["type"].is_string())
    throw TraceInputError(where_ + ": a trace event needs a string \"type\"");
  type_ = value_["type"].get<std::string>();
  for (const Field& f : kFields) {
    if ((f.type != nullptr && type_ != f.type) || !value_.contains(f.name)) continue;
    const std::string expected = mismatch(value_[f.name], f.kind);
    if (!expected.empty())
      fail(f.name, "expected " + expected + ", got " + described(value_[f.name]));
  }
}

void TraceRecord::fail(const std::string& field, const std::string& message) const {
  throw TraceInputError(
      fmt::format("{}: {}{}", where_, field.empty() ? "" : shortened(field) + ": ", message));
}

const Json& TraceRecord::at(const std::string& field) const {
  if (!value_.contains(field)) fail(field, "missing from the " + type_ + " record");
  return value_[field];
}

std::int64_t TraceRecord::integer(const std::string& field) const {
  const Json& v = at(field);
  if (!is_int64(v)) fail(field, "expected a 64-bit integer, got " + described(v));
  return v.get<std::int64_t>();
}

double TraceRecord::number(const std::string& field) const {
  const Json& v = at(field);
  if (!v.is_number()) fail(field, "expected a number, got " + described(v));
  return v.get<double>();
}

std::int64_t TraceRecord::integer_or(const std::string& field, std::int64_t fallback) const {
  return has(field) ? integer(field) : fallback;
}

std::uint64_t TraceRecord::count_or(const std::string& field, std::uint64_t fallback) const {
  if (!has(field)) return fallback;
  const Json& v = value_[field];
  if (!v.is_number_unsigned()) fail(field, "expected a count, got " + described(v));
  return v.get<std::uint64_t>();
}

double TraceRecord::number_or(const std::string& field, double fallback) const {
  return has(field) ? number(field) : fallback;
}

std::string TraceRecord::string_or(const std::string& field, const std::string& fallback) const {
  if (!has(field)) return fallback;
  const Json& v = value_[field];
  if (!v.is_string()) fail(field, "expected a string, got " + described(v));
  return v.get<std::string>();
}

bool TraceRecord::boolean_or(const std::string& field, bool fallback) const {
  if (!has(field)) return fallback;
  const Json& v = value_[field];
  if (!v.is_boolean()) fail(field, "expected true or false, got " + described(v));
  return v.get<bool>();
}

// ---------------------------------------------------------------------------------------------

// The file's lines, read in blocks so that no line can take more than kTraceMaxLineBytes.
class TraceReader::Lines {
 public:
  explicit Lines(const std::string& path) : path_(path) {
    fd_ = ::open(path.c_str(), O_RDONLY | O_CLOEXEC);
    if (fd_ < 0) throw TraceInputError(path + ": cannot read file: " + std::strerror(errno));
    struct stat st {};
    if (::fstat(fd_, &st) == 0 && S_ISDIR(st.st_mode)) {
      ::close(fd_);
      throw TraceInputError(path + ": is a directory, not a jamsim trace");
    }
  }
  ~Lines() { ::close(fd_); }
  Lines(const Lines&) = delete;
  Lines& operator=(const Lines&) = delete;

  int number() const { return number_; }

  // The next line without its newline; `terminated` is false for a last line without one.
  bool next(std::string& line, bool& terminated) {
    for (;;) {
      const std::size_t end = buffer_.find('\n', scanned_);
      if (end != std::string::npos) {
        ++number_;
        check_length(end - start_, number_);
        line.assign(buffer_, start_, end - start_);
        start_ = scanned_ = end + 1;
        terminated = true;
        return true;
      }
      scanned_ = buffer_.size();
      check_length(buffer_.size() - start_, number_ + 1);
      if (eof_) {
        if (start_ == buffer_.size()) return false;
        ++number_;
        line.assign(buffer_, start_, std::string::npos);
        start_ = scanned_ = buffer_.size();
        terminated = false;
        return true;
      }
      fill();
    }
  }

 private:
  void check_length(std::size_t length, int line) const {
    if (length > kTraceMaxLineBytes)
      throw TraceInputError(
          fmt::format("{}:{}: the line is longer than {} MiB, the limit of a trace line", path_,
                      line, kTraceMaxLineBytes >> 20));
  }

  void fill() {
    buffer_.erase(0, start_);
    scanned_ -= start_;
    start_ = 0;
    constexpr std::size_t kBlock = 1 << 16;
    const std::size_t used = buffer_.size();
    buffer_.resize(used + kBlock);
    ssize_t got = 0;
    do {
      got = ::read(fd_, buffer_.data() + used, kBlock);
    } while (got < 0 && errno == EINTR);
    if (got < 0) throw TraceInputError(path_ + ": cannot read file: " + std::strerror(errno));
    buffer_.resize(used + static_cast<std::size_t>(got));
    eof_ = got == 0;
  }

  std::string path_;
  int fd_ = -1;
  std::string buffer_;
  std::size_t start_ = 0;    // where the next line starts
  std::size_t scanned_ = 0;  // searched for a newline up to here
  bool eof_ = false;
  int number_ = 0;
};

TraceReader::TraceReader(const std::string& path)
    : path_(path), lines_(std::make_unique<Lines>(path)) {}

TraceReader::~TraceReader() = default;

std::optional<TraceRecord> TraceReader::next() {
  std::string text;
  bool terminated = true;
  while (lines_->next(text, terminated)) {
    if (text.empty()) continue;
    if (auto r = record(lines_->number(), std::move(text), terminated)) return r;
    break;  // a torn last line: the end
  }
  at_end(lines_->number());
  return std::nullopt;
}

std::optional<TraceRecord> TraceReader::record(int number, std::string text, bool terminated) {
  const std::string where = fmt::format("{}:{}", path_, number);
  Json value;
  try {
    value = parse_line(where, text, !seen_header_);
  } catch (const TraceInputError&) {
    // jamsim writes every line with its newline in one write: a last line without one that does
    // not parse is what a kill in mid-write leaves, not bad input.
    if (terminated || !seen_header_) throw;
    cut_off_line_ = number;
    warnings_.push_back(
        fmt::format("{}: warning: line {} is cut off (the run was stopped while "
                    "writing it); it is ignored",
                    path_, number));
    return std::nullopt;
  }
  TraceRecord r(where, number, std::move(text), std::move(value));
  if (!seen_header_) {
    if (r.type() != "header")
      throw TraceInputError(fmt::format(
          "{}: not a jamsim trace: a \"{}\" record before the header (the first record of a trace "
          "is its header)",
          where, shortened(r.type())));
    const std::int64_t format = r.integer_or("format", 1);
    if (format < 1) r.fail("format", "must be at least 1");
    if (format > kTraceFormat)
      r.fail("format", fmt::format("the trace is in format {}, newer than this jamsim reads "
                                   "(format {}): read it with a newer jamsim",
                                   format, kTraceFormat));
    seen_header_ = true;
  }
  if (r.type() == "step" && r.has("k")) last_step_ = r.integer("k");
  if (r.type() == "summary") seen_summary_ = true;
  last_record_line_ = number;
  return r;
}

void TraceReader::at_end(int last_line) {
  if (ended_) return;
  ended_ = true;
  if (!seen_header_)
    throw TraceInputError(path_ + (last_line == 0 ? ": not a jamsim trace: the file is empty"
                                                  : ": not a jamsim trace: it has no records"));
  if (seen_summary_) return;
  const std::string after =
      last_step_ ? fmt::format("after step {}", *last_step_) : std::string("before any step");
  warnings_.push_back(fmt::format(
      "{}: warning: the trace is incomplete (no summary line): it ends at line {}, {} (the run "
      "was stopped, or is still running)",
      path_, last_record_line_, after));
}

}  // namespace jamsim

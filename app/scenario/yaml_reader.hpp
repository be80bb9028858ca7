// A located YAML reader: every value it hands out knows its line, column and key path, and every
// refusal is an InputError naming them. It knows nothing of scenarios; scenario_loader.cpp is the
// grammar written on top of it. It also holds the boundary's guards: a size bound, UTF-8 for every
// string and key, one document only, and a load that cannot loop on yaml-cpp 0.7's LoadAll bug.
#pragma once

#include <yaml-cpp/yaml.h>

#include <cstddef>
#include <cstdint>
#include <initializer_list>
#include <optional>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "app/errors/input_error.hpp"

namespace jamsim::yaml {

// A document larger than this is refused before it is parsed, so the parser's memory is bounded
// (yaml-cpp needs a few hundred bytes per node). Shipped scenarios are under 1 KiB.
inline constexpr std::size_t kMaxDocumentBytes = std::size_t{1} << 20;

// The bytes of a YAML file, at most kMaxDocumentBytes + 1 of them: one past the bound is enough to
// refuse the file, so memory stays bounded whatever its size (a device such as /dev/zero
// included). Throws InputError naming the file when it cannot be read or is a directory.
std::string read_document_file(const std::string& path);

// Numbers in messages: %.10g for doubles.
std::string format_number(double v);
std::string format_number(std::int64_t v);
// A scalar cut to 40 bytes for a message, with any invalid UTF-8 escaped.
std::string clip(const std::string& s);
std::string join(const std::vector<std::string>& items, const char* sep = ", ");
std::size_t edit_distance(std::string_view a, std::string_view b);
// The closest candidate within edit distance 2; none when the word is so short that any
// candidate would be a guess.
std::optional<std::string> closest(std::string_view word, const std::vector<std::string>& pool);
bool is_int_literal(std::string_view s);

enum class NumParse { ok, not_number, non_finite, out_of_range };
NumParse parse_double(std::string_view s, double& out);

// A YAML node with where it came from.
struct Val {
  YAML::Node node;
  YAML::Mark mark;      // of the node itself (or of its key when the value is empty)
  YAML::Mark key_mark;  // of the key that introduced it (the node itself for list items)
  std::string path;
};

std::string child_path(const std::string& base, const std::string& key);
std::string item_path(const std::string& base, std::size_t i);
std::string describe(const YAML::Node& n);
// Why a string is not UTF-8: "is not valid UTF-8 (byte 0xff at byte 3 of "...")".
std::string utf8_problem(const std::string& s);

class Fields;

class Reader {
 public:
  explicit Reader(std::string file) : file_(std::move(file)) {}

  // The one document of `text` (nullopt when it holds none, or only a null one). `what` names the
  // kind of file in the message for a second document ("a scenario file").
  std::optional<Val> document(const std::string& text, const std::string& what) const;

  // An error at `path` is located at the origin of the last subtree given to attribute() that
  // holds it, and at the mark in this reader's file otherwise.
  [[noreturn]] void fail(const YAML::Mark& m, const std::string& path, const std::string& message,
                         InputProblem problem = InputProblem::bad_value) const;
  [[noreturn]] void fail(const Val& v, const std::string& message,
                         InputProblem problem = InputProblem::bad_value) const;
  [[noreturn]] void missing(const Val& parent, const std::string& key,
                            const std::string& why = "") const;

  // Counts `count` values against the document's budget: twice its size in bytes (a value takes
  // at least a byte of text unless an alias repeats it), so aliases cannot make the grammar's
  // work or memory grow beyond a multiple of the file's size.
  void charge(const Val& v, std::size_t count) const;

  // Values written outside the file and put into its tree (a scenario's overrides): the subtree
  // at `path` (a key path, its items and keys below it) came from `origin`, which is the location
  // of every error about it; `bytes` of text more join the document's budget.
  void attribute(const std::string& path, const std::string& origin);
  void admit(std::size_t bytes);
  // A map rebuilt from one of the file's keeps that map's mark (yaml-cpp cannot set one).
  void keep_mark(const YAML::Node& copy, const YAML::Mark& original);
  YAML::Mark mark_of(const YAML::Node& n) const;

  Fields fields(const Val& v, std::initializer_list<const char*> known) const;
  std::vector<Val> items(const Val& v, const char* what = "a list") const;

  // The scalar's text, refused unless it is UTF-8 (every string the reader returns passes here).
  const std::string& scalar(const Val& v) const;
  std::string text(const Val& v) const;
  // One of a fixed set of words, with a suggestion for a near miss.
  std::string word(const Val& v, const std::vector<std::string>& options) const;
  double number(const Val& v) const;
  std::int64_t integer(const Val& v) const;
  double positive(const Val& v) const;
  double non_negative(const Val& v) const;
  std::int64_t at_least(const Val& v, std::int64_t lo) const;
  std::int64_t in_range(const Val& v, std::int64_t lo, std::int64_t hi) const;
  int small_int(const Val& v, int lo) const;

 private:
  std::string file_;
  mutable std::size_t bytes_ = 0;                             // of the document (set by document())
  mutable std::size_t budget_ = 0;                            // values still allowed
  std::vector<std::pair<std::string, std::string>> origins_;  // (path, origin), in order given
  std::vector<std::pair<YAML::Node, YAML::Mark>> marks_;
};

// The keys of one YAML map, checked against the keys this level knows: each key UTF-8, given
// once, and known (with a suggestion for a near miss).
class Fields {
 public:
  Fields(const Reader& r, Val self, std::initializer_list<const char*> known);

  std::optional<Val> get(std::string_view key) const;
  bool has(std::string_view key) const { return get(key).has_value(); }
  Val require(const std::string& key, const std::string& why = "") const;
  const Val& self() const { return self_; }
  const std::vector<Val>& entries() const { return entries_; }
  const std::vector<std::string>& names() const { return names_; }

 private:
  const Reader* reader_;
  Val self_;
  std::vector<Val> entries_;
  std::vector<std::string> names_;
};

}  // namespace jamsim::yaml

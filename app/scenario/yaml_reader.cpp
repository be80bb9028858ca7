#include "app/scenario/yaml_reader.hpp"

#include <yaml-cpp/eventhandler.h>

#include <algorithm>
#include <cctype>
#include <cerrno>
#include <charconv>
#include <climits>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <utility>

#include "app/errors/input_error.hpp"
#include "app/text/text.hpp"

namespace jamsim::yaml {

std::string read_document_file(const std::string& path) {
  const auto unreadable = [&](const char* fallback) {
    const int err = errno;
    return InputError(
        path, 0, 0, "",
        std::string("cannot read file: ") + (err != 0 ? std::strerror(err) : fallback));
  };
  std::error_code ec;
  if (std::filesystem::is_directory(path, ec))
    throw InputError(path, 0, 0, "", "cannot read file: it is a directory");
  errno = 0;
  std::ifstream in(path, std::ios::binary);
  if (!in) throw unreadable("it could not be opened");
  std::string text(kMaxDocumentBytes + 1, '\0');
  in.read(text.data(), static_cast<std::streamsize>(text.size()));
  if (in.bad()) throw unreadable("a read failed");
  text.resize(static_cast<std::size_t>(in.gcount()));
  return text;
}

// ---------------------------------------------------------------------------------------------
// Text helpers

std::string format_number(double v) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.10g", v);
  return buf;
}

std::string format_number(std::int64_t v) {
  return std::to_string(v);
}

// Long scalars would drown the message; the line and column already point at the full text.
std::string clip(const std::string& s) {
  constexpr std::size_t kMax = 40;
  return escape_invalid_utf8(s.size() <= kMax ? s : s.substr(0, kMax) + "...");
}

std::string join(const std::vector<std::string>& items, const char* sep) {
  std::string out;
  for (std::size_t i = 0; i < items.size(); ++i) {
    if (i > 0) out += sep;
    out += items[i];
  }
  return out;
}

std::size_t edit_distance(std::string_view a, std::string_view b) {
  std::vector<std::size_t> prev(b.size() + 1), cur(b.size() + 1);
  for (std::size_t j = 0; j <= b.size(); ++j) prev[j] = j;
  for (std::size_t i = 1; i <= a.size(); ++i) {
    cur[0] = i;
    for (std::size_t j = 1; j <= b.size(); ++j) {
      const std::size_t subst = prev[j - 1] + (a[i - 1] == b[j - 1] ? 0 : 1);
      cur[j] = std::min({prev[j] + 1, cur[j - 1] + 1, subst});
    }
    std::swap(prev, cur);
  }
  return prev[b.size()];
}

std::optional<std::string> closest(std::string_view word, const std::vector<std::string>& pool) {
  std::optional<std::string> best;
  std::size_t best_d = 3;
  for (const std::string& c : pool) {
    const std::size_t d = edit_distance(word, c);
    if (d < best_d && d < word.size()) {
      best_d = d;
      best = c;
    }
  }
  return best;
}

bool is_int_literal(std::string_view s) {
  std::size_t i = 0;
  if (i < s.size() && (s[i] == '+' || s[i] == '-')) ++i;
  if (i == s.size()) return false;
  for (; i < s.size(); ++i)
    if (!std::isdigit(static_cast<unsigned char>(s[i]))) return false;
  return true;
}

NumParse parse_double(std::string_view s, double& out) {
  std::string_view body = s;
  if (!body.empty() && (body[0] == '+' || body[0] == '-')) body.remove_prefix(1);
  std::string lower(body);
  for (char& c : lower) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  // YAML's own spellings of infinity and NaN, and the C ones from_chars would take.
  if (lower == ".inf" || lower == ".nan" || lower == "inf" || lower == "nan" || lower == "infinity")
    return NumParse::non_finite;
  if (!s.empty() && s[0] == '+') s.remove_prefix(1);
  if (s.empty()) return NumParse::not_number;
  const char* end = s.data() + s.size();
  const auto res = std::from_chars(s.data(), end, out, std::chars_format::general);
  if (res.ptr != end) return NumParse::not_number;
  if (res.ec == std::errc::result_out_of_range) return NumParse::out_of_range;
  if (res.ec != std::errc()) return NumParse::not_number;
  return std::isfinite(out) ? NumParse::ok : NumParse::non_finite;
}

// ---------------------------------------------------------------------------------------------
// Located values

std::string child_path(const std::string& base, const std::string& key) {
  return base.empty() ? key : base + "." + key;
}

std::string item_path(const std::string& base, std::size_t i) {
  return base + "[" + std::to_string(i) + "]";
}

std::string describe(const YAML::Node& n) {
  switch (n.Type()) {
    case YAML::NodeType::Scalar:
      if (n.Tag() == "!") return "the quoted string \"" + clip(n.Scalar()) + "\"";
      return "'" + clip(n.Scalar()) + "'";
    case YAML::NodeType::Sequence:
      return "a list";
    case YAML::NodeType::Map:
      return "a map";
    case YAML::NodeType::Null:
    case YAML::NodeType::Undefined:
      break;
  }
  return "nothing (an empty value)";
}

std::string utf8_problem(const std::string& s) {
  const std::size_t at = first_invalid_utf8(s);
  char buf[96];
  std::snprintf(buf, sizeof buf, "is not valid UTF-8 (byte 0x%02x at byte %zu of \"",
                static_cast<unsigned int>(static_cast<unsigned char>(s[at])), at + 1);
  return buf + clip(s) + "\")";
}

namespace {

// `path` is `prefix` or lies below it: a key under it ("prefix.key") or an item ("prefix[2]").
bool holds(const std::string& prefix, const std::string& path) {
  if (path.compare(0, prefix.size(), prefix) != 0) return false;
  return path.size() == prefix.size() || path[prefix.size()] == '.' || path[prefix.size()] == '[';
}

}  // namespace

// ---------------------------------------------------------------------------------------------
// Reader

void Reader::fail(const YAML::Mark& m, const std::string& path, const std::string& message,
                  InputProblem problem) const {
  for (auto it = origins_.rbegin(); it != origins_.rend(); ++it)
    if (holds(it->first, path)) throw InputError(it->second, 0, 0, path, message, problem);
  const bool known = !m.is_null() && m.line >= 0;
  throw InputError(file_, known ? m.line + 1 : 0, known ? m.column + 1 : 0, path, message, problem);
}

void Reader::fail(const Val& v, const std::string& message, InputProblem problem) const {
  fail(v.mark, v.path, message, problem);
}

void Reader::attribute(const std::string& path, const std::string& origin) {
  origins_.emplace_back(path, origin);
}

void Reader::admit(std::size_t bytes) {
  bytes_ += bytes;
  budget_ += 2 * bytes + 1024;
}

void Reader::keep_mark(const YAML::Node& copy, const YAML::Mark& original) {
  marks_.emplace_back(copy, original);
}

YAML::Mark Reader::mark_of(const YAML::Node& n) const {
  if (!n.Mark().is_null()) return n.Mark();
  for (const auto& [copy, mark] : marks_)
    if (copy.is(n)) return mark;
  return n.Mark();
}

void Reader::missing(const Val& parent, const std::string& key, const std::string& why) const {
  fail(parent.key_mark, child_path(parent.path, key),
       "required key is missing" + (why.empty() ? "" : " (" + why + ")"));
}

void Reader::charge(const Val& v, std::size_t count) const {
  if (count > budget_)
    fail(v, "the document expands to more values than its " + std::to_string(bytes_) +
                " bytes can hold (through aliases); write the values out");
  budget_ -= count;
}

Fields Reader::fields(const Val& v, std::initializer_list<const char*> known) const {
  return Fields(*this, v, known);
}

std::vector<Val> Reader::items(const Val& v, const char* what) const {
  if (!v.node.IsSequence())
    fail(v, std::string("expected ") + what + ", got " + describe(v.node),
         InputProblem::wrong_type);
  charge(v, v.node.size());
  std::vector<Val> out;
  std::size_t i = 0;
  for (const YAML::Node& item : v.node) {
    const YAML::Mark m = item.IsNull() ? v.mark : item.Mark();
    out.push_back(Val{item, m, m, item_path(v.path, i)});
    ++i;
  }
  return out;
}

const std::string& Reader::scalar(const Val& v) const {
  const std::string& s = v.node.Scalar();
  if (!is_valid_utf8(s)) fail(v, "the value " + utf8_problem(s), InputProblem::syntax);
  return s;
}

std::string Reader::text(const Val& v) const {
  if (!v.node.IsScalar())
    fail(v, "expected a string, got " + describe(v.node), InputProblem::wrong_type);
  return scalar(v);
}

std::string Reader::word(const Val& v, const std::vector<std::string>& options) const {
  const std::string s = text(v);
  if (std::find(options.begin(), options.end(), s) != options.end()) return s;
  std::string msg = "expected one of " + join(options) + ", got '" + clip(s) + "'";
  if (const auto near = closest(s, options)) msg += " (did you mean '" + *near + "'?)";
  fail(v, msg, InputProblem::wrong_type);
}

double Reader::number(const Val& v) const {
  if (!v.node.IsScalar())
    fail(v, "expected a number, got " + describe(v.node), InputProblem::wrong_type);
  const std::string& s = scalar(v);
  double out = 0.0;
  const NumParse r = parse_double(s, out);
  if (v.node.Tag() == "!")
    fail(v,
         "expected a number, got " + describe(v.node) +
             (r == NumParse::not_number ? "" : " (numbers are written without quotes)"),
         InputProblem::wrong_type);
  switch (r) {
    case NumParse::ok:
      return out;
    case NumParse::non_finite:
      fail(v, "must be a finite number, got " + clip(s));
    case NumParse::out_of_range:
      fail(v, "number " + clip(s) + " is out of range (must be a finite double)");
    case NumParse::not_number:
      break;
  }
  fail(v, "expected a number, got the string '" + clip(s) + "'", InputProblem::wrong_type);
}

std::int64_t Reader::integer(const Val& v) const {
  if (!v.node.IsScalar())
    fail(v, "expected an integer, got " + describe(v.node), InputProblem::wrong_type);
  const std::string& s = scalar(v);
  if (v.node.Tag() == "!")
    fail(v,
         "expected an integer, got " + describe(v.node) +
             (is_int_literal(s) ? " (numbers are written without quotes)" : ""),
         InputProblem::wrong_type);
  if (is_int_literal(s)) {
    std::string_view body = s;
    if (body[0] == '+') body.remove_prefix(1);
    std::int64_t out = 0;
    const auto res = std::from_chars(body.data(), body.data() + body.size(), out);
    if (res.ec != std::errc() || res.ptr != body.data() + body.size())
      fail(v, "integer " + clip(s) + " is out of range");
    return out;
  }
  double ignored = 0.0;
  if (parse_double(s, ignored) != NumParse::not_number)
    fail(v, "expected an integer, got " + clip(s), InputProblem::wrong_type);
  fail(v, "expected an integer, got the string '" + clip(s) + "'", InputProblem::wrong_type);
}

double Reader::positive(const Val& v) const {
  const double x = number(v);
  if (!(x > 0.0)) fail(v, "must be > 0, got " + format_number(x));
  return x;
}

double Reader::non_negative(const Val& v) const {
  const double x = number(v);
  if (!(x >= 0.0)) fail(v, "must be >= 0, got " + format_number(x));
  return x;
}

std::int64_t Reader::at_least(const Val& v, std::int64_t lo) const {
  const std::int64_t x = integer(v);
  if (x < lo) fail(v, "must be >= " + format_number(lo) + ", got " + format_number(x));
  return x;
}

std::int64_t Reader::in_range(const Val& v, std::int64_t lo, std::int64_t hi) const {
  const std::int64_t x = integer(v);
  if (x < lo || x > hi)
    fail(v, "must be in " + format_number(lo) + ".." + format_number(hi) + ", got " +
                format_number(x));
  return x;
}

int Reader::small_int(const Val& v, int lo) const {
  const std::int64_t x = at_least(v, lo);
  if (x > INT_MAX)
    fail(v,
         "must be at most " + format_number(std::int64_t{INT_MAX}) + ", got " + format_number(x));
  return static_cast<int>(x);
}

// ---------------------------------------------------------------------------------------------
// The document

namespace {

// Records where each document of a stream starts and where its root node is, building no nodes.
class DocumentScan : public YAML::EventHandler {
 public:
  struct Document {
    YAML::Mark start;
    YAML::Mark root;
    bool root_is_null = true;
  };

  void OnDocumentStart(const YAML::Mark& mark) override {
    docs_.push_back(Document{mark, mark, true});
    awaiting_root_ = true;
  }
  void OnDocumentEnd() override {}
  void OnNull(const YAML::Mark& mark, YAML::anchor_t) override { node(mark, true); }
  void OnAlias(const YAML::Mark& mark, YAML::anchor_t) override { node(mark, false); }
  void OnScalar(const YAML::Mark& mark, const std::string&, YAML::anchor_t,
                const std::string&) override {
    node(mark, false);
  }
  void OnSequenceStart(const YAML::Mark& mark, const std::string&, YAML::anchor_t,
                       YAML::EmitterStyle::value) override {
    node(mark, false);
  }
  void OnSequenceEnd() override {}
  void OnMapStart(const YAML::Mark& mark, const std::string&, YAML::anchor_t,
                  YAML::EmitterStyle::value) override {
    node(mark, false);
  }
  void OnMapEnd() override {}

  const std::vector<Document>& docs() const { return docs_; }
  // yaml-cpp 0.7 (jbeder/yaml-cpp#1040, fixed upstream by PR 1319) answers a token that cannot
  // start a node (',' outside a flow collection) with a null node without consuming the token,
  // so every later document starts at the same token and LoadAll never ends. A document that
  // consumed a token moves the next one's start forward, so two equal starts mean no progress.
  bool stuck() const {
    const std::size_t n = docs_.size();
    return n >= 2 && docs_[n - 1].start.pos == docs_[n - 2].start.pos;
  }

 private:
  void node(const YAML::Mark& mark, bool is_null) {
    if (!awaiting_root_) return;
    docs_.back().root = mark;
    docs_.back().root_is_null = is_null;
    awaiting_root_ = false;
  }

  std::vector<Document> docs_;
  bool awaiting_root_ = false;
};

}  // namespace

std::optional<Val> Reader::document(const std::string& text, const std::string& what) const {
  if (text.size() > kMaxDocumentBytes)
    fail(YAML::Mark::null_mark(), "",
         "the file is larger than the " + std::to_string(kMaxDocumentBytes) +
             " bytes (1 MiB) that " + what + " may have");
  bytes_ = text.size();
  budget_ = 2 * text.size() + 1024;
  DocumentScan scan;
  try {
    // Documents are counted with events, never LoadAll: each call either makes progress or is
    // caught by stuck(), and the cap ends the loop whatever the parser does.
    std::istringstream in(text);
    YAML::Parser parser(in);
    const std::size_t cap = text.size() + 2;
    while (scan.docs().size() < cap && parser.HandleNextDocument(scan)) {
      if (!scan.stuck()) continue;
      const YAML::Mark at = scan.docs().back().start;
      // Marks count from after a UTF-8 byte order mark.
      const std::size_t bom = text.rfind("\xef\xbb\xbf", 0) == 0 ? 3 : 0;
      const auto pos = static_cast<std::size_t>(at.pos) + bom;
      const std::string token = pos < text.size() ? clip(text.substr(pos, 1)) : "?";
      fail(at, "", "YAML syntax error: unexpected '" + token + "' (nothing can start with it here)",
           InputProblem::syntax);
    }
  } catch (const YAML::ParserException& e) {
    fail(e.mark, "", "YAML syntax error: " + e.msg, InputProblem::syntax);
  } catch (const YAML::Exception& e) {
    fail(e.mark, "", "YAML error: " + e.msg, InputProblem::syntax);
  }
  if (scan.docs().empty() || scan.docs().front().root_is_null) return std::nullopt;
  if (scan.docs().size() > 1)
    fail(scan.docs()[1].root, "",
         what + " holds one YAML document, this one has " + std::to_string(scan.docs().size()),
         InputProblem::syntax);
  // The scan has parsed the whole stream, so this second parse of the first document succeeds.
  YAML::Node root;
  try {
    root = YAML::Load(text);
  } catch (const YAML::Exception& e) {
    fail(e.mark, "", "YAML error: " + e.msg, InputProblem::syntax);
  }
  const YAML::Mark m = root.Mark();
  return Val{root, m, m, ""};
}

// ---------------------------------------------------------------------------------------------
// Fields

Fields::Fields(const Reader& r, Val self, std::initializer_list<const char*> known)
    : reader_(&r), self_(std::move(self)) {
  if (!self_.node.IsMap())
    r.fail(self_, "expected a map, got " + describe(self_.node), InputProblem::wrong_type);
  r.charge(self_, self_.node.size());
  std::vector<std::string> known_keys(known.begin(), known.end());
  // Copies: yaml-cpp's iterators hand out proxies, so references into them would dangle.
  for (const auto& kv : self_.node) {
    const YAML::Node key = kv.first;
    const YAML::Node value = kv.second;
    if (!key.IsScalar())
      r.fail(key.Mark(), self_.path, "keys must be plain strings", InputProblem::wrong_type);
    const std::string name = key.Scalar();
    if (!is_valid_utf8(name))
      r.fail(key.Mark(), child_path(self_.path, clip(name)), "the key " + utf8_problem(name),
             InputProblem::syntax);
    const std::string path = child_path(self_.path, name);
    for (const Val& prior : entries_)
      if (prior.path == path)
        r.fail(
            key.Mark(), path,
            "duplicate key (first given at line " + std::to_string(prior.key_mark.line + 1) + ")",
            InputProblem::syntax);
    if (std::find(known_keys.begin(), known_keys.end(), name) == known_keys.end()) {
      std::string msg = "unknown key";
      if (const auto near = closest(name, known_keys))
        msg += " (did you mean '" + *near + "'?)";
      else
        msg += " (expected one of: " + join(known_keys) + ")";
      r.fail(key.Mark(), child_path(self_.path, clip(name)), msg, InputProblem::unknown_key);
    }
    entries_.push_back(
        Val{value, value.IsNull() ? key.Mark() : r.mark_of(value), key.Mark(), path});
    names_.push_back(name);
  }
}

std::optional<Val> Fields::get(std::string_view key) const {
  for (std::size_t i = 0; i < names_.size(); ++i)
    if (names_[i] == key) return entries_[i];
  return std::nullopt;
}

Val Fields::require(const std::string& key, const std::string& why) const {
  if (auto v = get(key)) return *v;
  reader_->missing(self_, key, why);
}

}  // namespace jamsim::yaml

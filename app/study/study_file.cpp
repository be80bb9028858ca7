#include "app/study/study_file.hpp"

#include <algorithm>
#include <cerrno>
#include <charconv>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <map>
#include <set>

#include "app/errors/input_error.hpp"
#include "app/scenario/yaml_reader.hpp"
#include "app/study/canonical_yaml.hpp"
#include "app/study/metric_names.hpp"

namespace jamsim::study {
namespace {

using yaml::child_path;
using yaml::clip;
using yaml::describe;
using yaml::Reader;
using yaml::Val;

std::string line_of(const YAML::Mark& m) {
  return std::to_string(m.line + 1);
}

// A key path is names of letters, digits, '_' and '-' joined by dots, as docs/scenario.md
// writes them; whether the scenario has it is check_study's question.
bool is_key_path(const std::string& key) {
  if (key.empty() || key.front() == '.' || key.back() == '.') return false;
  char prev = '.';
  for (const char c : key) {
    const bool name_char = (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') ||
                           (c >= '0' && c <= '9') || c == '_' || c == '-';
    if (!name_char && !(c == '.' && prev != '.')) return false;
    prev = c;
  }
  return true;
}

// The name becomes a file name (`<name>.results.csv`), so it is one plain word.
bool is_file_word(const std::string& s) {
  if (s.empty() || s.size() > 100 || s.front() == '.' || s.front() == '-') return false;
  return std::all_of(s.begin(), s.end(), [](char c) {
    return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') || c == '_' ||
           c == '-' || c == '.';
  });
}

struct Entry {
  std::string key;
  Val val;
};

class StudyParser {
 public:
  StudyParser(const std::string& text, const std::string& path) : r_(path), text_(text) {
    out_.path = path;
  }
  Study parse();

 private:
  Where where(const YAML::Mark& m) const;
  std::vector<Entry> key_paths(const Val& v) const;
  void parse_head(const yaml::Fields& f);
  std::vector<Axis> parse_axes(const std::vector<Entry>& entries, bool distinct) const;
  Axis parse_axis(const Entry& e, bool distinct) const;
  void parse_range(const Val& v, Axis& a) const;
  void check_zip(const std::vector<Entry>& entries) const;
  RandomKey parse_random_key(const Entry& e) const;
  void parse_bounds(const Val& d, RandomKey& k) const;
  void parse_seed(const Val& v);
  void parse_metrics(const Val& v);
  void check_keys(const std::vector<Entry>& set, const std::vector<Entry>& grid,
                  const std::vector<Entry>& zip, const std::vector<Entry>& random) const;
  void check_run_count(const yaml::Fields& f, const std::vector<Entry>& grid,
                       const std::vector<Entry>& zip) const;

  Reader r_;
  const std::string& text_;
  Study out_;
};

Where StudyParser::where(const YAML::Mark& m) const {
  if (m.is_null() || m.line < 0) return Where{out_.path, 0, 0};
  return Where{out_.path + ":" + std::to_string(m.line + 1) + ":" + std::to_string(m.column + 1),
               m.line + 1, m.column + 1};
}

// The entries of a map keyed by key paths (set, grid, zip, random), in file order.
std::vector<Entry> StudyParser::key_paths(const Val& v) const {
  if (!v.node.IsMap()) r_.fail(v, "expected a map of key paths, got " + describe(v.node));
  r_.charge(v, v.node.size());
  std::vector<Entry> out;
  std::map<std::string, YAML::Mark> seen;
  for (const auto& kv : v.node) {
    const YAML::Node key = kv.first;
    const YAML::Node value = kv.second;
    if (!key.IsScalar()) r_.fail(key.Mark(), v.path, "keys must be plain strings");
    const std::string name = r_.scalar(Val{key, key.Mark(), key.Mark(), v.path});
    const std::string path = child_path(v.path, clip(name));
    if (!is_key_path(name))
      r_.fail(key.Mark(), path,
              "a key path is names (letters, digits, '_', '-') joined by dots, like "
              "attacker.period");
    if (const auto [it, fresh] = seen.emplace(name, key.Mark()); !fresh)
      r_.fail(key.Mark(), path, "duplicate key (first given at line " + line_of(it->second) + ")");
    out.push_back(Entry{name, Val{value, value.IsNull() ? key.Mark() : value.Mark(), key.Mark(),
                                  child_path(v.path, name)}});
  }
  return out;
}

void StudyParser::parse_head(const yaml::Fields& f) {
  const Val name = f.require("name");
  out_.name = r_.text(name);
  if (!is_file_word(out_.name))
    r_.fail(name,
            "the name names the results file, so it is letters, digits, '_', '-' and '.' (not "
            "first), at most 100 bytes; got '" +
                clip(out_.name) + "'");
  const Val scenario = f.require("scenario", "the base scenario, relative to this file");
  const std::string given = r_.text(scenario);
  if (given.empty()) r_.fail(scenario, "expected the path of a scenario file, got ''");
  // Not normalised: `a/link/../b` is not `a/b` when `link` is a symbolic link.
  out_.scenario = (std::filesystem::path(out_.path).parent_path() / given).string();
  out_.scenario_where = where(scenario.mark);
}

// `distinct`: a value may not be given twice on the axis (grid: it would be two runs of one
// point, one seed and one row to resume); a zip axis may repeat values, its points may not.
std::vector<Axis> StudyParser::parse_axes(const std::vector<Entry>& entries, bool distinct) const {
  std::vector<Axis> axes;
  for (const Entry& e : entries) axes.push_back(parse_axis(e, distinct));
  return axes;
}

Axis StudyParser::parse_axis(const Entry& e, bool distinct) const {
  Axis a;
  a.key = e.key;
  a.where = where(e.val.key_mark);
  if (e.val.node.IsMap()) {
    parse_range(e.val, a);
    return a;
  }
  if (!e.val.node.IsSequence())
    r_.fail(e.val,
            "an axis is a list of values or {range: [from, to]}, got " + describe(e.val.node));
  const std::vector<Val> items = r_.items(e.val);
  if (items.empty()) r_.fail(e.val, "an axis needs at least one value, got an empty list");
  std::map<std::string, YAML::Mark> seen;
  for (const Val& item : items) {
    Value value{canonical_json(r_, item), where(item.mark)};
    if (const auto [it, fresh] = seen.emplace(value.canonical, item.mark); !fresh && distinct)
      r_.fail(item, "the value " + clip(value.canonical) + " is already on this axis (line " +
                        line_of(it->second) + ")");
    a.values.push_back(std::move(value));
  }
  return a;
}

void StudyParser::parse_range(const Val& v, Axis& a) const {
  const yaml::Fields f = r_.fields(v, {"range"});
  const Val range = f.require("range", "{range: [from, to]} or {range: [from, to, step]}");
  const std::vector<Val> items = r_.items(range, "a list [from, to] or [from, to, step]");
  if (items.size() != 2 && items.size() != 3)
    r_.fail(range, "expected [from, to] or [from, to, step], got a list of " +
                       std::to_string(items.size()) + " values");
  a.is_range = true;
  a.from = r_.integer(items[0]);
  a.to = r_.integer(items[1]);
  a.step = items.size() == 3 ? r_.integer(items[2]) : 1;
  a.range_where = where(range.mark);
  if (a.step <= 0) r_.fail(items[2], "the step must be > 0, got " + std::to_string(a.step));
  if (a.from > a.to)
    r_.fail(range, "the range is empty: from " + std::to_string(a.from) + " is above to " +
                       std::to_string(a.to));
  const std::uint64_t span = static_cast<std::uint64_t>(a.to) - static_cast<std::uint64_t>(a.from);
  if (span / static_cast<std::uint64_t>(a.step) >= static_cast<std::uint64_t>(kMaxRuns))
    r_.fail(range, "the range has more than " + std::to_string(kMaxRuns) +
                       " values, the most runs a study may have");
}

// Zip axes vary together: one length, and no point given twice.
void StudyParser::check_zip(const std::vector<Entry>& entries) const {
  if (out_.zip.empty()) return;
  const Axis& first = out_.zip.front();
  bool all_listed = true;
  for (std::size_t i = 0; i < out_.zip.size(); ++i) {
    const Axis& a = out_.zip[i];
    all_listed = all_listed && !a.is_range;
    if (a.size() != first.size())
      r_.fail(entries[i].val, "zip axes vary together, so they have one length: " + a.key +
                                  " has " + std::to_string(a.size()) + " values, " + first.key +
                                  " has " + std::to_string(first.size()));
  }
  if (!all_listed) return;  // a range has no value twice, so neither has the zip
  std::map<std::string, std::size_t> seen;
  for (std::size_t i = 0; i < first.values.size(); ++i) {
    std::string tuple;
    for (const Axis& a : out_.zip) tuple += a.values[i].canonical + "\n";
    const Where& at = out_.zip.front().values[i].where;
    if (const auto [it, fresh] = seen.emplace(tuple, i); !fresh)
      throw InputError(out_.path, at.line, at.column, entries.front().val.path,
                       "zip point " + std::to_string(i) + " is the same point as zip point " +
                           std::to_string(it->second) +
                           " (the values at that place of every axis)");
  }
}

RandomKey StudyParser::parse_random_key(const Entry& e) const {
  if (!e.val.node.IsMap())
    r_.fail(e.val,
            "a distribution is {uniform: [lo, hi]}, {integers: [lo, hi]} or {choice: "
            "[values...]}, got " +
                describe(e.val.node));
  const yaml::Fields f = r_.fields(e.val, {"uniform", "integers", "choice"});
  if (f.entries().size() != 1)
    r_.fail(e.val, "give one distribution: uniform, integers or choice (got " +
                       std::to_string(f.entries().size()) + ")");
  const Val& d = f.entries().front();
  RandomKey k;
  k.key = e.key;
  k.where = where(d.mark);
  const std::string& kind = f.names().front();
  if (kind == "choice") {
    k.kind = Distribution::choice;
    const std::vector<Val> items = r_.items(d, "a list of values");
    if (items.empty()) r_.fail(d, "choice needs at least one value, got an empty list");
    for (const Val& item : items)
      k.choices.push_back(Value{canonical_json(r_, item), where(item.mark)});
    return k;
  }
  k.kind = kind == "uniform" ? Distribution::uniform : Distribution::integers;
  parse_bounds(d, k);
  return k;
}

void StudyParser::parse_bounds(const Val& d, RandomKey& k) const {
  const std::vector<Val> items = r_.items(d, "a list [lo, hi]");
  if (items.size() != 2)
    r_.fail(d, "expected [lo, hi], got a list of " + std::to_string(items.size()) + " values");
  if (k.kind == Distribution::uniform) {
    k.lo = r_.number(items[0]);
    k.hi = r_.number(items[1]);
    if (!(k.lo < k.hi))
      r_.fail(d, "lo must be below hi, got [" + yaml::format_number(k.lo) + ", " +
                     yaml::format_number(k.hi) + "]");
    if (!std::isfinite(k.hi - k.lo))
      r_.fail(d, "hi - lo must be a finite number (it is the width the draws scale to)");
    return;
  }
  k.first = r_.integer(items[0]);
  k.last = r_.integer(items[1]);
  if (!(k.first < k.last))
    r_.fail(d, "lo must be below hi, got [" + std::to_string(k.first) + ", " +
                   std::to_string(k.last) + "]");
}

void StudyParser::parse_seed(const Val& v) {
  const std::string s = v.node.IsScalar() && v.node.Tag() != "!" ? r_.scalar(v) : std::string();
  const char* end = s.data() + s.size();
  const auto res = std::from_chars(s.data(), end, out_.seed);
  if (s.empty() || res.ec != std::errc() || res.ptr != end)
    r_.fail(v, "must be an integer in 0..18446744073709551615, got " + describe(v.node));
}

void StudyParser::parse_metrics(const Val& v) {
  const std::vector<Val> items = r_.items(v, "a list of metric names");
  if (items.empty()) r_.fail(v, "name at least one metric (leave metrics out for all of them)");
  std::map<std::string, YAML::Mark> seen;
  for (const Val& item : items) {
    const std::string name = r_.word(item, metric_names());
    if (const auto [it, fresh] = seen.emplace(name, item.mark); !fresh)
      r_.fail(item, "the metric " + name + " is already listed (line " + line_of(it->second) + ")");
  }
  for (const std::string& name : metric_names())
    if (seen.count(name) != 0) out_.metrics.push_back(name);
}

// One key varies in one place: an axis of grid or zip, or a random key, and never one within
// another (the later override would replace part of the earlier's value, so the point would not
// say what ran). A key given in `set` and varied too would make the `set` value dead.
void StudyParser::check_keys(const std::vector<Entry>& set, const std::vector<Entry>& grid,
                             const std::vector<Entry>& zip,
                             const std::vector<Entry>& random) const {
  std::map<std::string, const Entry*> fixed;
  for (const Entry& e : set) fixed.emplace(e.key, &e);
  std::map<std::string, std::pair<const char*, const Entry*>> varied;
  const auto owner = [&](const std::string& key) {
    const auto& [section, e] = varied.at(key);
    return key + " (" + section + ", line " + line_of(e->val.key_mark) + ")";
  };
  const auto add = [&](const char* section, const Entry& e) {
    if (const auto it = fixed.find(e.key); it != fixed.end())
      r_.fail(e.val.key_mark, e.val.path,
              "the key is also in set (line " + line_of(it->second->val.key_mark) +
                  "), which it would replace in every run; give it in one place");
    if (varied.count(e.key) != 0)
      r_.fail(e.val.key_mark, e.val.path,
              "the key already varies as " + owner(e.key) +
                  "; a key is in one of grid, zip and random");
    for (std::size_t dot = e.key.find('.'); dot != std::string::npos;
         dot = e.key.find('.', dot + 1))
      if (varied.count(e.key.substr(0, dot)) != 0)
        r_.fail(e.val.key_mark, e.val.path,
                "the key lies within " + owner(e.key.substr(0, dot)) +
                    ", which would give it a value too");
    if (const auto it = varied.lower_bound(e.key + ".");
        it != varied.end() && it->first.rfind(e.key + ".", 0) == 0)
      r_.fail(e.val.key_mark, e.val.path,
              "the key holds " + owner(it->first) + ", which would give part of it a value too");
    varied.emplace(e.key, std::make_pair(section, &e));
  };
  for (const Entry& e : grid) add("grid", e);
  for (const Entry& e : zip) add("zip", e);
  for (const Entry& e : random) add("random", e);
}

// The product is checked as it grows, so it never overflows and never exceeds kMaxRuns.
void StudyParser::check_run_count(const yaml::Fields& f, const std::vector<Entry>& grid,
                                  const std::vector<Entry>& zip) const {
  const auto too_many = [&](const Val& at, std::int64_t so_far, const std::string& what) {
    r_.fail(at, "the study has more than " + std::to_string(kMaxRuns) + " runs (" +
                    std::to_string(so_far) + " " + what + "), the most a study may have");
  };
  std::int64_t n = 1;
  for (std::size_t i = 0; i < grid.size(); ++i) {
    n *= out_.grid[i].size();  // both factors are at most kMaxRuns
    if (n > kMaxRuns) too_many(grid[i].val, n, "grid points up to this axis");
  }
  if (!zip.empty()) {
    n *= out_.zip.front().size();
    if (n > kMaxRuns) too_many(zip.front().val, n, "grid x zip points");
  }
  if (out_.replications > kMaxRuns / n)
    too_many(*f.get("replications"), n, "points, times " + std::to_string(out_.replications));
}

Study StudyParser::parse() {
  const std::optional<Val> root = r_.document(text_, "a study file");
  if (!root) throw InputError(out_.path, 0, 0, "", "the study file is empty");
  if (!root->node.IsMap())
    r_.fail(*root, "the top level must be a map (name: ..., scenario: ..., grid: ...)");
  const yaml::Fields f = r_.fields(*root, {"name", "scenario", "set", "grid", "zip", "replications",
                                           "seed", "random", "metrics"});
  parse_head(f);
  const auto section = [&](const char* key) {
    const std::optional<Val> v = f.get(key);
    return v ? key_paths(*v) : std::vector<Entry>{};
  };
  const std::vector<Entry> set = section("set");
  const std::vector<Entry> grid = section("grid");
  const std::vector<Entry> zip = section("zip");
  const std::vector<Entry> random = section("random");
  check_keys(set, grid, zip, random);
  for (const Entry& e : set)
    out_.set.push_back(Setting{e.key, Value{canonical_json(r_, e.val), where(e.val.mark)}});
  out_.grid = parse_axes(grid, true);
  out_.zip = parse_axes(zip, false);
  check_zip(zip);
  for (const Entry& e : random) out_.random.push_back(parse_random_key(e));
  if (const auto v = f.get("replications")) out_.replications = r_.at_least(*v, 1);
  if (const auto v = f.get("seed")) parse_seed(*v);
  if (const auto v = f.get("metrics"))
    parse_metrics(*v);
  else
    out_.metrics = metric_names();
  check_run_count(f, grid, zip);
  return out_;
}

}  // namespace

Study parse_study(const std::string& text, const std::string& path) {
  return StudyParser(text, path).parse();
}

Study load_study(const std::string& path) {
  const std::string text = yaml::read_document_file(path);
  return parse_study(text, path);
}

}  // namespace jamsim::study

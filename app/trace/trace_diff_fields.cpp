// What differs between two records of the same type: the fields by path, lists of edges or nodes
// as the elements each one has alone, so that a report says "edge 2 only in A" rather than
// printing two lists.
#include <fmt/format.h>

#include <algorithm>
#include <set>

#include "app/trace/trace_diff.hpp"

namespace jamsim {
namespace {

using Json = TraceRecord::Json;

// The lists whose order carries no meaning beyond ascending: edge and node sets, and the header's
// edge list (compared as pairs).
bool is_set_field(const std::string& name) {
  static const std::set<std::string> kSets = {"normal", "strong",       "recover",      "active",
                                              "down",   "normal_nodes", "strong_nodes", "edges"};
  return kSets.count(name) != 0;
}

struct Collector {
  std::vector<FieldDifference>& out;
  std::size_t limit;
  std::size_t& more;

  void add(FieldDifference d) {
    if (out.size() < limit)
      out.push_back(std::move(d));
    else
      ++more;
  }

  void set_difference(const std::string& path, const Json& a, const Json& b) {
    FieldDifference d{path, a, b, true, {}, {}};
    std::multiset<std::string> in_b;
    for (const Json& e : b) in_b.insert(e.dump());
    std::multiset<std::string> in_a;
    for (const Json& e : a) in_a.insert(e.dump());
    for (const Json& e : a) {
      const auto it = in_b.find(e.dump());
      if (it == in_b.end())
        d.only_a.push_back(e);
      else
        in_b.erase(it);
    }
    for (const Json& e : b) {
      const auto it = in_a.find(e.dump());
      if (it == in_a.end())
        d.only_b.push_back(e);
      else
        in_a.erase(it);
    }
    add(std::move(d));
  }

  void compare(const std::string& type, const std::string& path, const std::string& name,
               const Json& a, const Json& b) {
    if (a == b) return;
    if (a.is_array() && b.is_array() && is_set_field(name)) return set_difference(path, a, b);
    if (a.is_object() && b.is_object()) return compare_objects(type, path, a, b);
    if (a.is_array() && b.is_array() && a.size() == b.size()) {
      for (std::size_t i = 0; i < a.size(); ++i)
        compare(type, fmt::format("{}[{}]", path, i), name, a[i], b[i]);
      return;
    }
    add(FieldDifference{path, a, b, false, {}, {}});
  }

  // A's fields in A's order, then those only B has.
  void compare_objects(const std::string& type, const std::string& path, const Json& a,
                       const Json& b) {
    const auto inner = [&](const std::string& key) {
      return path.empty() ? key : path + "." + key;
    };
    for (const auto& [key, value] : a.items()) {
      if (path.empty() && ignored_in_diff(type, key)) continue;
      if (b.contains(key))
        compare(type, inner(key), key, value, b[key]);
      else
        add(FieldDifference{inner(key), value, std::nullopt, false, {}, {}});
    }
    for (const auto& [key, value] : b.items()) {
      if ((path.empty() && ignored_in_diff(type, key)) || a.contains(key)) continue;
      add(FieldDifference{inner(key), std::nullopt, value, false, {}, {}});
    }
  }
};

}  // namespace

bool ignored_in_diff(const std::string& type, const std::string& field) {
  if (field == "elapsed_ms") return true;  // --timings: wall time
  return type == "header" && (field == "command" || field == "scenario_path" || field == "jamsim");
}

std::vector<FieldDifference> field_differences(const std::string& type, const Json& a,
                                               const Json& b, std::size_t limit,
                                               std::size_t& more) {
  std::vector<FieldDifference> out;
  Collector c{out, limit, more};
  c.compare(type, "", "", a, b);
  return out;
}

}  // namespace jamsim

// Applies overrides to a scenario's YAML tree. The file's nodes are never changed: each map on an
// override's path is rebuilt with the new entry, so a map the file shares through an alias keeps
// its own values, and the rebuilt maps keep the marks of the maps they replace.
#include <yaml-cpp/yaml.h>

#include <cstddef>
#include <optional>
#include <string>
#include <vector>

#include "app/errors/input_error.hpp"
#include "app/scenario/overrides.hpp"
#include "app/scenario/scenario_parser.hpp"
#include "app/scenario/yaml_reader.hpp"
#include "app/text/text.hpp"

namespace jamsim {
namespace {

using yaml::Reader;
using yaml::Val;

[[noreturn]] void fail(const Override& o, const std::string& message, InputProblem problem) {
  throw InputError(o.origin, 0, 0, escape_invalid_utf8(o.key), message, problem);
}

std::vector<std::string> key_segments(const Override& o) {
  if (o.key.empty())
    fail(o,
         "the key is empty (write KEY=VALUE with a key path as docs/scenario.md writes it, "
         "as in attacker.period=2)",
         InputProblem::syntax);
  if (!is_valid_utf8(o.key)) fail(o, "the key " + yaml::utf8_problem(o.key), InputProblem::syntax);
  std::vector<std::string> out;
  std::size_t from = 0;
  while (true) {
    const std::size_t dot = o.key.find('.', from);
    out.push_back(o.key.substr(from, dot == std::string::npos ? std::string::npos : dot - from));
    if (out.back().empty())
      fail(o,
           "the key path has an empty part (its keys are joined by single dots, as in "
           "attacker.energy.kappa)",
           InputProblem::syntax);
    if (dot == std::string::npos) return out;
    from = dot + 1;
  }
}

// The value's text goes through the file's guards: the size bound, one document, the loop guard
// and UTF-8; its errors are located at the override.
YAML::Node parse_value(Reader& r, const Override& o) {
  if (!is_valid_utf8(o.value))
    fail(o, "the value " + yaml::utf8_problem(o.value), InputProblem::syntax);
  std::optional<Val> v;
  try {
    v = Reader(o.origin).document(o.value, "an override's value");
  } catch (const InputError& e) {
    fail(o, e.message(), e.problem());
  }
  r.admit(o.value.size());
  return v ? v->node : YAML::Node(YAML::NodeType::Null);
}

// Keys that cannot stand beside the one set, so setting it removes them from its map.
struct Displaced {
  std::vector<std::string> keys;
  bool all_others = false;
  bool removes(const std::string& key) const {
    if (all_others) return true;
    for (const std::string& k : keys)
      if (k == key) return true;
    return false;
  }
};

Displaced displaced(const std::string& parent, const std::string& key, const YAML::Node& value) {
  if (parent == "attacker" || parent == "defender") {
    if (key == "period" || key == "offset") return {{"schedule"}, false};
    if (key == "schedule") return {{"period", "offset"}, false};
  }
  // Every other key of the link is the sinr model's.
  if (parent == "network.link" && key == "model" && value.IsScalar() && value.Scalar() == "binary")
    return {{}, true};
  if (parent == "attacker.token" || parent == "defender.token" || parent == "network.token") {
    if (key == "env") return {{"file"}, false};
    if (key == "file") return {{"env"}, false};
  }
  return {};
}

std::optional<YAML::Node> find_value(const YAML::Node& map, const std::string& key) {
  if (!map.IsMap()) return std::nullopt;
  for (const auto& kv : map)
    if (kv.first.IsScalar() && kv.first.Scalar() == key) return YAML::Node(kv.second);
  return std::nullopt;
}

// `map` rebuilt with `key` set to `value` in its place (appended when absent) and the displaced
// keys left out. A key the file gives twice keeps its second entry, for the grammar to refuse.
YAML::Node rebuilt(Reader& r, const YAML::Node& map, const std::string& key,
                   const YAML::Node& value, const Displaced& gone) {
  YAML::Node out(YAML::NodeType::Map);
  bool placed = false;
  if (map.IsMap())
    for (const auto& kv : map) {
      const YAML::Node k = kv.first;
      const YAML::Node v = kv.second;
      const bool named = k.IsScalar() && k.Scalar() == key;
      if (named && !placed) {
        out.force_insert(k, value);
        placed = true;
      } else if (!named && k.IsScalar() && gone.removes(k.Scalar())) {
        continue;
      } else {
        out.force_insert(k, v);
      }
    }
  if (!placed) out.force_insert(key, value);
  r.keep_mark(out, r.mark_of(map));
  return out;
}

struct Target {
  const Override& o;
  std::vector<std::string> segments;
  YAML::Node value;
};

YAML::Node set_at(Reader& r, const Target& t, const YAML::Node& map, std::size_t i,
                  const std::string& parent) {
  const std::string& key = t.segments[i];
  if (i + 1 == t.segments.size())
    return rebuilt(r, map, key, t.value, displaced(parent, key, t.value));
  const std::string here = yaml::child_path(parent, key);
  YAML::Node next(YAML::NodeType::Map);
  const std::optional<YAML::Node> child = find_value(map, key);
  if (!child || child->IsNull())
    r.attribute(here, t.o.origin);  // a map the override creates holds only what it sets
  else if (child->IsMap())
    next = *child;
  else
    fail(t.o,
         here + " is " + yaml::describe(*child) + " in the scenario, not a map, so it has no key " +
             t.segments[i + 1] + " to set",
         InputProblem::wrong_type);
  return rebuilt(r, map, key, set_at(r, t, next, i + 1, here), {});
}

void emit(YAML::Emitter& e, const Reader& r, const Val& root, const YAML::Node& n) {
  r.charge(root, 1);  // aliases are written out, so their expansion is bounded like the grammar's
  switch (n.Type()) {
    case YAML::NodeType::Map:
      e << YAML::BeginMap;
      for (const auto& kv : n) {
        e << YAML::Key;
        emit(e, r, root, kv.first);
        e << YAML::Value;
        emit(e, r, root, kv.second);
      }
      e << YAML::EndMap;
      return;
    case YAML::NodeType::Sequence:
      e << YAML::BeginSeq;
      for (const YAML::Node& item : n) emit(e, r, root, item);
      e << YAML::EndSeq;
      return;
    case YAML::NodeType::Scalar:
      // A quoted scalar stays quoted: the grammar refuses "3" where it wants a number.
      if (n.Tag() == "!")
        e << YAML::DoubleQuoted << n.Scalar();
      else
        e << n.Scalar();
      return;
    case YAML::NodeType::Null:
    case YAML::NodeType::Undefined:
      break;
  }
  e << YAML::Null;
}

}  // namespace

Override parse_set_argument(const std::string& argument) {
  const std::string origin = "--set " + escape_invalid_utf8(argument);
  const std::size_t eq = argument.find('=');
  if (eq == std::string::npos)
    throw InputError(origin, 0, 0, "",
                     "expected KEY=VALUE: a key path as docs/scenario.md writes it, '=' and a "
                     "YAML value (as in attacker.period=2)",
                     InputProblem::syntax);
  Override o{argument.substr(0, eq), argument.substr(eq + 1), origin};
  (void)key_segments(o);
  return o;
}

namespace scenario_detail {

YAML::Node apply_overrides(Reader& r, const Val& root, const std::vector<Override>& overrides) {
  YAML::Node out = root.node;
  for (const Override& o : overrides) {
    const Target t{o, key_segments(o), parse_value(r, o)};
    out = set_at(r, t, out, 0, "");
    r.attribute(o.key, o.origin);
  }
  return out;
}

}  // namespace scenario_detail

std::string resolved_scenario_text(const std::string& text, const std::string& path,
                                   const std::vector<Override>& overrides) {
  Reader r(path);
  const Val root = scenario_detail::scenario_root(r, text);
  const YAML::Node resolved = scenario_detail::apply_overrides(r, root, overrides);
  YAML::Emitter e;
  emit(e, r, root, resolved);
  if (!e.good())
    throw InputError(path, 0, 0, "", "cannot write the resolved scenario: " + e.GetLastError());
  return std::string(e.c_str()) + "\n";
}

}  // namespace jamsim

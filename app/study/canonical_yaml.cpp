#include "app/study/canonical_yaml.hpp"

#include <algorithm>
#include <utility>
#include <vector>

#include "app/study/canonical.hpp"

namespace jamsim::study {
namespace {

// YAML 1.2's core schema spells its booleans these ways; null is already a Null node.
std::string plain_scalar(const yaml::Reader& r, const yaml::Val& v) {
  const std::string& s = r.scalar(v);
  if (s == "true" || s == "True" || s == "TRUE") return "true";
  if (s == "false" || s == "False" || s == "FALSE") return "false";
  if (yaml::is_int_literal(s)) return canonical_integer_literal(s);
  double x = 0.0;
  switch (yaml::parse_double(s, x)) {
    case yaml::NumParse::ok:
      return canonical_number(x);
    case yaml::NumParse::non_finite:
      r.fail(v, "must be a finite number, got " + yaml::clip(s));
    case yaml::NumParse::out_of_range:
      r.fail(v, "number " + yaml::clip(s) + " is out of range (must be a finite double)");
    case yaml::NumParse::not_number:
      break;
  }
  return canonical_string(s);
}

std::string value(const yaml::Reader& r, const yaml::Val& v, int depth);

std::string map_value(const yaml::Reader& r, const yaml::Val& v, int depth) {
  r.charge(v, v.node.size());
  std::vector<std::pair<std::string, std::string>> entries;
  for (const auto& kv : v.node) {
    const YAML::Node key = kv.first;
    const YAML::Node item = kv.second;
    if (!key.IsScalar()) r.fail(key.Mark(), v.path, "keys must be plain strings");
    const yaml::Val key_val{key, key.Mark(), key.Mark(), v.path};
    const std::string name = r.scalar(key_val);
    const yaml::Val item_val{item, item.IsNull() ? key.Mark() : item.Mark(), key.Mark(),
                             yaml::child_path(v.path, name)};
    for (const auto& prior : entries)
      if (prior.first == name) r.fail(key.Mark(), item_val.path, "duplicate key");
    entries.emplace_back(name, value(r, item_val, depth + 1));
  }
  std::sort(entries.begin(), entries.end());
  std::string out = "{";
  for (std::size_t i = 0; i < entries.size(); ++i) {
    if (i > 0) out += ',';
    out += canonical_string(entries[i].first);
    out += ':';
    out += entries[i].second;
  }
  return out + "}";
}

std::string value(const yaml::Reader& r, const yaml::Val& v, int depth) {
  if (depth > kMaxValueDepth)
    r.fail(v, "the value is nested more than " + std::to_string(kMaxValueDepth) + " levels deep");
  const std::string& tag = v.node.Tag();
  if (!v.node.IsNull() && tag != "?" && tag != "!")
    r.fail(v, "explicit YAML tags ('" + yaml::clip(tag) + "') are not allowed in a study");
  switch (v.node.Type()) {
    case YAML::NodeType::Null:
    case YAML::NodeType::Undefined:
      return "null";
    case YAML::NodeType::Scalar:
      return tag == "!" ? canonical_string(r.scalar(v)) : plain_scalar(r, v);
    case YAML::NodeType::Sequence: {
      std::string out = "[";
      const std::vector<yaml::Val> items = r.items(v);
      for (std::size_t i = 0; i < items.size(); ++i) {
        if (i > 0) out += ',';
        out += value(r, items[i], depth + 1);
      }
      return out + "]";
    }
    case YAML::NodeType::Map:
      return map_value(r, v, depth);
  }
  return "null";
}

}  // namespace

std::string canonical_json(const yaml::Reader& r, const yaml::Val& v) {
  return value(r, v, 0);
}

}  // namespace jamsim::study

#include "app/study/manifest.hpp"

#include <cerrno>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <stdexcept>

#include "app/run/staged_file.hpp"
#include "app/study/input_error_at.hpp"
#include "app/trace/recorder.hpp"

namespace jamsim::study {

namespace {

using nlohmann::json;

std::string quoted(const std::string& text) {
  return json(text).dump();
}

// An object of key paths to values; the values are canonical JSON text already.
std::string object_text(const std::vector<KeyValue>& a, const std::vector<KeyValue>& b = {}) {
  std::string out = "{";
  for (const auto* list : {&a, &b})
    for (const KeyValue& kv : *list) {
      if (out.size() > 1) out += ',';
      out += quoted(kv.key) + ':' + kv.value;
    }
  return out + '}';
}

std::string list_text(const std::vector<std::string>& items, bool quote) {
  std::string out = "[";
  for (std::size_t i = 0; i < items.size(); ++i) {
    if (i > 0) out += ',';
    out += quote ? quoted(items[i]) : items[i];
  }
  return out + ']';
}

void write_head(std::ostream& out, const StudyIdentity& s, const RunSource& source,
                const Selection& selection) {
  out << "{\"name\":" << quoted(s.name) << ",\n\"jamsim_version\":" << quoted(s.version)
      << ",\n\"study_sha1\":" << quoted(s.study_sha1)
      << ",\n\"scenario_sha1\":" << quoted(s.scenario_sha1)
      << ",\n\"set_sha1\":" << quoted(set_sha1(s.set)) << ",\n\"set\":" << object_text(s.set)
      << ",\n\"seed\":" << s.seed << ",\n\"replications\":" << s.replications << ",\n\"axes\":[";
  for (std::size_t i = 0; i < s.axes.size(); ++i)
    out << (i > 0 ? "," : "") << "\n {\"key\":" << quoted(s.axes[i].key)
        << ",\"values\":" << list_text(s.axes[i].values, false) << '}';
  out << "],\n\"random\":" << list_text(s.random, true) << ",\n\"runs\":" << source.count
      << ",\n\"selection\":" << quoted(selection.describe()) << ",\n\"overrides\":[";
}

}  // namespace

std::string manifest_path(const std::string& results_path) {
  return results_path + ".json";
}

std::string set_sha1(const std::vector<KeyValue>& set) {
  return sha1_hex(object_text(set));
}

void write_manifest(const std::string& path, const StudyIdentity& study, const RunSource& source,
                    const Selection& selection) {
  StagedFile staged(path, true);
  try {
    std::ofstream out(staged.open_path(), std::ios::binary | std::ios::trunc);
    if (!out) throw std::runtime_error("cannot write " + staged.open_path());
    write_head(out, study, source, selection);
    bool first = true;
    for (auto id = selection.next(0, source.count); id;
         id = selection.next(*id + 1, source.count)) {
      const RunPoint p = source.at(*id);
      out << (first ? "\n" : ",\n") << "{\"run\":" << p.id << ",\"replication\":" << p.replication
          << ",\"seed\":" << p.seed << ",\"set\":" << object_text(p.axes, p.drawn) << '}';
      first = false;
    }
    out << "]}\n";
    out.close();
    if (!out) throw std::runtime_error("cannot write " + staged.open_path());
  } catch (...) {
    staged.discard();
    throw;
  }
  if (!staged.keep()) throw std::runtime_error("cannot rename the manifest to " + path);
}

ManifestHashes read_manifest_hashes(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw_input_error(path, 0, 0, "", std::string("cannot open: ") + std::strerror(errno));
  // The overrides are dropped as they are parsed (each element of a top-level list is at depth
  // 2), so a manifest of any number of runs is read in flat memory.
  const json::parser_callback_t drop_deep = [](int depth, json::parse_event_t event, json&) {
    return depth < 2 ||
           (event != json::parse_event_t::value && event != json::parse_event_t::object_end &&
            event != json::parse_event_t::array_end);
  };
  const json j = json::parse(in, drop_deep, /*allow_exceptions=*/false);
  if (j.is_discarded())
    throw_input_error(path, 0, 0, "", "is not JSON: the file is not a jamsim sweep manifest");
  ManifestHashes h;
  const auto field = [&](const char* key, std::string& into) {
    if (!j.is_object() || !j.contains(key) || !j[key].is_string())
      throw_input_error(path, 0, 0, key, "is missing: the file is not a jamsim sweep manifest");
    into = j[key].get<std::string>();
  };
  field("study_sha1", h.study_sha1);
  field("scenario_sha1", h.scenario_sha1);
  field("set_sha1", h.set_sha1);
  field("jamsim_version", h.version);
  return h;
}

void check_manifest(const std::string& results_path, const StudyIdentity& study) {
  const std::string path = manifest_path(results_path);
  std::error_code ec;
  if (!std::filesystem::exists(path, ec))
    throw_input_error(results_path, 0, 0, "",
                      "has no manifest " + path +
                          ": without it the rows cannot be checked against this study's scenario "
                          "and set; start a new results file");
  const ManifestHashes h = read_manifest_hashes(path);
  if (h.scenario_sha1 != study.scenario_sha1)
    throw_input_error(path, 0, 0, "scenario_sha1",
                      "the results were made from another scenario file (sha1 " + h.scenario_sha1 +
                          ", this study's is " + study.scenario_sha1 +
                          "): start a new results file");
  const std::string set = set_sha1(study.set);
  if (h.set_sha1 != set)
    throw_input_error(path, 0, 0, "set_sha1",
                      "the results were made with another `set` (sha1 " + h.set_sha1 +
                          ", this study's is " + set + "): start a new results file");
}

}  // namespace jamsim::study

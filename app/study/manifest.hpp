// The manifest beside a results file, `<out>.json` (docs/studies.md, "The manifest"): what the
// rows were made from (the hashes of the study file, the scenario file and `set`, jamsim's
// version), the axes with their values, N, and each selected run's overrides, one run per line,
// written as the runs are enumerated so that memory stays flat. Resume and merge read only the
// hashes back and refuse rows made from another scenario or another `set`.
#pragma once

#include <string>
#include <vector>

#include "app/study/run_source.hpp"
#include "app/study/selection.hpp"

namespace jamsim::study {

struct ManifestAxis {
  std::string key;
  std::vector<std::string> values;  // canonical JSON texts, in the study's order
};

// What a study is, as far as its results are concerned. The caller hashes the files' bytes
// (sha1_hex of app/trace/recorder.hpp, as the trace header does).
struct StudyIdentity {
  std::string name;
  std::string study_sha1;
  std::string scenario_sha1;
  std::vector<KeyValue> set;  // the study's `set`, in file order
  std::string version;        // jamsim's
  std::uint64_t seed = 0;
  std::int64_t replications = 1;
  std::vector<ManifestAxis> axes;   // grid axes, then zip axes
  std::vector<std::string> random;  // the random keys
};

std::string manifest_path(const std::string& results_path);
// Hex SHA-1 of the canonical text of `set`: a JSON object of its keys in file order.
std::string set_sha1(const std::vector<KeyValue>& set);

// Writes the manifest of the runs `selection` picks, under a temporary name renamed into place.
// Throws std::runtime_error when writing fails.
void write_manifest(const std::string& path, const StudyIdentity& study, const RunSource& source,
                    const Selection& selection);

struct ManifestHashes {
  std::string study_sha1, scenario_sha1, set_sha1, version;
};
// Throws InputError naming the file when it is missing or is not a manifest.
ManifestHashes read_manifest_hashes(const std::string& path);
// Throws InputError unless the manifest of `results_path` exists and records this study's
// scenario and `set` hashes. A different study file hash is fine (the study may have grown).
void check_manifest(const std::string& results_path, const StudyIdentity& study);

}  // namespace jamsim::study

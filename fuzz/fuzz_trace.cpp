// The trace readers: `jamsim trace` (listing and --summary, app/cli/trace_command.cpp) and
// `analyze --trace` (app/analyze/analyze.cpp's read_trace). Both read files today, so the input
// goes through a temporary file. This is a thin adapter on purpose: when the typed reader
// (sim/trace_record.*) lands, read() below is the one place to repoint.
#include <unistd.h>

#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include "app/analyze/analyze.hpp"
#include "app/cli/commands.hpp"

#include "base_scenario.hpp"

namespace {

std::string scratch(const char* suffix) {
  return (std::filesystem::temp_directory_path() /
          ("jamsim-fuzz-" + std::to_string(::getpid()) + suffix))
      .string();
}

struct Files {
  std::string scenario = scratch(".yaml");
  std::string trace = scratch(".trace.jsonl");
  // The shipped scenario the golden trace tests/golden/traces/paper-case-1.trace.jsonl was written
  // for, so seeds from it get past analyze's graph check into the per-event checks.
  Files() { std::ofstream(scenario) << jamsim::fuzzing::base_scenario(); }
  ~Files() {
    std::error_code ec;
    std::filesystem::remove(scenario, ec);
    std::filesystem::remove(trace, ec);
  }
};

// Every reader of a trace file, each of which must return 0 or 2 (bad input, with a location).
void read(const Files& files) {
  std::ostringstream out;
  std::ostringstream err;
  jamsim::TraceCommand listing;
  listing.file = files.trace;
  listing.player = "attacker";
  listing.from = 1;
  const jamsim::TraceCommand summary{files.trace,  {},           std::nullopt,
                                     std::nullopt, std::nullopt, true};
  jamsim::AnalyzeCommand analyze;
  analyze.scenario = files.scenario;
  analyze.trace = files.trace;
  analyze.json = true;
  const int statuses[] = {jamsim::trace_command(listing, out, err),
                          jamsim::trace_command(summary, out, err),
                          jamsim::analyze_command(analyze, out, err)};
  for (const int status : statuses)
    if (status != jamsim::kExitOk && status != jamsim::kExitBadInput) __builtin_trap();
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size > 64 * 1024) return -1;
  static const Files files;
  {
    std::ofstream f(files.trace, std::ios::binary | std::ios::trunc);
    f.write(reinterpret_cast<const char*>(data), static_cast<std::streamsize>(size));
  }
  // Both commands read the trace with the one typed reader (app/trace/trace_record), which refuses
  // a field of the wrong type or a number out of range with its line: no JSON library exception
  // may escape them.
  read(files);
  return 0;
}

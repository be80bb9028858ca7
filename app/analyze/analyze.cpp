// `jamsim analyze`, in order: the scenario in the paper's terms (paper_facts), the catalogue of
// implications evaluated for it (implications), and with a trace, the run read back (read_trace),
// its outcome and the facts every run satisfies (trace_checks), each implication judged against it
// (judge); then one of the two reports (report_json, report_text) and the loud lines on `err`.
#include "app/analyze/analyze.hpp"

#include <fmt/format.h>

#include <stdexcept>
#include <utility>

#include "app/analyze/report.hpp"
#include "app/analyze/trace_checks.hpp"
#include "app/errors/exit_status.hpp"
#include "app/errors/input_error.hpp"

namespace jamsim {
namespace {

using namespace analysis;

// The proven implications the run contradicts, then the failed checks, each with what it breaks.
std::vector<std::pair<std::string, const char*>> contradictions(const Analysis& a) {
  std::vector<std::pair<std::string, const char*>> out;
  for (std::size_t i = 0; i < a.verdicts.size(); ++i)
    if (a.verdicts[i].loud)
      out.emplace_back(a.implications[i].entry->id, "a proven result of the paper");
  if (a.run)
    for (const TraceCheck& c : a.run->checks)
      if (!c.passed) out.emplace_back("trace." + c.id, "a fact every run satisfies");
  return out;
}

int analyze(const AnalyzeCommand& cmd, std::ostream& out, std::ostream& err) {
  Scenario s;
  try {
    s = load_scenario(cmd.scenario, cmd.overrides);
  } catch (const InputError& e) {
    err << e.what() << "\n";
    return exit_status(e);
  }
  const Context ctx = paper_context(s);
  Analysis a{s, ctx, evaluate_catalogue(ctx), std::nullopt, {}, {}};
  if (!cmd.trace.empty()) {
    a.run = load_run(cmd.trace, s, err);
    if (!a.run) return kExitBadInput;
    for (const std::string& w : a.run->warnings) err << w << "\n";
    derive_outcome(*a.run, s);
    a.run->checks = trace_checks(*a.run, *s.game, ctx.facts);
    const Outcome outcome = outcome_of(*a.run, *s.game);
    for (const Implication& im : a.implications) a.verdicts.push_back(judge(im, outcome, ctx));
  }
  const auto found = contradictions(a);
  for (const auto& [id, what] : found) a.inconsistent.push_back(id);
  if (cmd.json)
    write_json_report(a, out);
  else
    write_text_report(a, out);
  for (const auto& [id, what] : found)
    err << fmt::format("jamsim analyze: INCONSISTENT: {} ({}): the run contradicts {}\n", id,
                       cmd.trace, what);
  return kExitOk;
}

}  // namespace

int analyze_command(const AnalyzeCommand& cmd, std::ostream& out, std::ostream& err) {
  try {
    return analyze(cmd, out, err);
  } catch (const std::exception& e) {
    err << cmd.scenario << ": internal error: " << e.what() << "\n";
    return kExitInternal;
  }
}

}  // namespace jamsim

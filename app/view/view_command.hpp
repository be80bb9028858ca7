// `jamsim view TRACE [--out FILE.html] [--scenario SCENARIO]`: one self-contained HTML page that
// shows the run step by step (docs/viewer.md). Exit 0 written; 2 a trace that is not a jamsim
// trace, is truncated in mid-line or has a newer format, or a scenario that is not the trace's
// (nothing written); 1 a page that could not be written, or a jamsim built without the viewer.
#pragma once

#include <ostream>
#include <string>

namespace jamsim {

struct ViewCommand {
  std::string trace;
  std::string out;       // empty: TRACE with `.jsonl` (or `.trace.jsonl`) replaced by `.html`
  std::string scenario;  // empty: none; else shown in the summary, and checked against the header
};

// The page's default name beside the trace: run.trace.jsonl -> run.html.
std::string default_page_path(const std::string& trace);

int view_command(const ViewCommand& cmd, std::ostream& out, std::ostream& err);

}  // namespace jamsim

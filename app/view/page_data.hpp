// The trace and scenario as they go into the page: inside <script> elements, so no `<` may appear
// (it could close the element or open an HTML comment). Every `<` in a JSON text is inside a
// string, where `\u003c` means the same to JSON.parse.
#pragma once

#include <string>
#include <string_view>

namespace jamsim {

// Appends a JSON text with each `<` written as `\u003c`.
void append_script_safe(std::string& out, std::string_view json);

// The checked trace: every record's line, as written, one per line, script-safe. Throws
// TraceInputError for a trace the typed reader refuses; warnings go to `warnings` ("FILE:
// warning").
std::string embedded_trace(const std::string& path, std::string& warnings);

}  // namespace jamsim

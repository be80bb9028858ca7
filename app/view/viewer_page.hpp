// The page `jamsim view` writes, as built from viewer/ (docs/viewer.md): one HTML document with the
// bundled script and style inline, and a marker where the trace goes. It is compiled into the
// binary (a .cpp generated at build time), so the command works from any directory and when
// installed; a build without Node.js compiles app/view/no_viewer.cpp instead, and the page is
// empty.
#pragma once

#include <string_view>

namespace jamsim {

// Where view_command puts the trace's data: once, before the page's script.
inline constexpr std::string_view kViewerDataMarker = "<!--JAMSIM-DATA-->";

// The page, or an empty view when this jamsim was built without the viewer.
std::string_view viewer_page();

}  // namespace jamsim

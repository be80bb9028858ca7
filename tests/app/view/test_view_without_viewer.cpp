// A jamsim built without Node.js has no page: `jamsim view` says so and writes nothing, rather
// than a page that cannot work (cmake/JamsimViewer.cmake, app/view/no_viewer.cpp).
#include <gtest/gtest.h>

#include <sstream>
#include <string>

#include "app/view/view_command.hpp"
#include "app/view/viewer_page.hpp"
#include "support/temp_dir.hpp"

namespace jamsim {
namespace {

TEST(ViewWithoutViewer, SaysTheViewerWasNotBuiltAndWritesNothing) {
  ASSERT_TRUE(viewer_page().empty());
  const test::TempDir dir;
  std::ostringstream out;
  std::ostringstream err;
  const std::string trace =
      std::string(JAMSIM_SOURCE_DIR) + "/tests/golden/traces/scripted-waste.trace.jsonl";
  EXPECT_EQ(view_command({trace, dir.file("p.html"), ""}, out, err), 1);
  EXPECT_NE(err.str().find("built without the viewer"), std::string::npos) << err.str();
  EXPECT_TRUE(dir.entries().empty());
}

}  // namespace
}  // namespace jamsim

// `jamsim view`: the page carries the checked trace inline, and a bad trace, a wrong scenario or a
// failed write is never a page (the browser tests in tests/browser check what the page shows).
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include "app/view/page_data.hpp"
#include "app/view/view_command.hpp"
#include "app/view/viewer_page.hpp"
#include "support/temp_dir.hpp"

namespace jamsim {
namespace {

const std::string kSource = JAMSIM_SOURCE_DIR;
const std::string kWasteTrace = kSource + "/tests/golden/traces/scripted-waste.trace.jsonl";

std::string slurp(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

void spit(const std::string& path, const std::string& text) {
  std::ofstream(path, std::ios::binary) << text;
}

struct Result {
  int status;
  std::string out;
  std::string err;
};

Result view(const ViewCommand& cmd) {
  std::ostringstream out;
  std::ostringstream err;
  const int status = view_command(cmd, out, err);
  return {status, out.str(), err.str()};
}

class ViewCommandTest : public ::testing::Test {
 protected:
  void SetUp() override {
    if (viewer_page().empty()) GTEST_SKIP() << "this jamsim was built without the viewer (no node)";
  }
  test::TempDir dir;
};

TEST(PageData, EveryLessThanSignIsWrittenAsAnEscapeSoNoScriptElementEnds) {
  std::string out;
  append_script_safe(out, R"({"message":"</script><!-- a<b"})");
  EXPECT_EQ(out, R"({"message":"\u003c/script>\u003c!-- a\u003cb"})");
}

TEST_F(ViewCommandTest, WritesOneSelfContainedPageWithEveryRecordInline) {
  const std::string page = dir.file("waste.html");
  const Result r = view({kWasteTrace, page, ""});
  ASSERT_EQ(r.status, 0) << r.err;
  const std::string html = slurp(page);
  EXPECT_NE(html.find("id=\"jamsim-trace\""), std::string::npos);
  std::istringstream lines(slurp(kWasteTrace));
  for (std::string line; std::getline(lines, line);) EXPECT_NE(html.find(line), std::string::npos);
  // Nothing is fetched: no external script, style or image.
  EXPECT_EQ(html.find("src=\"http"), std::string::npos);
  EXPECT_EQ(html.find("href=\"http"), std::string::npos);
  EXPECT_EQ(html.find(std::string(kViewerDataMarker)), std::string::npos);
}

TEST_F(ViewCommandTest, NamesThePageAfterTheTraceByDefault) {
  EXPECT_EQ(default_page_path("out/run.trace.jsonl"), "out/run.html");
  EXPECT_EQ(default_page_path("run.jsonl"), "run.html");
  EXPECT_EQ(default_page_path("run.txt"), "run.txt.html");
}

TEST_F(ViewCommandTest, RefusesAFileThatIsNotATraceAndWritesNothing) {
  spit(dir.file("notes.jsonl"), "{\"type\":\"step\",\"k\":0}\n");
  const Result r = view({dir.file("notes.jsonl"), dir.file("p.html"), ""});
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.err.find("not a jamsim trace"), std::string::npos) << r.err;
  EXPECT_FALSE(std::filesystem::exists(dir.file("p.html")));
  EXPECT_EQ(dir.entries().size(), 1u);
}

TEST_F(ViewCommandTest, RefusesATraceCutOffInMidLineAndWritesNothing) {
  const std::string whole = slurp(kWasteTrace);
  spit(dir.file("cut.jsonl"), whole.substr(0, whole.size() / 2 + 7));
  const Result r = view({dir.file("cut.jsonl"), dir.file("p.html"), ""});
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.err.find("truncated"), std::string::npos) << r.err;
  EXPECT_EQ(dir.entries().size(), 1u);
}

TEST_F(ViewCommandTest, RefusesANewerTraceFormatAndWritesNothing) {
  std::string text = slurp(kWasteTrace);
  text.replace(text.find("\"k\":0,"), 6, "\"k\":0,\"format\":99,");
  spit(dir.file("new.jsonl"), text);
  const Result r = view({dir.file("new.jsonl"), dir.file("p.html"), ""});
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.err.find("format"), std::string::npos) << r.err;
  EXPECT_EQ(dir.entries().size(), 1u);
}

TEST_F(ViewCommandTest, ShowsAnUnfinishedRunWithAWarning) {
  std::string text = slurp(kWasteTrace);
  text.erase(text.rfind("{\"type\":\"summary\""));
  spit(dir.file("killed.jsonl"), text);
  const Result r = view({dir.file("killed.jsonl"), dir.file("p.html"), ""});
  EXPECT_EQ(r.status, 0) << r.err;
  EXPECT_NE(r.err.find("no summary line"), std::string::npos) << r.err;
  EXPECT_TRUE(std::filesystem::exists(dir.file("p.html")));
}

TEST_F(ViewCommandTest, RefusesAScenarioThatIsNotTheTracesOwn) {
  const Result wrong =
      view({kWasteTrace, dir.file("p.html"), kSource + "/scenarios/paper-case-1.yaml"});
  EXPECT_EQ(wrong.status, 2);
  EXPECT_NE(wrong.err.find("not the scenario"), std::string::npos) << wrong.err;
  EXPECT_EQ(dir.entries().size(), 0u);
  const Result right =
      view({kWasteTrace, dir.file("p.html"), kSource + "/scenarios/scripted-waste.yaml"});
  EXPECT_EQ(right.status, 0) << right.err;
  EXPECT_NE(slurp(dir.file("p.html")).find("Scripted attacker and defender"), std::string::npos);
}

TEST_F(ViewCommandTest, APageThatCannotBeWrittenIsAFailureNamingIt) {
  const std::string page = dir.file("missing-dir/p.html");
  const Result r = view({kWasteTrace, page, ""});
  EXPECT_EQ(r.status, 1);
  EXPECT_NE(r.err.find(page), std::string::npos) << r.err;
}

TEST_F(ViewCommandTest, RefusesToWriteThePageOverTheTrace) {
  spit(dir.file("t.jsonl"), slurp(kWasteTrace));
  const Result r = view({dir.file("t.jsonl"), dir.file("t.jsonl"), ""});
  EXPECT_EQ(r.status, 2);
  EXPECT_EQ(slurp(dir.file("t.jsonl")), slurp(kWasteTrace));
}

}  // namespace
}  // namespace jamsim

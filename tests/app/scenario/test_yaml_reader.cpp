// The located-YAML reader on its own: the UTF-8 check every string passes, the one-document load
// that cannot loop on yaml-cpp 0.7's LoadAll bug, duplicate keys and suggestions.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <chrono>
#include <cstdlib>
#include <future>
#include <iostream>
#include <optional>
#include <string>
#include <vector>

#include "app/errors/input_error.hpp"
#include "app/scenario/yaml_reader.hpp"
#include "app/text/text.hpp"

namespace jamsim {
namespace {

using ::testing::HasSubstr;

TEST(Utf8, WellFormedSequencesAreAccepted) {
  for (const std::string s : {"", "plain ascii", "caf\xc3\xa9", "\xe2\x82\xac", "\xf0\x9f\x98\x80",
                              "\xed\x9f\xbf", "\xee\x80\x80", "\xf4\x8f\xbf\xbf", "\xc2\x80"})
    EXPECT_TRUE(is_valid_utf8(s)) << escape_invalid_utf8(s);
}

TEST(Utf8, OverlongsSurrogatesAndCodePointsAboveTheRangeAreRefused) {
  const std::vector<std::string> bad = {
      "\xff",              // never in UTF-8
      "\x80",              // a lone continuation byte
      "\xc0\xaf",          // overlong '/'
      "\xc1\xbf",          // overlong
      "\xe0\x80\xaf",      // overlong (3 bytes)
      "\xf0\x80\x80\xaf",  // overlong (4 bytes)
      "\xed\xa0\x80",      // surrogate U+D800
      "\xed\xbf\xbf",      // surrogate U+DFFF
      "\xf4\x90\x80\x80",  // U+110000
      "\xf5\x80\x80\x80",  // above U+10FFFF
      "\xc3",              // truncated
      "\xe2\x82",          // truncated
      "ok\xe2\x28\xa1",    // a bad continuation byte
  };
  for (const std::string& s : bad) EXPECT_FALSE(is_valid_utf8(s)) << escape_invalid_utf8(s);
  EXPECT_EQ(first_invalid_utf8("ok\xe2\x28\xa1"), 2u);
}

TEST(Utf8, EscapingLeavesValidTextAloneAndIsReversibleOtherwise) {
  EXPECT_EQ(escape_invalid_utf8("caf\xc3\xa9 a\\b"), "caf\xc3\xa9 a\\b");
  // Once anything is escaped, so is every backslash: "\xff" the byte and "\xff" the four
  // characters come out different.
  EXPECT_EQ(escape_invalid_utf8("a\xff\\xff\xc3\xa9"), "a\\xff\\\\xff\xc3\xa9");
  EXPECT_TRUE(is_valid_utf8(escape_invalid_utf8("\xc0\xaf\xed\xa0\x80\xf4\x90\x80\x80")));
}

// Runs the reader's document load on another thread, so a regression to an endless loop fails
// the test instead of hanging the suite. The bound is generous for ASan on a loaded machine.
std::optional<yaml::Val> load_within_time_bound(const std::string& text) {
  auto done = std::async(std::launch::async,
                         [text] { return yaml::Reader("f.yaml").document(text, "a test file"); });
  if (done.wait_for(std::chrono::seconds(20)) != std::future_status::ready) {
    std::cerr << "the document load did not return within 20 s\n";
    std::_Exit(1);  // the looping thread cannot be stopped
  }
  return done.get();
}

TEST(YamlReader, TokensThatCannotStartANodeAreRefusedQuickly) {
  // yaml-cpp 0.7 answers each with a null document that consumes nothing, forever.
  for (const std::string text :
       {",", ", a", ",,", "a: 1\n,\n", "--- ,", "!x ,", "[1]\n,", "# c\n\n  ,", "&a ,"}) {
    try {
      (void)load_within_time_bound(text);
      ADD_FAILURE() << "accepted: " << text;
    } catch (const InputError& e) {
      EXPECT_THAT(e.message(), HasSubstr("YAML syntax error")) << text;
      EXPECT_GT(e.line(), 0) << text;
    }
  }
}

TEST(YamlReader, TheUnexpectedTokenIsQuotedAfterAByteOrderMark) {
  try {
    (void)load_within_time_bound("\xef\xbb\xbf,");
    ADD_FAILURE();
  } catch (const InputError& e) {
    EXPECT_THAT(e.message(), HasSubstr("unexpected ','"));
  }
}

TEST(YamlReader, EmptyAndSingleDocumentsLoad) {
  EXPECT_FALSE(load_within_time_bound("").has_value());
  EXPECT_FALSE(load_within_time_bound("# only a comment\n").has_value());
  EXPECT_FALSE(load_within_time_bound("---\n").has_value());
  const auto doc = load_within_time_bound("---\na: 1\n...\n");
  ASSERT_TRUE(doc.has_value());
  EXPECT_TRUE(doc->node.IsMap());
}

TEST(YamlReader, ASecondDocumentIsRefusedAtItsRoot) {
  try {
    (void)load_within_time_bound("a: 1\n---\nb: 2\n---\nc: 3\n");
    ADD_FAILURE();
  } catch (const InputError& e) {
    EXPECT_EQ(e.line(), 3);
    EXPECT_THAT(e.message(), HasSubstr("a test file holds one YAML document, this one has 3"));
  }
}

TEST(YamlReader, DeepNestingIsRefusedNotOverflowingTheStack) {
  const std::string deep = std::string(100000, '[') + std::string(100000, ']');
  EXPECT_THROW((void)load_within_time_bound(deep), InputError);
}

TEST(YamlReader, ADocumentOverTheSizeBoundIsRefusedBeforeParsing) {
  const std::string big = "a: \"" + std::string(yaml::kMaxDocumentBytes, 'x') + "\"\n";
  try {
    (void)load_within_time_bound(big);
    ADD_FAILURE();
  } catch (const InputError& e) {
    EXPECT_THAT(e.message(), HasSubstr("larger than the 1048576 bytes"));
  }
}

TEST(YamlReader, AliasesThatRepeatValuesBeyondTheFileSizeAreRefused) {
  std::string text = "a: &r [0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0]\nb: [*r";
  for (int i = 1; i < 1000; ++i) text += ", *r";
  text += "]\n";
  const yaml::Reader r("f.yaml");
  const auto doc = r.document(text, "a test file");
  ASSERT_TRUE(doc.has_value());
  const yaml::Fields f(r, *doc, {"a", "b"});
  try {
    for (const yaml::Val& row : r.items(*f.get("b"))) (void)r.items(row);
    ADD_FAILURE() << "16000 values from a file of " << text.size() << " bytes";
  } catch (const InputError& e) {
    EXPECT_THAT(e.key(), ::testing::StartsWith("b["));
    EXPECT_THAT(e.message(), HasSubstr("through aliases"));
  }
}

// The fields of `text`'s root map, keys checked against `known`.
void read_fields(const std::string& text, std::initializer_list<const char*> known) {
  const yaml::Reader r("f.yaml");
  const auto doc = r.document(text, "a test file");
  ASSERT_TRUE(doc.has_value());
  const yaml::Fields f(r, *doc, known);
  for (const yaml::Val& v : f.entries()) (void)r.text(v);
}

TEST(YamlReader, NonUtf8KeysAndStringsAreRefusedWithTheirLine) {
  try {
    read_fields("a: 1\nb\xff: 2\n", {"a", "b"});
    ADD_FAILURE();
  } catch (const InputError& e) {
    EXPECT_EQ(e.line(), 2);
    EXPECT_EQ(e.key(), "b\\xff");
    EXPECT_THAT(e.message(), HasSubstr("the key is not valid UTF-8 (byte 0xff at byte 2"));
  }
  try {
    read_fields("a: ok\nb: \"x\xed\xa0\x80\"\n", {"a", "b"});
    ADD_FAILURE();
  } catch (const InputError& e) {
    EXPECT_EQ(e.line(), 2);
    EXPECT_EQ(e.key(), "b");
    EXPECT_THAT(e.message(), HasSubstr("the value is not valid UTF-8 (byte 0xed at byte 2"));
    EXPECT_TRUE(is_valid_utf8(e.what()));
  }
}

TEST(YamlReader, DuplicateKeysNameTheFirstLine) {
  try {
    read_fields("a: x\nb: y\na: z\n", {"a", "b"});
    ADD_FAILURE();
  } catch (const InputError& e) {
    EXPECT_EQ(e.line(), 3);
    EXPECT_THAT(e.message(), HasSubstr("duplicate key (first given at line 1)"));
  }
}

TEST(YamlReader, NearMissesGetASuggestionAndFarOnesTheList) {
  EXPECT_EQ(yaml::closest("stpes", {"steps", "name"}), "steps");
  EXPECT_EQ(yaml::closest("zz", {"steps", "name"}), std::nullopt);
  EXPECT_EQ(yaml::edit_distance("kitten", "sitting"), 3u);
  try {
    read_fields("nmae: x\n", {"name", "steps"});
    ADD_FAILURE();
  } catch (const InputError& e) {
    EXPECT_THAT(e.message(), HasSubstr("did you mean 'name'?"));
  }
  try {
    read_fields("colour: x\n", {"name", "steps"});
    ADD_FAILURE();
  } catch (const InputError& e) {
    EXPECT_THAT(e.message(), HasSubstr("expected one of: name, steps"));
  }
}

TEST(YamlReader, NumbersInMessagesUseTenSignificantDigits) {
  EXPECT_EQ(yaml::format_number(0.1 + 0.2), "0.3");
  EXPECT_EQ(yaml::format_number(std::int64_t{-7}), "-7");
}

}  // namespace
}  // namespace jamsim

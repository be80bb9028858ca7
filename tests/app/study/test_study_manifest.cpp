#include "app/study/manifest.hpp"

#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "app/errors/input_error.hpp"
#include "app/study/fake_study.hpp"
#include "support/temp_dir.hpp"

namespace jamsim::study {
namespace {

using test::FakeStudy;

TEST(StudyManifest, RecordsHashesAxesNAndEachSelectedRunsOverrides) {
  const test::TempDir dir;
  const FakeStudy s{{{"attacker.period", {"1", "2"}}, {"defender.strategy", {"\"rh\""}}}, 2};
  const std::string path = dir.file("m.json");
  write_manifest(path, s.identity(), s.source(), Selection::shard("2/2"));
  const auto j = nlohmann::json::parse(test::slurp(path));
  EXPECT_EQ(j["scenario_sha1"], "0123456789abcdef");
  EXPECT_EQ(j["set_sha1"], set_sha1({{"steps", "300"}}));
  EXPECT_EQ(j["set"], nlohmann::json({{"steps", 300}}));
  EXPECT_EQ(j["runs"], 4);
  EXPECT_EQ(j["selection"], "shard 2/2");
  EXPECT_EQ(j["axes"][1], nlohmann::json::parse(R"({"key":"defender.strategy","values":["rh"]})"));
  ASSERT_EQ(j["overrides"].size(), 2u);
  const RunPoint p = s.at(3);
  EXPECT_EQ(j["overrides"][1]["run"], 3);
  EXPECT_EQ(j["overrides"][1]["seed"], p.seed);
  EXPECT_EQ(j["overrides"][1]["set"]["attacker.period"], 2);
  EXPECT_EQ(j["overrides"][1]["set"]["network.x0"], nlohmann::json::parse(p.drawn[1].value));
}

TEST(StudyManifest, TheHashesReadBackWithoutTheOverrides) {
  const test::TempDir dir;
  std::vector<std::string> values;
  for (int i = 0; i < 100; ++i) values.push_back(std::to_string(i));
  const FakeStudy s{{{"a", values}}, 10};
  const std::string path = dir.file("m.json");
  write_manifest(path, s.identity(), s.source(), Selection{});
  const ManifestHashes h = read_manifest_hashes(path);
  EXPECT_EQ(h.scenario_sha1, "0123456789abcdef");
  EXPECT_EQ(h.study_sha1, "study-1000");
  EXPECT_EQ(h.set_sha1, set_sha1({{"steps", "300"}}));
  EXPECT_EQ(h.version, "test");
}

TEST(StudyManifest, SetHashDependsOnTheSetsKeysAndValues) {
  EXPECT_NE(set_sha1({{"steps", "300"}}), set_sha1({{"steps", "200"}}));
  EXPECT_NE(set_sha1({{"steps", "300"}}), set_sha1({{"summary.window", "300"}}));
  EXPECT_EQ(set_sha1({}), set_sha1({}));
}

TEST(StudyManifest, AFileThatIsNotAManifestIsRefusedNamingIt) {
  const test::TempDir dir;
  for (const char* text : {"", "{", "[1,2]", "{\"scenario_sha1\": 3}"}) {
    test::spit(dir.file("bad.json"), text);
    try {
      read_manifest_hashes(dir.file("bad.json"));
      ADD_FAILURE() << "read a manifest from " << text;
    } catch (const InputError& e) {
      EXPECT_EQ(e.file(), dir.file("bad.json"));
    }
  }
}

}  // namespace
}  // namespace jamsim::study

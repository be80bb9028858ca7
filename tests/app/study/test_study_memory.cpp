#include <gtest/gtest.h>
#include <sys/resource.h>

#include <string>

#include "app/study/fake_study.hpp"
#include "support/temp_dir.hpp"

namespace jamsim::study {
namespace {

double max_rss_mib() {
  rusage usage{};
  getrusage(RUSAGE_SELF, &usage);
  return static_cast<double>(usage.ru_maxrss) / 1024.0;  // Linux gives KiB
}

// 100,000 runs whose rows are 600 bytes each: a study that kept its rows would grow by 60 MiB;
// what is kept is the resume index (tens of bytes per run) and the runs in flight.
TEST(StudyMemory, AHundredThousandRunsKeepNoRowsInMemory) {
#if defined(__SANITIZE_ADDRESS__)
  GTEST_SKIP() << "the sanitizers' allocator changes what the process holds";
#endif
  const test::TempDir dir;
  std::vector<std::string> periods;
  for (int i = 1; i <= 1000; ++i) periods.push_back(std::to_string(i));
  const test::FakeStudy s{{{"attacker.period", periods}}, 100};
  const std::string filler(560, 'x');
  const double before = max_rss_mib();
  const StudyOutcome r = test::run_fake(s, dir.file("big.csv"), {}, [&](const RunPoint&) {
    return RunResult{RunStatus::failed, filler, {}, std::nullopt};
  });
  const double grown = max_rss_mib() - before;
  EXPECT_EQ(r.counts.failed, 100000);
  EXPECT_LT(grown, 24.0) << "max RSS grew by " << grown << " MiB";
  RecordProperty("max_rss_growth_mib", std::to_string(grown));
  std::printf("max RSS grew by %.1f MiB over 100000 runs\n", grown);
}

}  // namespace
}  // namespace jamsim::study

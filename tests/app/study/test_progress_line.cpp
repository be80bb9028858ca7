#include "app/study/progress_line.hpp"

#include <gtest/gtest.h>
#include <unistd.h>

#include <fcntl.h>

namespace jamsim::study {
namespace {

// What was written to the pipe so far.
std::string drain(int fd) {
  std::string out;
  char buf[4096];
  for (ssize_t n; (n = ::read(fd, buf, sizeof buf)) > 0;)
    out.append(buf, static_cast<std::size_t>(n));
  return out;
}

class ProgressPipe : public ::testing::Test {
 protected:
  void SetUp() override {
    ASSERT_EQ(::pipe(fds_), 0);
    ::fcntl(fds_[0], F_SETFL, O_NONBLOCK);
  }
  void TearDown() override {
    ::close(fds_[0]);
    ::close(fds_[1]);
  }
  int fds_[2] = {-1, -1};
  double now_ = 100;
  ProgressLine::Clock clock() {
    return [this] { return now_; };
  }
};

TEST(ProgressLineText, ShowsDoneOfTotalFailedElapsedAndTimeLeft) {
  EXPECT_EQ(ProgressLine::render(12, 100, 1, 42.4, 308.0),
            "runs 12/100, 1 failed, 0:42 elapsed, about 5:08 left");
  EXPECT_EQ(ProgressLine::render(0, 5, 0, 3700, std::nullopt),
            "runs 0/5, 0 failed, 1:01:40 elapsed");
}

TEST_F(ProgressPipe, DrawsAtMostOncePerSecondInPlace) {
  ProgressLine line(fds_[1], true, 10, 0, clock());
  line.update(1, 0);
  now_ += 0.5;
  line.update(2, 0);
  now_ += 0.6;
  line.update(3, 1);
  const std::string out = drain(fds_[0]);
  EXPECT_EQ(out,
            "\rruns 1/10, 0 failed, 0:00 elapsed, about 0:00 left\x1b[K"
            "\rruns 3/10, 1 failed, 0:01 elapsed, about 0:03 left\x1b[K");
  line.finish();
  EXPECT_EQ(drain(fds_[0]).back(), '\n');
}

TEST_F(ProgressPipe, TheEstimateCountsOnlyThisSessionsRuns) {
  ProgressLine line(fds_[1], true, 100, 90, clock());
  now_ += 10;
  line.update(95, 0);  // 5 runs in 10 s: 5 left take 10 s more
  EXPECT_NE(drain(fds_[0]).find("runs 95/100, 0 failed, 0:10 elapsed, about 0:10 left"),
            std::string::npos);
}

TEST_F(ProgressPipe, NothingIsWrittenWhenNotWanted) {
  EXPECT_FALSE(ProgressLine::wanted(fds_[1], false)) << "a pipe is not a terminal";
  ProgressLine line(fds_[1], false, 10, 0, clock());
  line.update(1, 0);
  line.finish();
  EXPECT_EQ(drain(fds_[0]), "");
}

}  // namespace
}  // namespace jamsim::study

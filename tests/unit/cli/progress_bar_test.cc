#include "clients/cli/progress_bar.h"

#include <gtest/gtest.h>

namespace trajbench::cli {
namespace {

TEST(ProgressLineTest, HalfDoneWithRateAndEta) {
  // 50 of 100 in 10 s: 5 items/s, 50 left -> 10 s; 5 of 10 cells filled.
  EXPECT_EQ(FormatProgressLine("import", 50, 100, 10.0, 10),
            "import [#####.....] 50/100  5.0/s  ETA 10s");
}

TEST(ProgressLineTest, DoneHasNoEta) {
  EXPECT_EQ(FormatProgressLine("synth a2", 4, 4, 2.0, 4), "synth a2 [####] 4/4  2.0/s");
}

TEST(ProgressLineTest, UnknownTotalShowsCountOnly) {
  EXPECT_EQ(FormatProgressLine("import wo", 7, 0, 0.0, 10), "import wo 7  0.0/s");
}

TEST(ProgressLineTest, OvershootIsClampedToAFullBar) {
  EXPECT_EQ(FormatProgressLine("x", 12, 10, 1.0, 5), "x [#####] 12/10  12.0/s");
}

TEST(ProgressLineTest, FailuresFollowTheEta) {
  // 20 of 80 in 4 s: 5 items/s, 60 left -> 12 s; 2 of 8 cells filled; 3 failed.
  EXPECT_EQ(FormatProgressLine("eval a2_val", 20, 80, 4.0, 8, 3),
            "eval a2_val [##......] 20/80  5.0/s  ETA 12s  3 failed");
  EXPECT_EQ(FormatProgressLine("eval a2_val", 20, 80, 4.0, 8, 0),
            "eval a2_val [##......] 20/80  5.0/s  ETA 12s");
}

// Reports arriving out of order (worker threads) never move the counts back.
TEST(ProgressBarTest, CountsNeverGoBackwards) {
  ProgressBar bar("eval", 10);
  bar.Update(5, 1);
  bar.Update(3, 0);  // an older report
  EXPECT_EQ(bar.done(), 5);
  EXPECT_EQ(bar.failed(), 1);
  bar.Update(7, 2);
  EXPECT_EQ(bar.done(), 7);
  EXPECT_EQ(bar.failed(), 2);
  bar.Update(6);
  EXPECT_EQ(bar.done(), 7);
}

}  // namespace
}  // namespace trajbench::cli

#include "datasets/argoverse2/a2_track_id.h"

#include <gtest/gtest.h>

namespace trajbench::argoverse2 {
namespace {

TEST(A2NumericTrackIdTest, DecimalIds) {
  EXPECT_EQ(A2NumericTrackId("138951"), 138951);
  EXPECT_EQ(A2NumericTrackId("0"), 0);
  EXPECT_EQ(A2NumericTrackId("-12"), -12);
  EXPECT_EQ(A2NumericTrackId("9223372036854775807"), INT64_MAX);
}

TEST(A2NumericTrackIdTest, OtherStringsGiveMinusOne) {
  for (const char* id : {"AV", "", " 12", "12 ", "+12", "12a", "1.5", "9223372036854775808"}) {
    EXPECT_EQ(A2NumericTrackId(id), -1) << id;
  }
}

}  // namespace
}  // namespace trajbench::argoverse2
